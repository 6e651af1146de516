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

\*---------------------------------------------------------------------------*/

#include "SnowConeInjection.H"
#include "snowImportanceSampling.H"
#include "snowDeposits.H"
#include "snowDictionary.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::SnowConeInjection<CloudType>::SnowConeInjection
(
    const dictionary& dict,
    CloudType& owner,
    const word& modelName
)
:
    ConeInjection<CloudType>(dict, owner, modelName),
    sizeSampler_(snowImportanceSampling::readSizeSampler(this->coeffDict())),
    currentWeight_(1),
    maxParcelMass_(0)
{
    const dictionary& coeffs = this->coeffDict();
    if (!coeffs.isDict("sizeImportance"))
    {
        FatalIOErrorInFunction(coeffs)
            << "snowConeInjection '" << modelName << "' (" << coeffs.name()
            << "): no dictionary 'sizeImportance' { type table|powerLaw;"
            << " ...; defensiveFraction <[0.5, 1]>; } (without it, use"
            << " coneInjection)" << nl << exit(FatalIOError);
    }
    // At least half of the draws natural: weights <= 1/eps <= 2
    snowDict::getBounded
    (
        coeffs.subDict("sizeImportance"), "defensiveFraction", 0.5, 1
    );

    Info<< "    snowConeInjection " << modelName << ": size importance,"
        << " largest size weight " << sizeSampler_.maxWeight() << nl;
}


template<class CloudType>
Foam::SnowConeInjection<CloudType>::SnowConeInjection
(
    const SnowConeInjection<CloudType>& im
)
:
    ConeInjection<CloudType>(im),
    sizeSampler_(im.sizeSampler_),
    currentWeight_(im.currentWeight_),
    maxParcelMass_(im.maxParcelMass_)
{}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

template<class CloudType>
Foam::scalar Foam::SnowConeInjection<CloudType>::setNumberOfParticles
(
    const label parcels,
    const scalar volumeFraction,
    const scalar diameter,
    const scalar rho
)
{
    const scalar nP = ConeInjection<CloudType>::setNumberOfParticles
    (
        parcels, volumeFraction, diameter, rho
    );
    const scalar grainMass =
        rho*constant::mathematical::pi/6.0*diameter*diameter*diameter;
    maxParcelMass_ =
        max(maxParcelMass_, nP*grainMass*sizeSampler_.maxWeight());
    return nP*currentWeight_;
}


template<class CloudType>
void Foam::SnowConeInjection<CloudType>::postInjectCheck
(
    const label parcelsAdded,
    const scalar massAdded
)
{
    reduce(maxParcelMass_, maxOp<scalar>());
    const word name(snowDeposits::objectName(this->owner().name()));
    if (this->owner().mesh().template foundObject<snowDeposits>(name))
    {
        this->owner().mesh().template lookupObjectRef<snowDeposits>(name)
            .noteParcelBound(maxParcelMass_);
    }

    ConeInjection<CloudType>::postInjectCheck(parcelsAdded, massAdded);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::SnowConeInjection<CloudType>::setProperties
(
    const label parcelI,
    const label nParcels,
    const scalar time,
    typename CloudType::parcelType& parcel
)
{
    ConeInjection<CloudType>::setProperties(parcelI, nParcels, time, parcel);

    const snowPhysics::sampling::SizeSampler::Sample s =
        sizeSampler_.sample(this->owner().rndGen().template sample01<scalar>());
    parcel.d() = s.d_m;
    currentWeight_ = s.weight;
}


// ************************************************************************* //
