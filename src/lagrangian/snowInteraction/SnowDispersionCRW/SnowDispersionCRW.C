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

#include "SnowDispersionCRW.H"
#include "SnowCRWTracking.H"
#include "snowDictionary.H"
#include "turbulenceModel.H"
#include "fvcGrad.H"
#include "wallPolyPatch.H"

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

template<class CloudType>
const Foam::turbulenceModel&
Foam::SnowDispersionCRW<CloudType>::turbulence() const
{
    const objectRegistry& obr = this->owner().mesh();
    const word turbName =
        IOobject::groupName
        (
            turbulenceModel::propertiesName,
            this->owner().U().group()
        );

    const turbulenceModel* turb = obr.findObject<turbulenceModel>(turbName);

    if (!turb)
    {
        FatalErrorInFunction
            << "dispersionModel " << typeName << " of cloud "
            << this->owner().name() << " needs a turbulence model that"
            << " gives k and epsilon or omega (RAS or LES, e.g. kOmegaSST);"
            << " there is none (" << turbName << ") in the mesh database"
            << exit(FatalError);
    }

    const word simType =
        turb->template getOrDefault<word>("simulationType", "laminar");
    if (simType != "RAS" && simType != "LES")
    {
        FatalErrorInFunction
            << "dispersionModel " << typeName << " of cloud "
            << this->owner().name() << " needs a RAS or LES turbulence"
            << " model that gives k and epsilon or omega; simulationType"
            << " is " << simType << " in " << turb->objectPath()
            << exit(FatalError);
    }

    return *turb;
}


template<class CloudType>
::snowPhysics::dispersion::LocalTurbulence
Foam::SnowDispersionCRW<CloudType>::local
(
    const scalar y,
    const label celli
) const
{
    const scalar k = max(k_[celli], scalar(0));
    const scalar epsilon = epsilon_[celli];

    return snowPhysics::dispersion::localTurbulence
    (
        y,
        wall_->uTau(celli),
        nu_[celli],
        k,
        epsilon,
        gradSigmaRans_[celli] & wall_->normal(celli),
        blend_
    );
}


template<class CloudType>
void Foam::SnowDispersionCRW<CloudType>::frame
(
    const vector& Uc,
    const vector& n,
    vector& es,
    vector& ew
)
{
    es = Uc - n*(n & Uc);
    scalar m = mag(es);
    if (m < SMALL*(mag(Uc) + SMALL))
    {
        // No tangential mean flow: any direction normal to n
        es = (mag(n.x()) < 0.9 ? vector(1, 0, 0) : vector(0, 1, 0));
        es -= n*(n & es);
        m = mag(es);
    }
    es /= m;
    ew = n ^ es;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::SnowDispersionCRW<CloudType>::SnowDispersionCRW
(
    const dictionary& dict,
    CloudType& owner
)
:
    DispersionRASModel<CloudType>(dict, owner),
    stock_(false),
    interception_(false),
    beta_(0),
    inertialDrift_(false),
    flatness_(3),
    hermite_(snowPhysics::dispersion::hermiteTransform(0)),
    blend_(),
    stockModel_(),
    wall_(),
    turb_(nullptr),
    k_(),
    epsilon_(),
    nu_(),
    gradSigmaRans_(),
    streamwise_(),
    spanwise_(),
    cachedEvents_(-2),
    nCarrierUpdates_(0),
    nIntercepted_(0),
    massIntercepted_(0),
    seed_(1),
    nNew_(0),
    newTimeIndex_(-1)
{
    const dictionary& coeffs = dict.subOrEmptyDict(typeName + "Coeffs");

    snowDict::checkKeywords
    (
        coeffs,
        {
            "stock", "interception", "yPlusInner", "yPlusOuter", "CL", "beta",
            "inertialDrift", "seed", "flatness"
        },
        "the " + typeName + " dispersion model"
    );

    stock_ = snowDict::getOrDefault<bool>(coeffs, "stock", false);
    interception_ =
        snowDict::getOrDefault<bool>(coeffs, "interception", !stock_);
    beta_ = snowDict::readBounded(coeffs, "beta", 0, 0, GREAT);
    inertialDrift_ =
        snowDict::getOrDefault<bool>(coeffs, "inertialDrift", false);
    // Flatness of the wall-normal velocity seen: Thomson's (1987) model
    // with the Hermite pdf (snowPhysics/snowDispersion.hpp); 3 Gaussian
    flatness_ =
        snowDict::readBounded
        (
            coeffs, "flatness", 3, 3,
            snowPhysics::dispersion::hermiteFlatness(1)
        );
    hermite_ =
        snowPhysics::dispersion::hermiteTransform
        (
            snowPhysics::dispersion::hermiteHFromFlatness(flatness_)
        );
    blend_.yPlusInner =
        snowDict::readBounded(coeffs, "yPlusInner", 100, 0, 200);
    blend_.yPlusOuter =
        snowDict::readBounded
        (
            coeffs, "yPlusOuter", 200, blend_.yPlusInner, 200, true, false
        );
    blend_.CL = snowDict::readBounded(coeffs, "CL", 0.3, 0, GREAT, true);
    seed_ = snowDict::readLabelAtLeast(coeffs, "seed", 1, 0);

    if (stock_)
    {
        if (interception_)
        {
            FatalIOErrorInFunction(coeffs)
                << "interception true needs stock false (the stock model"
                << " has no interception): valid choices for stock true"
                << " are interception false" << exit(FatalIOError);
        }
        stockModel_.reset(new StochasticDispersionRAS<CloudType>(dict, owner));
        Info<< "    " << typeName << ": stock mode (stochasticDispersionRAS)"
            << endl;
    }
    else
    {
        wall_.reset(new snowNearWall(owner.mesh(), "dispersionModel " + typeName));

        // The per-sub-step Langevin update and interception
        owner.functions().append
        (
            new SnowCRWTracking<CloudType>(dict, owner, *this)
        );

        Info<< "    " << typeName << ": near-wall CRW, interception "
            << Switch(interception_) << ", yPlusInner " << blend_.yPlusInner
            << ", yPlusOuter " << blend_.yPlusOuter << ", CL " << blend_.CL
            << ", beta " << beta_ << ", inertialDrift "
            << Switch(inertialDrift_) << ", flatness " << flatness_ << endl;
    }
}


template<class CloudType>
Foam::SnowDispersionCRW<CloudType>::SnowDispersionCRW
(
    const SnowDispersionCRW<CloudType>& dm
)
:
    DispersionRASModel<CloudType>(dm),
    stock_(dm.stock_),
    interception_(dm.interception_),
    beta_(dm.beta_),
    inertialDrift_(dm.inertialDrift_),
    flatness_(dm.flatness_),
    hermite_(dm.hermite_),
    blend_(dm.blend_),
    stockModel_
    (
        dm.stockModel_.valid()
      ? new StochasticDispersionRAS<CloudType>(dm.stockModel_())
      : nullptr
    ),
    wall_(dm.wall_),
    turb_(dm.turb_),
    k_(dm.k_),
    epsilon_(dm.epsilon_),
    nu_(dm.nu_),
    gradSigmaRans_(dm.gradSigmaRans_),
    streamwise_(dm.streamwise_),
    spanwise_(dm.spanwise_),
    cachedEvents_(dm.cachedEvents_),
    nCarrierUpdates_(dm.nCarrierUpdates_),
    nIntercepted_(dm.nIntercepted_),
    massIntercepted_(dm.massIntercepted_),
    seed_(dm.seed_),
    nNew_(dm.nNew_),
    newTimeIndex_(dm.newTimeIndex_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
Foam::FixedList<Foam::label, 3>
Foam::SnowDispersionCRW<CloudType>::carrierEvents() const
{
    FixedList<label, 3> events(-1);
    events[0] = turb_->U().eventNo();
    const tmp<volScalarField> tk(turb_->k());
    if (!tk.isTmp())
    {
        events[1] = tk().eventNo();
    }
    const tmp<volScalarField> tnu(turb_->nu());
    if (!tnu.isTmp())
    {
        events[2] = tnu().eventNo();
    }
    return events;
}


template<class CloudType>
void Foam::SnowDispersionCRW<CloudType>::cacheFields(const bool store)
{
    if (stock_)
    {
        stockModel_->cacheFields(store);
        return;
    }

    // The cached fields are kept between steps (store false releases
    // nothing): they are refreshed when U, k or nu was modified since
    // (a solver that solves the flow does so every step; a frozen flow,
    // as in snowParcelFoam, needs them once), every step if one of them
    // is computed on request (no event number), and on a changing mesh.
    // Recomputing them every step was 8 % of a serial snow stage and,
    // being per cell, unbalanced under a decomposition by the parcel work
    // (bench/RESULTS.md, issue 22).
    if (!store)
    {
        return;
    }

    turb_ = &turbulence();

    // Decided on all processors together: the gradient below exchanges
    // processor-boundary values
    const FixedList<label, 3> events(carrierEvents());
    const bool refresh =
        events != cachedEvents_
     || events.found(-1)
     || this->owner().mesh().changing();
    if (!returnReduce(refresh, orOp<bool>()))
    {
        return;
    }

    DispersionRASModel<CloudType>::cacheFields(true);

    k_ = this->kPtr_->primitiveField();
    epsilon_ = this->epsilonPtr_->primitiveField();
    nu_ = turb_->nu()().primitiveField();

    const volScalarField sigmaRans
    (
        sqrt(max(*this->kPtr_, dimensionedScalar(sqr(dimVelocity), Zero))
       *(2.0/3.0))
    );
    gradSigmaRans_ = fvc::grad(sigmaRans)().primitiveField();

    DispersionRASModel<CloudType>::cacheFields(false);

    wall_->updateFrictionVelocity(*turb_);

    // The frame of every cell: it costs a square root and a division per
    // tracking sub-step otherwise
    const volVectorField& Uc = turb_->U();
    streamwise_.setSize(Uc.size());
    spanwise_.setSize(Uc.size());
    forAll(Uc, celli)
    {
        frame(Uc[celli], wall_->normal(celli), streamwise_[celli],
            spanwise_[celli]);
    }

    cachedEvents_ = events;
    ++nCarrierUpdates_;
}


template<class CloudType>
Foam::vector Foam::SnowDispersionCRW<CloudType>::update
(
    const scalar dt,
    const label celli,
    const vector& U,
    const vector& Uc,
    vector& UTurb,
    scalar& tTurb
)
{
    if (stock_)
    {
        return stockModel_->update(dt, celli, U, Uc, UTurb, tTurb);
    }

    if (tTurb == 0)
    {
        // A new parcel: a fluctuation from the statistics at the cell
        // centre (its position is not known here); its random stream is
        // keyed on its rank among this step's new parcels (common random
        // numbers: see the header)
        const label timeIndex = this->owner().db().time().timeIndex();
        if (timeIndex != newTimeIndex_)
        {
            newTimeIndex_ = timeIndex;
            nNew_ = 0;
        }
        snowPhysics::sampling::CounterRandom rnd
        (
            seed_, 0, timeIndex, Pstream::myProcNo(), nNew_++
        );
        const vector& n = wall_->normal(celli);
        vector es, ew;
        frame(celli, es, ew);
        const snowPhysics::dispersion::LocalTurbulence t =
            local(wall_->y()[celli], celli);
        // One draw per statement: the order of the draws is then fixed
        // (the operands of + are unsequenced in C++)
        const scalar zn = rnd.gaussNormal();
        const scalar zs = rnd.gaussNormal();
        const scalar zw = rnd.gaussNormal();
        const scalar gn = hermite_.c*(zn + hermite_.h*zn*zn*zn);
        UTurb =
            t.sigmaNormal_mps*gn*n
          + t.sigmaStreamwise_mps*zs*es
          + t.sigmaSpanwise_mps*zw*ew;
        tTurb = 1;
    }

    return Uc + UTurb;
}


template<class CloudType>
bool Foam::SnowDispersionCRW<CloudType>::step
(
    parcelType& p,
    const scalar dt,
    const point& position0
)
{
    if (stock_ || !p.active() || dt <= 0 || p.tTurb() == 0)
    {
        return false;
    }

    const label celli = p.cell();
    const vector& n = wall_->normal(celli);
    vector es, ew;
    frame(celli, es, ew);

    const scalar y0 = wall_->distance(position0, celli);
    const scalar y1 = wall_->distance(p.position(), celli);

    if (interception_ && y1 < 0.5*p.d() && (p.U() & n) < 0)
    {
        // Interception: the grain's surface touches the wall while its
        // centre moves towards it.  Its centre is carried the rest of the
        // way to the nearest wall face, along -n (tracking stops at the
        // first boundary face; the step fraction is unchanged); on that
        // face the cloud's tracking loop hands it to the patch-interaction
        // model (hitFace after postMove), which decides stick or rebound
        // and books the deposit on that face.
        const scalar dm = p.nParticle()*p.mass();
        p.track(-(y1 + 0.5*p.d())*n, 0);
        if
        (
            p.onBoundaryFace()
         && isA<wallPolyPatch>(p.mesh().boundaryMesh()[p.patch()])
        )
        {
            ++nIntercepted_;
            massIntercepted_ += dm;
            return true;
        }
    }

    using namespace snowPhysics::dispersion;
    const LocalTurbulence t1 = local(y1, celli);
    // Both ends beyond the wall layer (most sub-steps of a vehicle case):
    // the same RANS values, evaluated once
    const scalar uTau = wall_->uTau(celli), nu = nu_[celli];
    const LocalTurbulence t0 =
        ransOnly(y0, uTau, nu, blend_) && ransOnly(y1, uTau, nu, blend_)
      ? t1
      : local(y0, celli);

    vector& UTurb = p.UTurb();

    // Normalised components at the start of the sub-step
    const scalar tiny = ROOTVSMALL;
    // (the wall-normal one is z of the Hermite transform, u = sigma c g(z),
    // for flatness > 3; z = u/sigma for the Gaussian)
    const scalar wn =
        t0.sigmaNormal_mps > tiny
      ? snowPhysics::dispersion::hermiteInverse
        (
            (UTurb & n)/t0.sigmaNormal_mps, hermite_
        )
      : 0;
    const scalar ws =
        t0.sigmaStreamwise_mps > tiny ? (UTurb & es)/t0.sigmaStreamwise_mps : 0;
    const scalar ww =
        t0.sigmaSpanwise_mps > tiny ? (UTurb & ew)/t0.sigmaSpanwise_mps : 0;

    const scalar T = max(t1.T_s, tiny);
    scalar Tn = T, Ts = T, Tw = T;
    if (beta_ > 0)
    {
        // Slip of the parcel through the fluid seen
        const vector slip(p.U() - turb_->U()[celli] - UTurb);
        const scalar slipMag = mag(slip);
        const vector eSlip(slipMag > tiny ? slip/slipMag : vector(Zero));

        // Csanady's u' is the turbulence intensity: sqrt(2 k/3) of the
        // local (anisotropic) rms velocities, for every component
        const scalar uPrime =
            sqrt
            (
                (
                    sqr(t1.sigmaStreamwise_mps) + sqr(t1.sigmaNormal_mps)
                  + sqr(t1.sigmaSpanwise_mps)
                )/3
            );
        Tn = crossingTrajectoryTime(T, slipMag, uPrime, eSlip & n, beta_);
        Ts = crossingTrajectoryTime(T, slipMag, uPrime, eSlip & es, beta_);
        Tw = crossingTrajectoryTime(T, slipMag, uPrime, eSlip & ew, beta_);
    }

    // The drift, reduced for inertial parcels (Stokes time of the parcel)
    scalar drift = t1.dSigmaNormal_dy_1ps;
    if (inertialDrift_)
    {
        const scalar tauP =
            stokesTime(p.rho(), p.d(), this->owner().mu()[celli]);
        drift *= inertialDriftFactor(tauP, Tn);
    }

    // The exact OU step of each component (one set of coefficients for
    // all three without crossing trajectories)
    const OUCoefficients cn = ouCoefficients(dt, Tn);
    const OUCoefficients cs = beta_ > 0 ? ouCoefficients(dt, Ts) : cn;
    const OUCoefficients cw = beta_ > 0 ? ouCoefficients(dt, Tw) : cn;

    // The parcel's own stream at its step count (common random numbers)
    snowPhysics::sampling::CounterRandom rnd
    (
        seed_, 1, p.origProc(), p.origId(), label(p.tTurb())
    );
    p.tTurb() += 1;
    // Wall-normal: the exact OU step (Gaussian) or the Euler step of the
    // normalised non-Gaussian model (flatness > 3)
    const scalar xn = rnd.gaussNormal();
    const scalar wn1 =
        hermite_.h > 0
      ? hermiteNormalisedStep(wn, dt, drift, Tn, hermite_, xn)
      : langevinStep(wn, cn, drift*Tn, xn);
    const scalar ws1 = langevinStep(ws, cs, 0, rnd.gaussNormal());
    const scalar ww1 = langevinStep(ww, cw, 0, rnd.gaussNormal());
    const scalar gn1 = hermite_.c*(wn1 + hermite_.h*wn1*wn1*wn1);

    UTurb =
        t1.sigmaNormal_mps*gn1*n
      + t1.sigmaStreamwise_mps*ws1*es
      + t1.sigmaSpanwise_mps*ww1*ew;

    return false;
}


template<class CloudType>
void Foam::SnowDispersionCRW<CloudType>::intercepted
(
    label& n,
    scalar& mass
) const
{
    n = returnReduce(nIntercepted_, sumOp<label>());
    mass = returnReduce(massIntercepted_, sumOp<scalar>());
}


// ************************************************************************* //
