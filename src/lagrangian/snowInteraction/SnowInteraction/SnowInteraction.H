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
    Foam::SnowInteraction

Group
    grpLagrangianIntermediatePatchInteractionSubModels

Description
    Patch interaction of ice grains (snow) with walls, patch by patch.  On
    walls of type \c snow the normal coefficient of restitution comes from
    the regime map of the snowPhysics core (JKR adhesive-elastic sticking
    below the stick velocity V_s, a quasi-static plateau and collisional
    melting; Eidevaag 2020, eq. (5.5)), the tangential part from a
    hard-sphere impulse model with Coulomb friction.  A parcel that sticks
    is removed from the cloud and its mass is added to the deposit of the
    face it hit; on a heated face (Twall >= 273.15 K) it melts.

    The model decides one impact; the rest is done by the classes beside
    it (README.md, "Architecture"): snowPatchSettingsList, snowTemperature,
    snowWallTemperature, snowContact, snowDeposits (fields, counters,
    estimates), snowImpactWarnings and the cloud function objects
    SnowMassBalance, SnowResuspension and SnowMultiShot.

Usage
    \verbatim
    subModels { patchInteractionModel snowInteraction; }
    snowInteractionCoeffs
    {
        T        261;                         // [K] or a volScalarField
        patches
        {
            body   { type snow; material ABS; mu 0.3; }
            ground { type rebound; e 0.5; mu 0.1; }
            "(inlet|outlet|top|side)" { type escape; }
        }
    }
    \endverbatim
    Every entry and option: docs/snowInteraction.md.
    Load with \c libs ("libsnowInteraction.so"); in controlDict.

SourceFiles
    SnowInteraction.C

\*---------------------------------------------------------------------------*/

#ifndef SnowInteraction_H
#define SnowInteraction_H

#include "PatchInteractionModel.H"
#include "snowPatchSettingsList.H"
#include "snowTemperature.H"
#include "snowWallTemperature.H"
#include "snowContact.H"
#include "snowDeposits.H"
#include "snowImpactWarnings.H"
#include "snowFoamVersion.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class SnowInteraction Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class SnowInteraction
:
    public PatchInteractionModel<CloudType>
{
public:

    //- The parcel type
    typedef typename CloudType::parcelType parcelType;


private:

    // Private Data

        //- Particle material (normally ice)
        snowPhysics::Material particleMaterial_;

        //- Default regime parameters (model level)
        snowPhysics::RegimeParameters defaults_;

        //- The settings of the patches, with the report index
        snowPatchSettingsList patches_;

        //- The air/grain temperature
        snowTemperature T_;

        //- The wall temperatures
        snowWallTemperature walls_;

        //- Print the per-patch table every logInterval steps (0: at write
        //  times only)
        label logInterval_;

        //- A parcel hitting a moving wall slower than this [m/s] relative
        //  to it is stuck to it (UrMax; 0: off)
        scalar UrMax_;

        //- The deposit (owned by the registry, shared by copies)
        snowDeposits* deposits_;

        //- The contact met at a face (shared with SnowResuspension)
        snowContact contact_;

        //- Warnings given once per patch
        snowImpactWarnings warnings_;


    // Private Member Functions

        //- The coefficients, checked for misspelt and duplicate keywords
        const dictionary& checkedCoeffs() const;

        //- Create the deposit of the cloud
        snowDeposits& makeDeposits(const dictionary& coeffs) const;

        //- Add the cloud function objects that do the per-step work
        void addFunctions(const dictionary& coeffs, CloudType& cloud);

        //- Warn if a collision model with a wall model takes the walls
        void checkCollisionWallModel() const;

        //- Stick, melt or book the escape of parcel p on face facei
        //  (F: the multi-shot factor; event: stick, melted or escape)
        void removeParcel
        (
            parcelType& p,
            bool& keepParticle,
            const label ri,
            const label facei,
            const snowPatchCounters::event event
        );

        //- e_n of a snow impact at normal speed Vn on face facei of report
        //  index ri; stick set if the grain sticks
        scalar restitution
        (
            const parcelType& p,
            const label ri,
            const label facei,
            const scalar Vn,
            bool& stick
        );

        //- Write the per-patch report lines to out
        void writeReport
        (
            Ostream& out,
            const snowPatchCounters::totals& t,
            const List<snowPhysics::statistics::Estimate>& est,
            const List<snowPhysics::statistics::Estimate>& estMelt,
            const List<snowPhysics::statistics::Estimate>& estHeat,
            const scalar drivingTime,
            const scalar wM
        ) const;

        //- Write one row of the time series (master only: no reductions)
        void writeRow
        (
            const snowPatchCounters::totals& t,
            const List<snowPhysics::statistics::Estimate>& est,
            const List<snowPhysics::statistics::Estimate>& estMelt,
            const List<snowPhysics::statistics::Estimate>& estHeat,
            const scalar drivingTime,
            const scalar wM
        );


protected:

    // Protected Member Functions

        //- Output file header information
        virtual void writeFileHeader(Ostream& os) override;


public:

    //- Runtime type information
    TypeName("snowInteraction");


    // Constructors

        //- Construct from dictionary
        SnowInteraction(const dictionary& dict, CloudType& owner);

        //- Construct copy (shares the deposit)
        SnowInteraction(const SnowInteraction<CloudType>& pim);

        //- Construct and return a clone
        virtual autoPtr<PatchInteractionModel<CloudType>> clone() const
            override
        {
            return autoPtr<PatchInteractionModel<CloudType>>
            (
                new SnowInteraction<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~SnowInteraction() = default;


    // Member Functions

        //- Mesh patches on which snow can deposit (type snow or stick)
        labelList depositPatches() const
        {
            return patches_.depositPatches();
        }

        //- Apply velocity correction
        //  Returns true if particle remains in same cell
        virtual bool correct
        (
            parcelType& p,
            const polyPatch& pp,
            bool& keepParticle
        ) override;

        //- Write patch interaction info and, at write times, the model
        //  properties
        virtual void info(SNOWFOAM_PIM_INFO_ARGS) override;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "SnowInteraction.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
