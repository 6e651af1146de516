/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | snowFoam: snow deposition on vehicles
   \\    /   O peration     |
    \\  /    A nd           | Copyright (C) 2026 snowFoam developers
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of snowFoam, an add-on to OpenFOAM.

    snowFoam is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.

    snowFoam is distributed in the hope that it will be useful, but WITHOUT
    ANY WARRANTY; without even the implied warranty of MERCHANTABILITY or
    FITNESS FOR A PARTICULAR PURPOSE.  See the GNU General Public License
    for more details.

    You should have received a copy of the GNU General Public License
    along with snowFoam.  If not, see <http://www.gnu.org/licenses/>.

Class
    Foam::snowMassSource

Group
    grpLagrangianIntermediateFunctionObjects

Description
    Interface of a cloud function object that adds parcel mass to the cloud
    or takes it away other than by the injectors and the walls (the weight
    windows' splitting and roulette, SnowWeightWindows): SnowMassBalance
    adds the net of every such function object of the cloud to the left
    side of its balance.

\*---------------------------------------------------------------------------*/

#ifndef snowMassSource_H
#define snowMassSource_H

#include "scalar.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class snowMassSource Declaration
\*---------------------------------------------------------------------------*/

class snowMassSource
{
public:

    //- Destructor
    virtual ~snowMassSource() = default;

    //- Net mass added to the cloud since the start of the case [kg]
    //  (added - removed; global, the same on every processor)
    virtual scalar massNet() const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
