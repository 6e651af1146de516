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

#include "SnowParcelWork.H"
#include "snowDictionary.H"
#include "volFields.H"
#include "Pstream.H"
#include "processorPolyPatch.H"
#include "labelIOList.H"
#include "snowDecomposition.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <vector>

namespace
{
    //- The steady clock [ns]
    inline long long snowSteadyNs()
    {
        return std::chrono::duration_cast<std::chrono::nanoseconds>
        (
            std::chrono::steady_clock::now().time_since_epoch()
        ).count();
    }

    //- Largest time booked for one parcel step [ns]: a longer gap is a
    //  preemption or other work, not the step's
    constexpr long long snowMaxStepNs = 100000;
}

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
void Foam::SnowParcelWork<CloudType>::readDecomposition
(
    const dictionary& dict
)
{
    if (!dict.found("decomposition", keyType::LITERAL))
    {
        return;
    }
    if (!dict.isDict("decomposition"))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'decomposition' in dictionary " << dict.name()
            << " must be a dictionary with the entries nProcs, slabs,"
            << " direction, windows, maxSlabs, transferCost and file"
            << exit(FatalIOError);
    }
    const dictionary& d = dict.subDict("decomposition");
    snowDict::checkKeywords
    (
        d,
        wordList
        ({
            "nProcs", "slabs", "direction", "windows", "maxSlabs",
            "transferCost", "file"
        }),
        "the decomposition of the snowParcelWork cloud function "
      + this->modelName()
    );
    if (!d.found("nProcs", keyType::LITERAL))
    {
        FatalIOErrorInFunction(d)
            << "Entry 'nProcs' (the number of processors, an integer >= 1)"
            << " is missing in dictionary " << d.name() << exit(FatalIOError);
    }
    decompProcs_ = snowDict::readLabelAtLeast(d, "nProcs", 1, 1);

    // slabs: an integer >= 1 or auto
    const entry* slabsEntry = d.findEntry("slabs", keyType::LITERAL);
    if (slabsEntry && slabsEntry->isStream())
    {
        const ITstream& is = slabsEntry->stream();
        if (is.size() == 1 && is[0].isWord())
        {
            if (is[0].wordToken() != "auto")
            {
                FatalIOErrorInFunction(d)
                    << "Entry 'slabs' " << is[0].wordToken()
                    << " in dictionary " << d.name() << " is not valid:"
                    << " valid are an integer >= 1 or auto"
                    << exit(FatalIOError);
            }
            autoSlabs_ = true;
        }
    }
    if (!autoSlabs_)
    {
        decompSlabs_ = snowDict::readLabelAtLeast(d, "slabs", 1, 1);
    }

    const label i = snowDict::readChoice
    (
        d, "direction", "y", wordList({"x", "y", "z", "auto"})
    );
    autoDir_ = (i == 3);
    decompDir_ = autoDir_ ? direction(vector::Y) : direction(i);

    if (autoSlabs_ || autoDir_)
    {
        nWindows_ = snowDict::readLabelAtLeast(d, "windows", 8, 2);
        maxSlabs_ = snowDict::readLabelAtLeast(d, "maxSlabs", 8, 1);
        transferCost_ =
            snowDict::readBounded(d, "transferCost", 20, 0, GREAT);
        windowSteps_.setSize(nWindows_);
        for (scalarField& w : windowSteps_)
        {
            w.setSize(steps_.size(), Zero);
        }
        faceCrossings_.setSize(this->owner().mesh().nInternalFaces(), Zero);
    }
    else
    {
        for (const word key : {"windows", "maxSlabs", "transferCost"})
        {
            if (d.found(key, keyType::LITERAL))
            {
                FatalIOErrorInFunction(d)
                    << "Entry '" << key << "' in dictionary " << d.name()
                    << " is used only with 'slabs auto;' or"
                    << " 'direction auto;'" << exit(FatalIOError);
            }
        }
    }
    decompFile_ =
        snowDict::getOrDefault<word>(d, "file", word("cellDecomposition"));
}


template<class CloudType>
void Foam::SnowParcelWork<CloudType>::writeDecomposition() const
{
    if (decompProcs_ < 1)
    {
        return;
    }
    if (Pstream::parRun())
    {
        WarningInFunction
            << "snowParcelWork " << this->modelName() << ": the cyclic-slab"
            << " decomposition (constant/" << decompFile_ << ") is written"
            << " by a serial run only (it lists the cells of the"
            << " undecomposed mesh): not written" << endl;
        return;
    }

    const fvMesh& mesh = this->owner().mesh();
    std::vector<std::vector<double>> coord(3);
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (autoDir_ || d == decompDir_)
        {
            const scalarField x(mesh.C().primitiveField().component(d));
            coord[d].assign(x.begin(), x.end());
        }
    }
    const std::vector<double> work(steps_.begin(), steps_.end());

    // The cost of a transfer in the units of the work: parcel steps, or
    // their mean time (measure time)
    const scalar transferCostWork =
        measureTime_ && nSteps_ > 0
      ? transferCost_*sum(steps_)/nSteps_
      : transferCost_;

    direction dir = decompDir_;
    label slabs = decompSlabs_;
    std::vector<int> proc;
    std::vector<double> sums;
    try
    {
        namespace sd = snowPhysics::decomposition;
        if (autoSlabs_ || autoDir_)
        {
            std::vector<std::vector<double>> windows;
            for (const scalarField& w : windowSteps_)
            {
                windows.emplace_back(w.begin(), w.end());
            }
            sd::FaceCrossings faces;
            faces.owner.assign
            (
                mesh.faceOwner().begin(),
                mesh.faceOwner().begin() + mesh.nInternalFaces()
            );
            faces.neighbour.assign
            (
                mesh.faceNeighbour().begin(), mesh.faceNeighbour().end()
            );
            faces.crossings.assign
            (
                faceCrossings_.begin(), faceCrossings_.end()
            );
            // The candidates: every direction (direction auto) or the
            // given one (coord holds only that); 1..maxSlabs slabs (slabs
            // auto) or the given count
            const std::vector<sd::SlabChoice> shown = sd::bestCyclicSlabs
            (
                coord, windows, int(decompProcs_),
                autoSlabs_ ? 1 : int(decompSlabs_),
                autoSlabs_ ? int(maxSlabs_) : int(decompSlabs_),
                &faces, transferCostWork
            );
            dir = direction(shown[0].direction);
            slabs = shown[0].slabs;
            Info<< "    cyclic slabs chosen from " << nWindows_
                << " time windows and the face crossings (a transfer costs "
                << transferCost_ << " parcel steps; best first: direction x"
                << " slabs: rating, window efficiency, transfers):";
            for (std::size_t k = 0; k < shown.size() && k < 6; ++k)
            {
                Info<< " " << vector::componentNames[shown[k].direction]
                    << " x " << shown[k].slabs << ": " << shown[k].rating
                    << ", " << shown[k].efficiency << ", "
                    << shown[k].transfers
                    << (k + 1 < shown.size() && k < 5 ? ";" : "");
            }
            Info<< nl;
        }
        proc = sd::cyclicSlabs(coord[dir], work, int(decompProcs_), int(slabs));
        sums = sd::processorWork(proc, work, int(decompProcs_));
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << "snowParcelWork " << this->modelName() << ": " << e.what()
            << exit(FatalError);
    }

    labelIOList decomp
    (
        IOobject
        (
            decompFile_,
            mesh.facesInstance(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        label(proc.size())
    );
    forAll(decomp, celli)
    {
        decomp[celli] = proc[celli];
    }
    decomp.write();

    scalar total = 0, highest = 0;
    scalarList perProc(label(sums.size()));
    forAll(perProc, proci)
    {
        perProc[proci] = sums[proci];
        total += perProc[proci];
        highest = max(highest, perProc[proci]);
    }
    const scalar mean = total/decompProcs_;
    Info<< "    cyclic slabs: " << decompProcs_ << " processors x "
        << slabs << " slabs along " << vector::componentNames[dir]
        << ", written as " << decomp.objectPath()
        << (
               measureTime_
             ? "; measured work [ns] per processor "
             : "; parcel steps per processor "
           )
        << perProc << ", imbalance max/mean "
        << (mean > 0 ? highest/mean : scalar(1)) << nl;
}


template<class CloudType>
Foam::label Foam::SnowParcelWork<CloudType>::window() const
{
    const Time& runTime = this->owner().mesh().time();
    const scalar span = runTime.endTime().value() - startTime_;
    if (!(span > 0))
    {
        return 0;
    }
    const scalar f = (runTime.value() - startTime_)/span;
    return min(max(label(f*nWindows_), label(0)), nWindows_ - 1);
}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

template<class CloudType>
void Foam::SnowParcelWork<CloudType>::write()
{
    const fvMesh& mesh = this->owner().mesh();

    volScalarField field
    (
        IOobject
        (
            fieldName_,
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        mesh,
        dimensionedScalar(dimless, Zero)
    );
    field.primitiveFieldRef() = steps_;
    field.write();

    // Totals: the cloud's and per processor (of the work: the count, or
    // the measured time)
    const scalar local = sum(steps_);
    const scalar nTotal = returnReduce(nSteps_, sumOp<scalar>());
    label cellsLocal = 0;
    forAll(steps_, celli)
    {
        if (steps_[celli] > 0)
        {
            ++cellsLocal;
        }
    }
    const scalar total = returnReduce(local, sumOp<scalar>());
    const label cells = returnReduce(cellsLocal, sumOp<label>());
    const scalar lowest = returnReduce(local, minOp<scalar>());
    const scalar highest = returnReduce(local, maxOp<scalar>());
    const scalar mean = total/Pstream::nProcs();
    const scalar transfers = returnReduce(transfers_, sumOp<scalar>());
    const label nSteps = mesh.time().timeIndex() - startIndex_;

    Info<< "Parcel work of cloud " << this->owner().name() << " ("
        << this->modelName() << "): " << nTotal << " parcel steps in "
        << cells << " cells, written as " << fieldName_;
    if (measureTime_)
    {
        Info<< " (measured time of the steps: " << 1e-9*total << " s,"
            << " the weights in ns per cell)";
    }
    Info<< nl
        << "    per processor" << (measureTime_ ? " (measured time [ns])" : "")
        << ": min " << lowest << ", max " << highest
        << ", imbalance max/mean "
        << (mean > 0 ? highest/mean : scalar(1)) << nl
        << "    processor transfers: " << transfers << " parcels in "
        << nSteps << " time steps, "
        << (nSteps > 0 ? transfers/nSteps : scalar(0)) << " per step" << nl;

    // Step-wise balance (parallel): the busiest processor of each step
    if (Pstream::parRun())
    {
        List<scalarField> all(Pstream::nProcs());
        all[Pstream::myProcNo()] = stepWork_;
        Pstream::gatherList(all);

        scalar sumMax = 0;
        scalar sumMean = 0;
        label nCommon = stepWork_.size();
        if (Pstream::master())
        {
            forAll(all, proci)
            {
                nCommon = min(nCommon, all[proci].size());
            }
            for (label t = 0; t < nCommon; ++t)
            {
                scalar highestt = 0;
                scalar sumt = 0;
                forAll(all, proci)
                {
                    highestt = max(highestt, all[proci][t]);
                    sumt += all[proci][t];
                }
                sumMax += highestt;
                sumMean += sumt/all.size();
            }
        }
        Info<< "    step-wise balance: the busiest processor's work summed"
            << " over " << nCommon << " time steps / the mean's "
            << (sumMean > 0 ? sumMax/sumMean : scalar(1)) << nl;
    }

    writeDecomposition();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::SnowParcelWork<CloudType>::SnowParcelWork
(
    const dictionary& dict,
    CloudType& owner,
    const word& modelName
)
:
    CloudFunctionObject<CloudType>(dict, owner, modelName, typeName),
    fieldName_
    (
        snowDict::getOrDefault<word>(dict, "field", word("parcelSteps"))
    ),
    measureTime_(false),
    steps_(owner.mesh().nCells(), Zero),
    nSteps_(0),
    lastNs_(0),
    transfers_(0),
    startIndex_(owner.mesh().time().timeIndex()),
    decompProcs_(0),
    decompSlabs_(1),
    decompDir_(vector::Y),
    decompFile_("cellDecomposition"),
    autoSlabs_(false),
    autoDir_(false),
    nWindows_(0),
    maxSlabs_(8),
    windowSteps_(),
    transferCost_(20),
    faceCrossings_(),
    startTime_(owner.mesh().time().value()),
    window_(0),
    stepWork_()
{
    snowDict::checkKeywords
    (
        dict,
        wordList({"type", "field", "measure", "decomposition"}),
        "the snowParcelWork cloud function " + modelName
    );

    measureTime_ =
        snowDict::readChoice
        (
            dict, "measure", "steps", wordList({"steps", "time"})
        ) == 1;

    // The field must not overwrite a field of the case (U, k, ...)
    if (owner.mesh().template foundObject<regIOobject>(fieldName_))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'field' " << fieldName_ << " in dictionary "
            << dict.name() << " is the name of a field of the case: choose"
            << " a name that is not one of " << owner.mesh().sortedNames()
            << nl << exit(FatalIOError);
    }

    readDecomposition(dict);

    Info<< "    snowParcelWork " << modelName << ": "
        << (
               measureTime_
             ? "measured time of the parcel steps [ns]"
             : "parcel steps"
           )
        << " per cell written as " << fieldName_ << " at write times" << nl;
}


template<class CloudType>
Foam::SnowParcelWork<CloudType>::SnowParcelWork
(
    const SnowParcelWork<CloudType>& spw
)
:
    CloudFunctionObject<CloudType>(spw),
    fieldName_(spw.fieldName_),
    measureTime_(spw.measureTime_),
    steps_(spw.steps_),
    nSteps_(spw.nSteps_),
    lastNs_(spw.lastNs_),
    transfers_(spw.transfers_),
    startIndex_(spw.startIndex_),
    decompProcs_(spw.decompProcs_),
    decompSlabs_(spw.decompSlabs_),
    decompDir_(spw.decompDir_),
    decompFile_(spw.decompFile_),
    autoSlabs_(spw.autoSlabs_),
    autoDir_(spw.autoDir_),
    nWindows_(spw.nWindows_),
    maxSlabs_(spw.maxSlabs_),
    windowSteps_(spw.windowSteps_),
    transferCost_(spw.transferCost_),
    faceCrossings_(spw.faceCrossings_),
    startTime_(spw.startTime_),
    window_(spw.window_),
    stepWork_(spw.stepWork_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::SnowParcelWork<CloudType>::preEvolve(SNOWFOAM_CFO_EVOLVE_ARGS)
{
    if (nWindows_ > 0)
    {
        window_ = window();
    }
    if (measureTime_)
    {
        lastNs_ = snowSteadyNs();
    }
    if (Pstream::parRun())
    {
        stepWork_.append(0);
    }
    CloudFunctionObject<CloudType>::preEvolve(SNOWFOAM_CFO_EVOLVE_PASS);
}


template<class CloudType>
SNOWFOAM_CFO_HOOK_RETURN Foam::SnowParcelWork<CloudType>::postPatch
(
    const typename CloudType::parcelType&,
    const polyPatch& pp,
    SNOWFOAM_CFO_HOOK_KEEP_ARGS
)
{
    if (isA<processorPolyPatch>(pp))
    {
        transfers_ += 1;
    }

    SNOWFOAM_CFO_HOOK_KEEP(true);
}


template<class CloudType>
SNOWFOAM_CFO_HOOK_RETURN Foam::SnowParcelWork<CloudType>::postFace
(
    const typename CloudType::parcelType& p,
    SNOWFOAM_CFO_HOOK_KEEP_ARGS
)
{
    if (nWindows_ > 0)
    {
        const label facei = p.face();
        if (facei >= 0 && facei < faceCrossings_.size())
        {
            faceCrossings_[facei] += 1;
        }
    }

    SNOWFOAM_CFO_HOOK_KEEP(true);
}


template<class CloudType>
SNOWFOAM_CFO_HOOK_RETURN Foam::SnowParcelWork<CloudType>::postMove
(
    typename CloudType::parcelType& p,
    const scalar,
    const point&,
    SNOWFOAM_CFO_HOOK_KEEP_ARGS
)
{
    scalar w = 1;
    if (measureTime_)
    {
        const long long now = snowSteadyNs();
        w = scalar(std::min(now - lastNs_, snowMaxStepNs));
        lastNs_ = now;
    }
    nSteps_ += 1;
    steps_[p.cell()] += w;
    if (stepWork_.size())
    {
        stepWork_.last() += w;
    }
    if (nWindows_ > 0)
    {
        windowSteps_[window_][p.cell()] += w;
    }

    SNOWFOAM_CFO_HOOK_KEEP(true);
}


// ************************************************************************* //
