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

#include "SnowInteraction.H"
#include "SnowMassBalance.H"
#include "SnowResuspension.H"
#include "SnowMultiShot.H"
#include "fvMesh.H"
#include "Time.H"
#include "Pstream.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
const Foam::dictionary&
Foam::SnowInteraction<CloudType>::checkedCoeffs() const
{
    const dictionary& coeffs = this->coeffDict();

    // Misspelt keywords stop the run
    wordList allowed
    ({
        "T", "particleMaterial", "writeFields", "massBalanceTolerance",
        "UrMax", "patches", "U", "writeToFile", "log", "writePrecision",
        "useUserTime", "logInterval", "snowOnSnow", "resuspension",
        "multiShot", "contactTemperature", "agglomerate"
    });
    allowed.append(snowDict::parameterKeys());
    snowDict::checkKeywords(coeffs, allowed);

    // ... and so do keywords given twice (the reader would merge them)
    snowDict::checkDuplicateKeys
    (
        this->owner().particleProperties().filePath(), coeffs
    );
    return coeffs;
}


template<class CloudType>
Foam::snowDeposits& Foam::SnowInteraction<CloudType>::makeDeposits
(
    const dictionary& coeffs
) const
{
    const fvMesh& mesh = this->owner().mesh();

    snowDeposits::settings s;
    s.patches = patches_.patches();
    s.rho = this->owner().constProps().rho0();
    snowDeposits::readSnowOnSnow(coeffs, s);
    s.threshold = patches_.snowOnSnowThresholds(mesh.boundaryMesh().size());
    s.classEdges = SnowResuspension<CloudType>::sizeClasses(coeffs);
    s.write = snowDict::getOrDefault<bool>(coeffs, "writeFields", true);
    if (SnowMultiShot<CloudType>::enabled(coeffs))
    {
        const typename SnowMultiShot<CloudType>::settings ms
        (
            SnowMultiShot<CloudType>::read(coeffs, mesh.time())
        );
        s.shotFactor = ms.shot/ms.window;
        s.spinUp = ms.spinUp;
        s.freezeWallState = true;
    }
    s.melting = walls_.melting();

    // The coldest grain needs the most heat: it bounds a heat where
    // nothing melted
    s.meltHeatPerKg = snowPhysics::meltHeat
    (
        defaults_.ice, min(T_.min(), defaults_.ice.Tm_K)
    );

    return snowDeposits::New(mesh, this->owner().name(), s);
}


template<class CloudType>
void Foam::SnowInteraction<CloudType>::addFunctions
(
    const dictionary& coeffs,
    CloudType& cloud
)
{
    // The per-step work, done by the cloud in every solver
    cloud.functions().append
    (
        new SnowMassBalance<CloudType>(coeffs, cloud, *deposits_)
    );
    if (SnowResuspension<CloudType>::enabled(coeffs))
    {
        cloud.functions().append
        (
            new SnowResuspension<CloudType>
            (
                coeffs.subDict("resuspension"), cloud, *deposits_, contact_,
                patches_, T_, this->UName()
            )
        );
    }
    if (SnowMultiShot<CloudType>::enabled(coeffs))
    {
        cloud.functions().append
        (
            new SnowMultiShot<CloudType>(coeffs, cloud, *deposits_)
        );
    }
}


template<class CloudType>
void Foam::SnowInteraction<CloudType>::checkCollisionWallModel() const
{
    // A DEM pair-collision model with a wall model (DPMFoam, colliding
    // clouds) resolves the wall contacts itself: its wall force keeps the
    // parcels off the walls and this model sees no impact
    const dictionary& sm = this->owner().subModelProperties();
    const word collision
    (
        snowDict::getOrDefault<word>(sm, "collisionModel", "none")
    );
    if (collision == "none")
    {
        return;
    }

    const dictionary& coeffs = sm.optionalSubDict(collision + "Coeffs");
    if (coeffs.found("wallModel", keyType::LITERAL))
    {
        WarningInFunction
            << "Cloud " << this->owner().name() << ": the collision model "
            << collision << " has the wall model "
            << snowDict::get<word>(coeffs, "wallModel")
            << ", which handles the wall contacts (a soft-sphere force):"
            << " parcels are kept off the walls and snowInteraction will see"
            << " no impacts, so no snow sticks." << nl
            << "    For snow physics at the walls use collisionModel none (or"
            << " a stochastic collision model) with snowInteraction"
            << " (README, \"Colliding clouds\")." << endl;
    }
}


template<class CloudType>
void Foam::SnowInteraction<CloudType>::removeParcel
(
    parcelType& p,
    bool& keepParticle,
    const label ri,
    const label facei,
    const snowPatchCounters::event event
)
{
    const label patchi = patches_.patches()[ri];
    const scalar dm = p.nParticle()*p.mass();
    snowPatchCounters& counters = deposits_->counters();

    keepParticle = false;
    p.active(false);
    p.U() = Zero;

    if (event == snowPatchCounters::escape)
    {
        counters.add(ri, event, dm);
        return;
    }

    // Multi-shot: the deposit (or melt) of the window stands for a shot
    const scalar F = deposits_->exposureFactor
    (
        this->owner().db().time().value(), p.typeId()
    );
    if (event == snowPatchCounters::melted)
    {
        // The sensible and latent heat the grain takes
        const scalar q =
            snowPhysics::meltHeat(patches_[ri].parameters().ice, T_[p.cell()]);
        deposits_->addMelt(patchi, facei, F*dm, F*dm*q);
    }
    else
    {
        deposits_->addDeposit(patchi, facei, F*dm, p.d(), F*p.nParticle());
    }
    counters.add(ri, event, F*dm);
    if (F != 1)
    {
        counters.addMass(ri, snowPatchCounters::extrapolated, (F - 1)*dm);
    }
}


template<class CloudType>
Foam::scalar Foam::SnowInteraction<CloudType>::restitution
(
    const parcelType& p,
    const label ri,
    const label facei,
    const scalar Vn,
    bool& stick
)
{
    const snowPatchSettings& s = patches_[ri];

    // The regime map at the parcel's size, density and contact temperature
    warnings_.checkImpact(ri, p.d(), Vn);
    const scalar T = contact_.temperature(ri, facei, T_[p.cell()]);
    scalar W, Estar;
    contact_.properties(ri, facei, T, W, Estar);

    snowPhysics::RegimeParameters par(s.parameters());
    if (s.agglomerate().active)
    {
        // An agglomerate: V_s,agg = f(N, Z, lambda) V_s,single of its
        // primary grains through VsScale (closed form, on the stack)
        const snowPhysics::Interaction& ice = contact_.iceOnIce();
        const scalar lambda = snowPhysics::stickEnergyRatio
        (
            W, Estar, ice.Wadh_Jm2, ice.Estar(T)
        );
        const snowPhysics::AgglomerateImpact a =
            snowPhysics::agglomerateImpact
            (
                s.agglomerate().model, p.d(), p.rho(), lambda
            );
        if (a.N > 1)
        {
            warnings_.checkAgglomerate(ri, lambda);
        }
        par.VsScale *= a.VsScale;
    }

    const snowPhysics::ImpactResult r =
        snowPhysics::evaluateWith(W, Estar, par, Vn, 0.5*p.d(), p.rho(), T);
    stick = r.stick;
    return r.en;
}


template<class CloudType>
void Foam::SnowInteraction<CloudType>::writeReport
(
    Ostream& out,
    const snowPatchCounters::totals& t,
    const List<snowPhysics::statistics::Estimate>& est,
    const List<snowPhysics::statistics::Estimate>& estMelt,
    const List<snowPhysics::statistics::Estimate>& estHeat,
    const scalar drivingTime,
    const scalar wM
) const
{
    const polyBoundaryMesh& bMesh = this->owner().mesh().boundaryMesh();
    const scalar perSecond = drivingTime > 0 ? 1/drivingTime : 0;

    forAll(est, ri)
    {
        out << "      - " << bMesh[patches_.patches()[ri]].name() << ": ";
        snowPatchCounters::writeLine(out, t, ri);
        out << nl;
    }

    out << "    Snow deposits (net; 95 % interval from the parcel"
        << " statistics, or the 95 % upper bound where nothing stuck; the"
        << " largest possible parcel " << wM << " kg):" << nl;
    forAll(est, ri)
    {
        if (!patches_[ri].collects())
        {
            continue;
        }
        const snowPhysics::statistics::Estimate& e = est[ri];
        out << "      deposit " << bMesh[patches_.patches()[ri]].name() << ": ";
        if (e.n > 0)
        {
            out << e.mass_kg << " kg, 95 % [" << e.interval.lower_kg << ", "
                << e.interval.upper_kg << "] kg, " << e.n << " parcels"
                << (e.tailDominated ? " (one unseen parcel would dominate)" : "");
        }
        else if (e.largest_kg > 0)
        {
            out << "0 kg (< " << e.upperBound_kg << " kg, 95 %)";
        }
        else
        {
            out << "0 kg (no parcel present or injected yet: nothing can"
                << " deposit)";
        }
        out << nl;
    }

    if (!walls_.melting())
    {
        return;
    }
    out << "    Snow melt on the heated walls (melt water and mean heater"
        << " power since time 0 over " << drivingTime << " s of driving; 95 %"
        << " intervals from the parcel statistics, or the 95 % upper bound"
        << " where nothing melted):" << nl;
    forAll(est, ri)
    {
        if (!walls_.heated(ri))
        {
            continue;
        }
        const snowPhysics::statistics::Estimate& em = estMelt[ri];
        const snowPhysics::statistics::Estimate& eq = estHeat[ri];
        out << "      melt " << bMesh[patches_.patches()[ri]].name() << ": ";
        if (em.n > 0)
        {
            out << em.mass_kg << " kg [" << em.interval.lower_kg << ", "
                << em.interval.upper_kg << "], heat " << eq.mass_kg
                << " J, power " << eq.mass_kg*perSecond << " W ["
                << eq.interval.lower_kg*perSecond << ", "
                << eq.interval.upper_kg*perSecond << "], "
                << eq.mass_kg*perSecond/walls_.area(ri) << " W/m2, "
                << em.n << " parcels";
        }
        else if (em.largest_kg > 0)
        {
            out << "0 kg (< " << em.upperBound_kg << " kg, 95 %), power 0 W"
                << " (< " << eq.upperBound_kg*perSecond << " W, 95 %)";
        }
        else
        {
            out << "0 kg, power 0 W (no parcel present or injected yet)";
        }
        out << nl;
    }
}


template<class CloudType>
void Foam::SnowInteraction<CloudType>::writeRow
(
    const snowPatchCounters::totals& t,
    const List<snowPhysics::statistics::Estimate>& est,
    const List<snowPhysics::statistics::Estimate>& estMelt,
    const List<snowPhysics::statistics::Estimate>& estHeat,
    const scalar drivingTime,
    const scalar wM
)
{
    // The upper end, or the 95 % upper bound where nothing was booked
    auto upper = [](const snowPhysics::statistics::Estimate& e)
    {
        return e.n > 0 ? e.interval.upper_kg : e.upperBound_kg;
    };
    const scalar perSecond = drivingTime > 0 ? 1/drivingTime : 0;

    Ostream& os = this->file();
    this->writeCurrentTime(os);
    forAll(est, ri)
    {
        snowPatchCounters::writeRow(os, t, ri);
        os  << tab << est[ri].mass_kg << tab << est[ri].standardError_kg
            << tab << est[ri].interval.lower_kg << tab << upper(est[ri]);
        if (walls_.heated(ri))
        {
            const snowPhysics::statistics::Estimate& em = estMelt[ri];
            const snowPhysics::statistics::Estimate& eq = estHeat[ri];
            os  << tab << em.standardError_kg << tab << em.interval.lower_kg
                << tab << upper(em) << tab << eq.mass_kg << tab
                << eq.standardError_kg << tab << eq.mass_kg*perSecond << tab
                << eq.standardError_kg*perSecond << tab
                << eq.interval.lower_kg*perSecond << tab
                << upper(eq)*perSecond << tab
                << eq.mass_kg*perSecond/walls_.area(ri);
        }
    }
    os  << tab << wM << endl;
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

template<class CloudType>
void Foam::SnowInteraction<CloudType>::writeFileHeader(Ostream& os)
{
    this->writeHeader(os, "Snow patch interaction, totals since the start");
    this->writeHeaderValue(os, "Model", this->modelType());
    this->writeHeaderValue(os, "Mass unit", "kg");
    this->writeHeader
    (
        os,
        "massDeposited: net deposit (stuck - removed), with its standard"
        " error and 95 % interval from the parcel statistics (upper end: the"
        " 95 % upper bound where nothing stuck); largestContribution: the"
        " largest mass one parcel can add, w_M (docs/physics.md)"
    );
    if (walls_.melting())
    {
        this->writeHeader
        (
            os,
            "Heated patches: massMelted (melt water [kg]) with its standard"
            " error and 95 % interval; meltHeat [J] (sensible + latent) with"
            " its standard error; heatPower [W] = meltHeat/driving time since"
            " time 0, with its standard error and 95 % interval; heatFlux"
            " [W/m2] = heatPower/patch area"
        );
    }
    this->writeCommented(os, "Time");

    const polyBoundaryMesh& bMesh = this->owner().mesh().boundaryMesh();
    wordList columns;
    forAll(patches_.patches(), ri)
    {
        const word& name = bMesh[patches_.patches()[ri]].name();
        columns.append(snowPatchCounters::columnNames(name));
        for
        (
            const char* col
          : {
                "massDeposited", "massDepositedStdErr", "massDepositedLow95",
                "massDepositedHigh95"
            }
        )
        {
            columns.append(name + "_" + col);
        }
        if (walls_.heated(ri))
        {
            for
            (
                const char* col
              : {
                    "massMeltedStdErr", "massMeltedLow95", "massMeltedHigh95",
                    "meltHeat", "meltHeatStdErr", "heatPower",
                    "heatPowerStdErr", "heatPowerLow95", "heatPowerHigh95",
                    "heatFlux"
                }
            )
            {
                columns.append(name + "_" + col);
            }
        }
    }
    columns.append("largestContribution");
    for (const word& c : columns)
    {
        this->writeTabbed(os, c);
    }
    os  << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::SnowInteraction<CloudType>::SnowInteraction
(
    const dictionary& dict,
    CloudType& cloud
)
:
    PatchInteractionModel<CloudType>(dict, cloud, typeName),
    particleMaterial_
    (
        snowDict::readMaterial(checkedCoeffs(), "particleMaterial", "ice")
    ),
    defaults_
    (
        snowDict::readParameters
        (
            this->coeffDict(), snowPhysics::RegimeParameters()
        )
    ),
    patches_
    (
        this->coeffDict(), cloud.mesh().boundaryMesh(), defaults_,
        particleMaterial_
    ),
    T_(this->coeffDict(), cloud.mesh(), patches_.parameterSets(defaults_)),
    walls_(this->coeffDict(), cloud.mesh(), patches_, T_, particleMaterial_),
    logInterval_
    (
        snowDict::readLabelAtLeast(this->coeffDict(), "logInterval", 1, 0)
    ),
    UrMax_
    (
        snowDict::readBounded
        (
            this->coeffDict(), "UrMax", 0, 0, snowDict::unbounded
        )
    ),
    deposits_(&makeDeposits(this->coeffDict())),
    contact_(patches_, walls_, *deposits_, particleMaterial_),
    warnings_
    (
        wordList
        (
            UIndirectList<word>
            (
                cloud.mesh().boundaryMesh().names(), patches_.patches()
            )
        )
    )
{
    const dictionary& coeffs = this->coeffDict();

    // The totals of a restart (model properties)
    for (label e = 0; e < snowPatchCounters::nEvents; ++e)
    {
        const word& name = snowPatchCounters::eventNames[e];
        scalarList n(patches_.size(), Zero);
        scalarList m(patches_.size(), Zero);
        this->getModelProperty("n" + name, n);
        this->getModelProperty("mass" + name, m);
        deposits_->counters().setTotal0(snowPatchCounters::event(e), n, m);
    }
    deposits_->restoreParcelMassSeen
    (
        this->getModelProperty("parcelMassMax", scalar(0)),
        this->getModelProperty("parcelMassMaxResuspended", scalar(0))
    );

    // The time series is written unless switched off (writeToFile false)
    this->writeToFile_ =
        Pstream::master()
     && snowDict::getOrDefault<bool>(coeffs, "writeToFile", true);
    if (this->writeToFile_)
    {
        this->filePtr_ = this->createFile(this->fileName_);
    }

    addFunctions(coeffs, cloud);
    checkCollisionWallModel();

    Info<< "    Snow interaction: particle material "
        << particleMaterial_.name << ", T = " << T_.description().c_str()
        << nl;
    patches_.print(cloud.mesh().boundaryMesh(), Info);
    if (deposits_->setup().snowOnSnow)
    {
        Info<< "      snow on snow: on (layer coverage "
            << deposits_->setup().layerCoverage << ")" << nl;
    }
    walls_.print(cloud.mesh().boundaryMesh(), patches_, T_, Info);
    Info<< endl;
}


template<class CloudType>
Foam::SnowInteraction<CloudType>::SnowInteraction
(
    const SnowInteraction<CloudType>& pim
)
:
    PatchInteractionModel<CloudType>(pim),
    particleMaterial_(pim.particleMaterial_),
    defaults_(pim.defaults_),
    patches_(pim.patches_),
    T_(pim.T_),
    walls_(pim.walls_),
    logInterval_(pim.logInterval_),
    UrMax_(pim.UrMax_),
    deposits_(pim.deposits_),
    contact_(patches_, walls_, *deposits_, particleMaterial_),
    warnings_(pim.warnings_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
bool Foam::SnowInteraction<CloudType>::correct
(
    parcelType& p,
    const polyPatch& pp,
    bool& keepParticle
)
{
    const label ri = patches_.index(pp.index());
    if (ri < 0)
    {
        return false;
    }

    const snowPatchSettings& s = patches_[ri];
    if (s.type() == snowPatchSettings::kind::escape)
    {
        removeParcel(p, keepParticle, ri, -1, snowPatchCounters::escape);
        return true;
    }

    // Velocity relative to the (possibly moving) wall, and its parts
    vector nw;
    vector Up;
    this->owner().patchData(p, pp, nw, Up);

    vector& U = p.U();
    const vector Urel(U - Up);
    const scalar Vn = Urel & nw;             // > 0: towards the wall
    if (Vn <= 0)
    {
        // Moving away from (or along) the wall: not an impact
        return true;
    }

    const label facei = pp.whichFace(p.face());
    const scalar dm = p.nParticle()*p.mass();
    deposits_->addImpact(pp.index(), facei, Vn, dm, p.typeId());
    deposits_->counters().add(ri, snowPatchCounters::impact, dm);

    // A heated face (Twall >= T_m) melts the grain
    if (walls_.melts(ri, facei))
    {
        removeParcel(p, keepParticle, ri, facei, snowPatchCounters::melted);
        return true;
    }

    // UrMax (the stock models' keyword, v2012): a parcel hitting a moving
    // wall slower than UrMax relative to it rides the wall: stuck, booked
    bool stick =
        s.type() == snowPatchSettings::kind::stick
     || (UrMax_ > 0 && mag(Up) > 0 && mag(Urel) < UrMax_);

    const vector Ut(Urel - Vn*nw);
    if (!stick && s.type() == snowPatchSettings::kind::rebound)
    {
        U = Up - s.e()*Vn*nw + (1 - s.mu())*Ut;
        deposits_->counters().add(ri, snowPatchCounters::rebound, dm);
        return true;
    }

    const scalar en = stick ? 0 : restitution(p, ri, facei, Vn, stick);
    if (stick)
    {
        removeParcel(p, keepParticle, ri, facei, snowPatchCounters::stick);
        return true;
    }

    const scalar magUt = mag(Ut);
    vector UtOut(Zero);
    if (magUt > VSMALL)
    {
        const snowPhysics::TangentialResult t =
            snowPhysics::tangentialRebound(magUt, Vn, en, s.mu());
        UtOut = (t.vtOut_ms/magUt)*Ut;
    }

    U = Up - en*Vn*nw + UtOut;
    deposits_->counters().add(ri, snowPatchCounters::rebound, dm);
    return true;
}


template<class CloudType>
void Foam::SnowInteraction<CloudType>::info(SNOWFOAM_PIM_INFO_ARGS)
{
    SNOWFOAM_PIM_INFO_BEGIN;
    Ostream& out = SNOWFOAM_PIM_INFO_STREAM;

    const Time& time = this->owner().db().time();
    const snowPatchCounters::totals t = deposits_->counters().global();
    typedef snowDeposits::sumKind sk;

    // The parcels in flight bound what one parcel can add (w_M)
    for (const parcelType& p : this->owner())
    {
        deposits_->noteParcel(p.nParticle()*p.mass(), p.typeId());
    }
    const scalar wM = deposits_->largestContribution(sk::deposit);

    // The deposits, melt water and melt heat with their uncertainty: one
    // call for every patch and kind, one reduction (on every processor)
    const labelList& patches = patches_.patches();
    const bool melting = walls_.melting();
    const label nPatches = patches.size();
    List<sk> kinds(1, sk::deposit);
    if (melting)
    {
        kinds.append(sk::melt);
        kinds.append(sk::heat);
    }
    const List<snowPhysics::statistics::Estimate> all
    (
        deposits_->patchEstimates(kinds, patches)
    );
    const List<snowPhysics::statistics::Estimate> est
    (
        SubList<snowPhysics::statistics::Estimate>(all, nPatches)
    );
    List<snowPhysics::statistics::Estimate> estMelt, estHeat;
    scalar td = 0;
    if (melting)
    {
        deposits_->refreshHeatFlux(time.value());
        estMelt = SubList<snowPhysics::statistics::Estimate>
        (
            all, nPatches, nPatches
        );
        estHeat = SubList<snowPhysics::statistics::Estimate>
        (
            all, nPatches, 2*nPatches
        );
        td = deposits_->drivingTime(time.value());
    }

    // One line every step: the totals over all patches
    out << "    Snow interaction (impacts, stuck, rebound, escaped, removed,"
        << " extrapolated, melted; number / mass [kg]): ";
    snowPatchCounters::writeLine(out, t, -1);
    out << nl;

    // The per-patch table every logInterval steps and at write times
    if
    (
        time.writeTime()
     || (logInterval_ > 0 && time.timeIndex() % logInterval_ == 0)
    )
    {
        writeReport(out, t, est, estMelt, estHeat, td, wM);
    }
    out << flush;

    if (this->writeToFile())
    {
        if (!this->writtenHeader_)
        {
            writeFileHeader(this->file());
            this->writtenHeader_ = true;
        }
        writeRow(t, est, estMelt, estHeat, td, wM);
    }

    if (time.writeTime())
    {
        // Global totals as model properties (for restart)
        for (label e = 0; e < snowPatchCounters::nEvents; ++e)
        {
            const word& name = snowPatchCounters::eventNames[e];
            const snowPatchCounters::event ev = snowPatchCounters::event(e);
            this->setModelProperty("n" + name, t.numbers(ev));
            this->setModelProperty("mass" + name, t.masses(ev));
        }
        this->setModelProperty
        (
            "parcelMassMax",
            returnReduce(deposits_->parcelMassSeen(), maxOp<scalar>())
        );
        this->setModelProperty
        (
            "parcelMassMaxResuspended",
            returnReduce(deposits_->parcelMassSeenOnce(), maxOp<scalar>())
        );
        deposits_->counters().store(t);
    }
}


// ************************************************************************* //
