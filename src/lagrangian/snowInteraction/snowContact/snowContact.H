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
    Foam::snowContact

Group
    grpLagrangianIntermediatePatchInteractionSubModels

Description
    The contact a grain meets on a face of a snow patch: its temperature
    (snowWallTemperature, the contactTemperature rule) and the work of
    adhesion W [J/m2] and effective modulus E* [Pa] of the wall, blended
    with ice on ice by the covered fraction f of the face when snow on
    snow is active (thesis ch. 7; docs/physics.md, "Deposit physics").

    One object serves both users, so that they meet the same contact: the
    impact decision of SnowInteraction and the removal of SnowResuspension.
    A grain that rests on a face is held at the contact temperature of the
    rule, the temperature its impact was evaluated at (docs/physics.md,
    "Resuspension").

SourceFiles
    snowContact.C

\*---------------------------------------------------------------------------*/

#ifndef snowContact_H
#define snowContact_H

#include "snowWallTemperature.H"
#include "snowDeposits.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class snowContact Declaration
\*---------------------------------------------------------------------------*/

class snowContact
{
    // Private Data

        //- The patch settings
        const snowPatchSettingsList& patches_;

        //- The wall temperatures
        const snowWallTemperature& walls_;

        //- The deposit (its coverage: snow on snow)
        const snowDeposits& deposits_;

        //- Ice on ice (the covered part of a face)
        snowPhysics::Interaction iceOnIce_;


public:

    // Constructors

        //- Construct from the parts it reads and the particle material
        snowContact
        (
            const snowPatchSettingsList& patches,
            const snowWallTemperature& walls,
            const snowDeposits& deposits,
            const snowPhysics::Material& particle
        );


    // Member Functions

        //- Ice on ice
        const snowPhysics::Interaction& iceOnIce() const { return iceOnIce_; }

        //- Contact temperature [K] of a grain at Tg [K] on face facei of
        //  report index ri
        scalar temperature
        (
            const label ri,
            const label facei,
            const scalar Tg
        ) const
        {
            return walls_.contactTemperature
            (
                ri, facei, patches_[ri].material(), Tg
            );
        }

        //- W [J/m2] and E* [Pa] on face facei of report index ri (a snow
        //  patch) at the contact temperature T [K]
        inline void properties
        (
            const label ri,
            const label facei,
            const scalar T,
            scalar& W,
            scalar& Estar
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

inline void Foam::snowContact::properties
(
    const label ri,
    const label facei,
    const scalar T,
    scalar& W,
    scalar& Estar
) const
{
    const snowPhysics::Interaction& wall = patches_[ri].interaction();
    W = wall.Wadh_Jm2;
    Estar = wall.Estar(T);

    if (deposits_.setup().snowOnSnow)
    {
        const scalar f = deposits_.coverageOf(patches_.patches()[ri], facei);
        if (f > 0)
        {
            W = snowPhysics::blendedWorkOfAdhesion(W, iceOnIce_.Wadh_Jm2, f);
            Estar = snowPhysics::blendedEffectiveModulus
            (
                Estar, iceOnIce_.Estar(T), f
            );
        }
    }
}

#endif

// ************************************************************************* //
