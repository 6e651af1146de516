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
    Foam::snowWallTemperature

Group
    grpLagrangianIntermediatePatchInteractionSubModels

Description
    The wall temperatures of the snowInteraction model, their one owner:
    the contactTemperature rule (grain or interface), the temperature of
    every face of the snow patches with a Twall entry and, decided once
    and stored per face, whether the face melts the grains that hit it
    (Twall at or above the melting point, snowThermal.hpp meltsGrains).
    Every face below the melting point is checked once, at construction,
    against the grain temperature of its cell and the rule
    (snowPhysics::checkWallTemperature): a FatalIOError names the patch
    entry, the face and the valid range.

    Indexed by the report index of snowPatchSettingsList.

SourceFiles
    snowWallTemperature.C

\*---------------------------------------------------------------------------*/

#ifndef snowWallTemperature_H
#define snowWallTemperature_H

#include "snowPatchSettingsList.H"
#include "snowThermal.hpp"
#include "scalarField.H"
#include "boolList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class fvMesh;
class snowTemperature;

/*---------------------------------------------------------------------------*\
                     Class snowWallTemperature Declaration
\*---------------------------------------------------------------------------*/

class snowWallTemperature
{
    // Private Data

        //- The contact-temperature rule
        snowPhysics::ContactTemperatureRule rule_;

        //- The particle material
        snowPhysics::Material particle_;

        //- Per report index: the wall temperature of every face [K]
        //  (empty: the wall is at the grain temperature)
        List<scalarField> Tw_;

        //- Per report index: the faces that melt the grains (empty: none)
        List<boolList> meltingFace_;

        //- Per report index: some face melts grains (global)
        boolList heated_;

        //- Per report index: the patch area [m2] (global)
        scalarList area_;


public:

    // Constructors

        //- Construct from the model's coefficients (entry
        //  contactTemperature), reading the Twall of every snow patch
        //  and checking every face against the grain temperature T
        snowWallTemperature
        (
            const dictionary& coeffs,
            const fvMesh& mesh,
            const snowPatchSettingsList& patches,
            const snowTemperature& T,
            const snowPhysics::Material& particle
        );


    // Member Functions

        //- Some face of some patch melts grains
        bool melting() const { return heated_.found(true); }

        //- Some face of report index ri melts grains (global)
        bool heated(const label ri) const { return heated_[ri]; }

        //- Face facei of report index ri melts the grains that hit it
        bool melts(const label ri, const label facei) const
        {
            return meltingFace_[ri].size() && meltingFace_[ri][facei];
        }

        //- Area [m2] of report index ri (global)
        scalar area(const label ri) const { return area_[ri]; }

        //- Temperature [K] at which an impact of a grain at Tg [K] on face
        //  facei of report index ri (wall material wall) is evaluated:
        //  the contact temperature of the rule, Tg on a wall without Twall
        inline scalar contactTemperature
        (
            const label ri,
            const label facei,
            const snowPhysics::Material& wall,
            const scalar Tg
        ) const
        {
            const scalarField& Tw = Tw_[ri];
            return
                Tw.empty()
              ? Tg
              : snowPhysics::contactTemperature
                (
                    rule_, particle_, Tg, wall, Tw[facei]
                );
        }

        //- Print the wall temperatures of the patches that have one
        void print
        (
            const polyBoundaryMesh& bMesh,
            const snowPatchSettingsList& patches,
            const snowTemperature& T,
            Ostream& os
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
