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

#include "SnowInjection.H"
#include "snowFoamVersion.H"
#include "snowDictionary.H"
#include "snowDeposits.H"
#include "mathematicalConstants.H"
#include "Pstream.H"

#include <cmath>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
Foam::dictionary Foam::SnowInjection<CloudType>::baseDict
(
    const dictionary& dict
)
{
    const wordList allowed
    ({
        "type", "SOI", "duration", "parcelsPerSecond", "seed",
        "reseedCloudRandom", "injectorID", "massFlux", "concentration",
        "velocityType", "U0", "area", "rectangle", "patch",
        "positionImportance", "sizeDistribution", "sizeImportance"
    });
    const wordList foreign
    ({
        "massTotal", "parcelBasisType", "nParticle", "minParticlesPerParcel",
        "flowRateProfile", "massFlowRate", "parcelsPerInjector"
    });

    for (const entry& e : dict)
    {
        const word& key = e.keyword();
        if (foreign.found(key))
        {
            FatalIOErrorInFunction(dict)
                << "Entry '" << key << "' in dictionary " << dict.name()
                << " is not used by snowInjection: the mass comes from"
                << " massFlux (or concentration) x area x duration, every"
                << " parcel is injected, and nParticle follows from the"
                << " nominal parcel mass massFlux area/parcelsPerSecond and"
                << " the parcel's importance weight.  Remove it." << nl
                << exit(FatalIOError);
        }
        if (!allowed.found(key))
        {
            FatalIOErrorInFunction(dict)
                << "Unknown entry '" << key << "' in dictionary "
                << dict.name() << nl
                << "    Valid entries: " << allowed << nl
                << exit(FatalIOError);
        }
    }

    dictionary d(dict);
    // Read by InjectionModel's constructor; set from massFlux afterwards
    d.add("massTotal", scalar(0));
    d.add("parcelBasisType", word("mass"));
    return d;
}


template<class CloudType>
void Foam::SnowInjection<CloudType>::readMassFlux()
{
    const dictionary& dict = this->coeffDict();

    const bool hasFlux = dict.found("massFlux", keyType::LITERAL);
    const bool hasConc = dict.found("concentration", keyType::LITERAL);
    if (hasFlux == hasConc)
    {
        FatalIOErrorInFunction(dict)
            << "Dictionary " << dict.name() << " needs exactly one of"
            << " 'massFlux' [kg/m2/s] and 'concentration' [kg/m3]" << nl
            << exit(FatalIOError);
    }

    if (hasFlux)
    {
        massFlux_ =
            snowDict::getBounded(dict, "massFlux", 0, GREAT, true, false);
    }
    else
    {
        const scalar c = snowDict::getBounded
        (
            dict, "concentration", 0, GREAT, true, false
        );
        if
        (
            source_.type() != snowInjectionSource::areaType::rectangle
         || velocityType_ != velocityType::fixed
        )
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'concentration' in dictionary " << dict.name()
                << " needs 'area rectangle' and 'velocityType fixed' (the"
                << " flux is concentration x |U0 . n|); give 'massFlux'"
                << " [kg/m2/s] instead" << nl << exit(FatalIOError);
        }
        const scalar Un = mag(U0_ & source_.rectangleNormal());
        if (!(Un > 0))
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'concentration' in dictionary " << dict.name()
                << ": U0 = " << U0_ << " is parallel to the rectangle, so"
                << " no snow crosses it; valid: |U0 . n| > 0" << nl
                << exit(FatalIOError);
        }
        massFlux_ = c*Un;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::SnowInjection<CloudType>::SnowInjection
(
    const dictionary& dict,
    CloudType& owner,
    const word& modelName
)
:
    InjectionModel<CloudType>(baseDict(dict), owner, modelName, typeName),
    duration_(0),
    parcelsPerSecond_(0),
    massFlux_(0),
    massFlowRate_(0),
    rho0_(owner.constProps().rho0()),
    velocityType_(velocityType::fixed),
    U0_(Zero),
    source_(this->coeffDict(), owner.mesh()),
    sampling_(this->coeffDict(), source_),
    seed_(1),
    rnd_(1),
    currentD_(0),
    currentWeight_(1),
    nDrawn_(0),
    maxParcelMass_(0)
{
    const dictionary& coeffs = this->coeffDict();

    if (!owner.solution().transient())
    {
        FatalIOErrorInFunction(coeffs)
            << "snowInjection '" << modelName << "' (" << coeffs.name()
            << ") needs a transient cloud (solution { transient yes; })"
            << nl << exit(FatalIOError);
    }
    if (!(rho0_ > 0))
    {
        FatalErrorInFunction
            << "snowInjection '" << modelName << "': constantProperties rho0"
            << " = " << rho0_ << " must be > 0" << nl << exit(FatalError);
    }

    duration_ =
        snowDict::getBounded(coeffs, "duration", 0, GREAT, true, false);
    duration_ = owner.db().time().userTimeToTime(duration_);
    parcelsPerSecond_ = snowDict::getBounded
    (
        coeffs, "parcelsPerSecond", 0, GREAT, true, false
    );

    // Velocity
    const word vType(snowDict::get<word>(coeffs, "velocityType"));
    if (vType == "fixed")
    {
        velocityType_ = velocityType::fixed;
        U0_ = snowDict::get<vector>(coeffs, "U0");
    }
    else if (vType == "flow")
    {
        velocityType_ = velocityType::flow;
        if (coeffs.found("U0", keyType::LITERAL))
        {
            FatalIOErrorInFunction(coeffs)
                << "Entry 'U0' in dictionary " << coeffs.name()
                << " is not used with 'velocityType flow'; remove it" << nl
                << exit(FatalIOError);
        }
    }
    else
    {
        FatalIOErrorInFunction(coeffs)
            << "Entry 'velocityType' = " << vType << " in dictionary "
            << coeffs.name() << " is not valid." << nl
            << "    Valid: fixed (U0), flow (the carrier velocity)" << nl
            << exit(FatalIOError);
    }

    readMassFlux();

    massFlowRate_ = massFlux_*source_.area();
    this->massTotal_ = massFlowRate_*duration_;
    this->volumeTotal_ = this->massTotal_/rho0_;
    // Every parcel is injected, whatever its nParticle (the mass of a
    // parcel dropped for a small nParticle would otherwise be lost)
    this->minParticlesPerParcel_ = 0;

    // Random numbers
    if (coeffs.found("seed", keyType::LITERAL))
    {
        seed_ = label
        (
            snowDict::getBounded(coeffs, "seed", 0, labelMax, false, false)
        );
        if (scalar(seed_) != snowDict::get<scalar>(coeffs, "seed"))
        {
            FatalIOErrorInFunction(coeffs)
                << "Entry 'seed' in dictionary " << coeffs.name()
                << " must be an integer >= 0" << nl << exit(FatalIOError);
        }
    }
    const label startIndex = owner.db().time().timeIndex();
    rnd_.reset
    (
        snowPhysics::sampling::combineSeeds
        (
            seed_, snowPhysics::sampling::nameHash(modelName), startIndex
        )
    );

    const bool reseedCloud =
        snowDict::getOrDefault<bool>(coeffs, "reseedCloudRandom", false);
    if (reseedCloud)
    {
        owner.rndGen().reset
        (
            snowPhysics::sampling::combineSeeds
            (
                seed_, snowPhysics::sampling::nameHash("cloud rndGen"),
                startIndex, Pstream::myProcNo()
            )
        );
    }

    Info<< "    snowInjection " << modelName << ": "
        << (
               source_.type() == snowInjectionSource::areaType::rectangle
             ? "rectangle" : "patch "
           )
        << source_.patchName() << ", area " << source_.area()
        << " m2, mass flux " << massFlux_ << " kg/m2/s, mass flow rate "
        << massFlowRate_ << " kg/s over " << duration_ << " s from SOI " << this->SOI_
        << " s" << nl
        << "        " << parcelsPerSecond_ << " parcels/s, nominal parcel"
        << " mass " << nominalParcelMass() << " kg" << nl;
    sampling_.writeInfo(Info);
    Info<< "        seed " << seed_ << " (start time index " << startIndex
        << ")" << (reseedCloud ? ", cloud random generator reseeded" : "")
        << endl;
}


template<class CloudType>
Foam::SnowInjection<CloudType>::SnowInjection
(
    const SnowInjection<CloudType>& im
)
:
    InjectionModel<CloudType>(im),
    duration_(im.duration_),
    parcelsPerSecond_(im.parcelsPerSecond_),
    massFlux_(im.massFlux_),
    massFlowRate_(im.massFlowRate_),
    rho0_(im.rho0_),
    velocityType_(im.velocityType_),
    U0_(im.U0_),
    source_(im.source_),
    sampling_(im.sampling_),
    seed_(im.seed_),
    rnd_(im.rnd_),
    currentD_(im.currentD_),
    currentWeight_(im.currentWeight_),
    nDrawn_(im.nDrawn_),
    maxParcelMass_(im.maxParcelMass_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::SnowInjection<CloudType>::updateMesh()
{
    source_.updateMesh();
    massFlowRate_ = massFlux_*source_.area();
}


template<class CloudType>
Foam::scalar Foam::SnowInjection<CloudType>::timeEnd() const
{
    return this->SOI_ + duration_;
}


template<class CloudType>
Foam::label Foam::SnowInjection<CloudType>::parcelsToInject
(
    const scalar time0,
    const scalar time1
)
{
    const scalar t0 = max(scalar(0), min(time0, duration_));
    const scalar t1 = max(scalar(0), min(time1, duration_));
    if (!(t1 > t0))
    {
        return 0;
    }
    // floor(parcelsPerSecond t) parcels by time t after SOI (the 1e-6 of a
    // parcel keeps round-off from dropping the parcel at t = duration)
    auto count = [this](const scalar t)
    {
        return label(std::floor(parcelsPerSecond_*t + 1e-6));
    };
    return count(t1) - count(t0);
}


template<class CloudType>
Foam::scalar Foam::SnowInjection<CloudType>::volumeToInject
(
    const scalar time0,
    const scalar time1
)
{
    const scalar t0 = max(scalar(0), min(time0, duration_));
    const scalar t1 = max(scalar(0), min(time1, duration_));
    return max(scalar(0), t1 - t0)*massFlowRate_/rho0_;
}


template<class CloudType>
void Foam::SnowInjection<CloudType>::setPositionAndCell
(
    const label,
    const label,
    const scalar,
    vector& position,
    label& cellOwner,
    label& tetFacei,
    label& tetPti
)
{
    // Every processor draws the same five numbers for every parcel
    scalar u[5];
    for (scalar& ui : u)
    {
        ui = rnd_.sample01<scalar>();
    }
    ++nDrawn_;

    const bool inFocus = source_.locate
    (
        sampling_.fromFocus(u[0]), u[1], u[2], u[3],
        position, cellOwner, tetFacei, tetPti
    );

    // (The weight of a parcel another processor injects is not used)
    const snowPhysics::sampling::SizeSampler::Sample size =
        sampling_.size(u[4]);
    currentD_ = size.d_m;
    currentWeight_ = sampling_.positionWeight(inFocus)*size.weight;
}


template<class CloudType>
void Foam::SnowInjection<CloudType>::setProperties
(
    const label,
    const label,
    const scalar,
    typename CloudType::parcelType& parcel
)
{
    parcel.d() = currentD_;
    if (velocityType_ == velocityType::fixed)
    {
        parcel.U() = U0_;
    }
    else
    {
        parcel.U() = this->owner().U()[parcel.cell()];
    }
}


template<class CloudType>
bool Foam::SnowInjection<CloudType>::fullyDescribed() const
{
    return false;
}


template<class CloudType>
bool Foam::SnowInjection<CloudType>::validInjection(const label)
{
    return true;
}


template<class CloudType>
Foam::scalar Foam::SnowInjection<CloudType>::setNumberOfParticles
(
    const label parcels,
    const scalar volumeFraction,
    const scalar diameter,
    const scalar rho
)
{
    // The step's mass (the base class passes the step's volume as a
    // fraction of volumeTotal_), shared equally, times the parcel's weight
    const scalar massStep =
        volumeFraction*(this->volumeTotal_ + ROOTVSMALL)*rho0_;
    const scalar parcelMass = massStep/max(parcels, label(1))*currentWeight_;
    maxParcelMass_ = max
    (
        maxParcelMass_, massStep/max(parcels, label(1))*sampling_.maxWeight()
    );
    const scalar grainMass =
        rho*constant::mathematical::pi/6.0*diameter*diameter*diameter;
    return parcelMass/grainMass;
}


template<class CloudType>
void Foam::SnowInjection<CloudType>::postInjectCheck
(
    const label parcelsAdded,
    const scalar massAdded
)
{
    const label nAdded = returnReduce(parcelsAdded, sumOp<label>());
    if (nAdded != nDrawn_)
    {
        const dictionary& dict = this->coeffDict();
        FatalErrorInFunction
            << "snowInjection '" << this->modelName() << "' (" << dict.name()
            << "): " << nDrawn_ - nAdded << " of " << nDrawn_ << " parcel"
            << " positions of this step were "
            << (nAdded < nDrawn_ ? "not inside the mesh" : "found twice")
            << "." << nl
            << "    The injection area ('rectangle': origin, edge1, edge2)"
            << " must lie inside the fluid domain." << nl
            << exit(FatalError);
    }
    nDrawn_ = 0;

    // The deposit's estimates bound what one unseen parcel can add with the
    // largest parcel this model can make (docs/physics.md, w_M)
    reduce(maxParcelMass_, maxOp<scalar>());
    const word name(snowDeposits::objectName(this->owner().name()));
    if (this->owner().mesh().template foundObject<snowDeposits>(name))
    {
        this->owner().mesh().template lookupObjectRef<snowDeposits>(name)
            .noteParcelBound(maxParcelMass_);
    }

    InjectionModel<CloudType>::postInjectCheck(parcelsAdded, massAdded);
}


// ************************************************************************* //
