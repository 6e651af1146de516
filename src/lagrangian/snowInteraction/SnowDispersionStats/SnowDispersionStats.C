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

#include "SnowDispersionStats.H"
#include "snowDictionary.H"
#include "turbulenceModel.H"

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

template<class CloudType>
Foam::label Foam::SnowDispersionStats<CloudType>::sizeClass
(
    const scalar d
) const
{
    forAll(diameters_, i)
    {
        if (mag(d - diameters_[i]) <= 0.01*diameters_[i])
        {
            return i;
        }
    }
    return -1;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::SnowDispersionStats<CloudType>::SnowDispersionStats
(
    const dictionary& dict,
    CloudType& owner,
    const word& modelName
)
:
    CloudFunctionObject<CloudType>(dict, owner, modelName, typeName),
    diameters_(),
    bands_(),
    wall_(),
    airborneFile_(),
    bandsFile_()
{
    snowDict::checkKeywords
    (
        dict, {"type", "diameters", "yPlusBands"},
        "the " + typeName + " cloud function object " + modelName
    );

    diameters_ = dict.get<scalarList>("diameters");
    bands_ = dict.get<scalarList>("yPlusBands");
    if (diameters_.empty() || min(diameters_) <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "diameters " << diameters_ << ": valid entries are a"
            << " non-empty list of diameters > 0 [m]" << exit(FatalIOError);
    }
    bool increasing = bands_.size() >= 2 && bands_[0] >= 0;
    for (label i = 1; i < bands_.size(); ++i)
    {
        increasing = increasing && bands_[i] > bands_[i-1];
    }
    if (!increasing)
    {
        FatalIOErrorInFunction(dict)
            << "yPlusBands " << bands_ << ": valid entries are at least two"
            << " increasing band edges >= 0" << exit(FatalIOError);
    }

    wall_.reset
    (
        new snowNearWall(owner.mesh(), typeName + " " + modelName)
    );

    if (Pstream::master())
    {
        const fileName dir
        (
            owner.mesh().time().globalPath()/functionObject::outputPrefix
           /"lagrangian"/owner.name()/modelName
           /owner.mesh().time().timeName()
        );
        mkDir(dir);
        airborneFile_.reset(new OFstream(dir/"airborne.dat"));
        bandsFile_.reset(new OFstream(dir/"yPlusBands.dat"));
        OFstream& a = *airborneFile_;
        a.precision(10);
        a   << "# Airborne (active) parcels and all parcels in the cloud per"
            << " size class, d [m] = " << diameters_ << nl << "# Time";
        forAll(diameters_, i)
        {
            a << tab << "nAirborne_" << i;
        }
        forAll(diameters_, i)
        {
            a << tab << "nInCloud_" << i;
        }
        a << endl;
        OFstream& b = *bandsFile_;
        b.precision(10);
        b   << "# Airborne parcels per y+ band, band edges " << bands_
            << ", d [m] = " << diameters_ << nl << "# Time" << tab << "class";
        for (label j = 0; j + 1 < bands_.size(); ++j)
        {
            b << tab << "n_" << bands_[j] << "_" << bands_[j+1];
        }
        b << tab << "meanWallUTau" << endl;
    }
}


template<class CloudType>
Foam::SnowDispersionStats<CloudType>::SnowDispersionStats
(
    const SnowDispersionStats<CloudType>& ds
)
:
    CloudFunctionObject<CloudType>(ds),
    diameters_(ds.diameters_),
    bands_(ds.bands_),
    wall_(ds.wall_),
    airborneFile_(ds.airborneFile_),
    bandsFile_(ds.bandsFile_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::SnowDispersionStats<CloudType>::write()
{
    const CloudType& cloud = this->owner();
    const objectRegistry& obr = cloud.mesh();
    const turbulenceModel* turb =
        obr.findObject<turbulenceModel>
        (
            IOobject::groupName
            (
                turbulenceModel::propertiesName, cloud.U().group()
            )
        );
    if (!turb)
    {
        FatalErrorInFunction
            << typeName << " needs a turbulence model for the friction"
            << " velocity (y+ bands); there is none" << exit(FatalError);
    }
    wall_->updateFrictionVelocity(*turb);
    const scalarField nu(turb->nu()().primitiveField());

    const label nBands = bands_.size() - 1;
    scalarList counts(diameters_.size()*nBands, Zero);
    for (const typename CloudType::parcelType& p : cloud)
    {
        const label c = sizeClass(p.d());
        if (c < 0 || !p.active())
        {
            continue;
        }
        const label celli = p.cell();
        const scalar yPlus =
            wall_->distance(p.position(), celli)*wall_->uTau(celli)
           /nu[celli];
        for (label j = 0; j < nBands; ++j)
        {
            if (yPlus >= bands_[j] && yPlus < bands_[j+1])
            {
                counts[c*nBands + j] += 1;
                break;
            }
        }
    }
    Pstream::listCombineGather(counts, plusEqOp<scalar>());
    const scalar uTau = wall_->meanWallFrictionVelocity();

    if (Pstream::master())
    {
        OFstream& b = *bandsFile_;
        forAll(diameters_, c)
        {
            b << cloud.mesh().time().value() << tab << c;
            for (label j = 0; j < nBands; ++j)
            {
                b << tab << counts[c*nBands + j];
            }
            b << tab << uTau << nl;
        }
        b.flush();
    }
}


template<class CloudType>
void Foam::SnowDispersionStats<CloudType>::postEvolve
(
    SNOWFOAM_CFO_EVOLVE_ARGS
)
{
    const CloudType& cloud = this->owner();
    const label nc = diameters_.size();
    scalarList counts(2*nc, Zero);
    for (const typename CloudType::parcelType& p : cloud)
    {
        const label c = sizeClass(p.d());
        if (c >= 0)
        {
            counts[nc + c] += 1;
            if (p.active())
            {
                counts[c] += 1;
            }
        }
    }
    Pstream::listCombineGather(counts, plusEqOp<scalar>());

    if (Pstream::master())
    {
        OFstream& a = *airborneFile_;
        a << cloud.mesh().time().value();
        forAll(counts, i)
        {
            a << tab << counts[i];
        }
        a << nl;
        a.flush();
    }

    CloudFunctionObject<CloudType>::postEvolve(SNOWFOAM_CFO_EVOLVE_PASS);
}


// ************************************************************************* //
