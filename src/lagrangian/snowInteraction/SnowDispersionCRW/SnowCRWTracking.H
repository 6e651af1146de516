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
    Foam::SnowCRWTracking

Group
    grpLagrangianIntermediateFunctionObjects

Description
    The per-sub-step work of the snowCRW dispersion model
    (SnowDispersionCRW): at the end of every tracking sub-step (postMove)
    it advances the fluid velocity fluctuation seen by the parcel with the
    normalised Langevin equation at the parcel's position, and, when its
    centre comes within d/2 of a wall, moves it onto the nearest wall face,
    where the tracking loop hands it to the patch-interaction model
    (interception).  At the end of every step it reports the intercepted
    parcels and mass.

    A cloud function object that the snowCRW model adds to the cloud's list
    (it is not selected in cloudFunctions).

SourceFiles
    SnowCRWTracking.C

\*---------------------------------------------------------------------------*/

#ifndef SnowCRWTracking_H
#define SnowCRWTracking_H

#include "CloudFunctionObject.H"
#include "snowFoamVersion.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class CloudType> class SnowDispersionCRW;

/*---------------------------------------------------------------------------*\
                       Class SnowCRWTracking Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class SnowCRWTracking
:
    public CloudFunctionObject<CloudType>
{
    // Private Data

        //- The dispersion model that made this object (it lives as long
        //  as the cloud)
        SnowDispersionCRW<CloudType>* model_;


protected:

    //- Nothing to write at write times
    virtual void write() override
    {}

    //- Write the sub-model's settings (the base's; not hidden)
    virtual void write(Ostream& os) const override
    {
        CloudSubModelBase<CloudType>::write(os);
    }


public:

    //- Runtime type information
    TypeName("snowCRWTracking");


    // Constructors

        //- Construct from the cloud's sub-models dictionary and the
        //  snowCRW model that adds it to the cloud
        SnowCRWTracking
        (
            const dictionary& dict,
            CloudType& owner,
            SnowDispersionCRW<CloudType>& model
        );

        //- Construct copy
        SnowCRWTracking(const SnowCRWTracking<CloudType>& ct);

        //- Construct and return a clone
        virtual autoPtr<CloudFunctionObject<CloudType>> clone() const
            override
        {
            return autoPtr<CloudFunctionObject<CloudType>>
            (
                new SnowCRWTracking<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~SnowCRWTracking() = default;


    // Member Functions

        //- Pre-evolve hook: find the model
        virtual void preEvolve(SNOWFOAM_CFO_EVOLVE_ARGS) override;

        //- Post-evolve hook: report the interception totals
        virtual void postEvolve(SNOWFOAM_CFO_EVOLVE_ARGS) override;

        //- Post-move hook: the Langevin step and interception
        virtual SNOWFOAM_CFO_HOOK_RETURN postMove
        (
            typename CloudType::parcelType& p,
            const scalar dt,
            const point& position0,
            SNOWFOAM_CFO_HOOK_KEEP_ARGS
        ) override;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "SnowCRWTracking.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
