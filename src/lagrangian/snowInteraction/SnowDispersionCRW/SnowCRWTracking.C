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

#include "SnowCRWTracking.H"
#include "SnowDispersionCRW.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::SnowCRWTracking<CloudType>::SnowCRWTracking
(
    const dictionary& dict,
    CloudType& owner,
    SnowDispersionCRW<CloudType>& model
)
:
    CloudFunctionObject<CloudType>(dictionary(), owner, typeName, typeName),
    model_(&model)
{}


template<class CloudType>
Foam::SnowCRWTracking<CloudType>::SnowCRWTracking
(
    const SnowCRWTracking<CloudType>& ct
)
:
    CloudFunctionObject<CloudType>(ct),
    model_(ct.model_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::SnowCRWTracking<CloudType>::preEvolve(SNOWFOAM_CFO_EVOLVE_ARGS)
{}


template<class CloudType>
void Foam::SnowCRWTracking<CloudType>::postEvolve(SNOWFOAM_CFO_EVOLVE_ARGS)
{
    label n = 0;
    scalar mass = 0;
    model_->intercepted(n, mass);
    Info<< "    snowCRW: intercepted parcels " << n << ", mass " << mass
        << " kg; carrier fields computed " << model_->nCarrierUpdates()
        << " times" << endl;
    CloudFunctionObject<CloudType>::postEvolve(SNOWFOAM_CFO_EVOLVE_PASS);
}


template<class CloudType>
SNOWFOAM_CFO_HOOK_RETURN Foam::SnowCRWTracking<CloudType>::postMove
(
    typename CloudType::parcelType& p,
    const scalar dt,
    const point& position0,
    SNOWFOAM_CFO_HOOK_KEEP_ARGS
)
{
    model_->step(p, dt, position0);
    SNOWFOAM_CFO_HOOK_KEEP(true);
}


// ************************************************************************* //
