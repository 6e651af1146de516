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
    Foam::SnowConeInjection

Group
    grpLagrangianIntermediateInjectionSubModels

Description
    OpenFOAM's coneInjection (positions, timing, cone velocities, mass
    basis) with defensive importance sampling in grain size, for the spray
    of the wheels (self-contamination), where the small, slow grains are
    the ones that stick.

    The diameter is drawn from q = eps p + (1 - eps) p w/int(p w) (p the
    mass distribution sizeDistribution, w the sizeImportance shape:
    powerLaw (d/dRef)^beta or a table; snowImportanceSampling and the
    core's SizeSampler), eps = defensiveFraction >= 0.5: at least half of
    the draws are natural.  The parcel's mass is the step's mass per parcel
    times the weight p(d)/q(d) <= 1/eps <= 2 (nParticle accordingly): the
    injected mass per size is that of coneInjection in expectation, and
    the weights are exact.  After every step the largest parcel the model
    can have made (the step's mass per parcel times the largest weight)
    goes to the deposit (w_M).  Random numbers: the cloud's generator.

Usage
    As coneInjection, with type snowConeInjection and:
    \verbatim
        sizeImportance
        {
            type        table;          // or powerLaw (dRef, beta)
            table       ((60e-6 1) (80e-6 0));
            defensiveFraction 0.5;      // [0.5, 1], required
        }
    \endverbatim

SourceFiles
    SnowConeInjection.C

\*---------------------------------------------------------------------------*/

#ifndef SnowConeInjection_H
#define SnowConeInjection_H

#include "ConeInjection.H"
#include "snowSampling.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class SnowConeInjection Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class SnowConeInjection
:
    public ConeInjection<CloudType>
{
    // Private Data

        //- The size sampler (defensive importance)
        snowPhysics::sampling::SizeSampler sizeSampler_;

        //- Weight of the parcel being injected
        scalar currentWeight_;

        //- Largest parcel mass [kg] this model can have made so far
        scalar maxParcelMass_;


protected:

    // Protected Member Functions

        //- Number of particles of a parcel: coneInjection's times the
        //  parcel's size weight
        virtual scalar setNumberOfParticles
        (
            const label parcels,
            const scalar volumeFraction,
            const scalar diameter,
            const scalar rho
        ) override;

        //- The largest possible parcel to the deposit (w_M)
        virtual void postInjectCheck
        (
            const label parcelsAdded,
            const scalar massAdded
        ) override;


public:

    //- Runtime type information
    TypeName("snowConeInjection");


    // Constructors

        //- Construct from dictionary
        SnowConeInjection
        (
            const dictionary& dict,
            CloudType& owner,
            const word& modelName
        );

        //- Construct copy
        SnowConeInjection(const SnowConeInjection<CloudType>& im);

        //- Construct and return a clone
        virtual autoPtr<InjectionModel<CloudType>> clone() const override
        {
            return autoPtr<InjectionModel<CloudType>>
            (
                new SnowConeInjection<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~SnowConeInjection() = default;


    // Member Functions

        //- coneInjection's properties, then the importance-sampled
        //  diameter (and its weight)
        virtual void setProperties
        (
            const label parcelI,
            const label nParcels,
            const scalar time,
            typename CloudType::parcelType& parcel
        ) override;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "SnowConeInjection.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
