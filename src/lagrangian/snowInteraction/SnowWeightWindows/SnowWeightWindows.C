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

#include "SnowWeightWindows.H"
#include "snowDeposits.H"
#include "snowDictionary.H"
#include "IOdictionary.H"
#include "Pstream.H"
#include "DynamicList.H"
#include "scalarField.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
Foam::label Foam::SnowWeightWindows<CloudType>::regionOf
(
    const point& x
) const
{
    label best = importance_.size() - 1;
    forAll(boxes_, i)
    {
        if
        (
            (
                best == importance_.size() - 1
             || importance_[i] > importance_[best]
            )
         && boxes_[i].contains(x)
        )
        {
            best = i;
        }
    }
    return best;
}


template<class CloudType>
void Foam::SnowWeightWindows<CloudType>::sensorBoxes
(
    const dictionary& dict,
    const scalar margin,
    const scalar importance
)
{
    const fvMesh& mesh = this->owner().mesh();
    const polyBoundaryMesh& bMesh = mesh.boundaryMesh();

    IOobject io
    (
        "snowSensorsDict",
        mesh.time().system(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (!io.typeHeaderOk<IOdictionary>(true))
    {
        FatalIOErrorInFunction(dict)
            << "snowWeightWindows " << this->modelName() << " ("
            << dict.name() << "): no entry 'regions' and no"
            << " system/snowSensorsDict to take the sensors' boxes from."
            << nl << "    Give regions { <name> { box (min) (max);"
            << " importance <I > 0>; } }" << nl << exit(FatalIOError);
    }
    const IOdictionary sensorsFile(io);
    const dictionary& sensors = sensorsFile.subDict("sensors");

    wordList chosen(sensors.toc());
    if (dict.found("sensors"))
    {
        chosen = snowDict::get<wordList>(dict, "sensors");
        for (const word& s : chosen)
        {
            if (!sensors.isDict(s))
            {
                FatalIOErrorInFunction(dict)
                    << "Entry 'sensors' in " << dict.name() << ": no sensor "
                    << s << " in " << sensorsFile.name() << nl
                    << "    Sensors: " << sensors.toc() << nl
                    << exit(FatalIOError);
            }
        }
    }

    forAll(chosen, i)
    {
        const dictionary& sd = sensors.subDict(chosen[i]);

        // The sensor's faces as snowSensors selects them: the patches'
        // faces, optionally those with centres in the box or in the zone
        const labelList patchIDs
        (
            bMesh.patchSet(snowDict::get<wordRes>(sd, "patches"), false)
           .sortedToc()
        );
        const bool useBox = sd.found("box");
        boundBox box;
        if (useBox)
        {
            box = boundBox(sd.lookup("box"));
        }
        boolList inZone;
        if (sd.found("faceZone"))
        {
            const label zonei = mesh.faceZones().findZoneID
            (
                snowDict::get<word>(sd, "faceZone")
            );
            if (zonei >= 0)
            {
                inZone.setSize(mesh.nFaces(), false);
                for (const label facei : mesh.faceZones()[zonei])
                {
                    inZone[facei] = true;
                }
            }
        }

        boundBox bb(boundBox::invertedBox);
        for (const label patchi : patchIDs)
        {
            const polyPatch& pp = bMesh[patchi];
            const vectorField& Cf = mesh.Cf().boundaryField()[patchi];
            forAll(pp, facei)
            {
                if
                (
                    (useBox && !box.contains(Cf[facei]))
                 || (inZone.size() && !inZone[pp.start() + facei])
                )
                {
                    continue;
                }
                bb.add(mesh.points(), pp[facei]);
            }
        }
        bb.reduce();
        if (bb.empty())
        {
            FatalIOErrorInFunction(sensors)
                << "snowWeightWindows " << this->modelName() << ": sensor "
                << chosen[i] << " of " << sensorsFile.name() << " has no"
                << " face: no region can be made around it" << nl
                << exit(FatalIOError);
        }
        bb.min() -= vector::uniform(margin);
        bb.max() += vector::uniform(margin);

        names_.append(chosen[i]);
        boxes_.append(bb);
        importance_.append(importance);
    }
}


template<class CloudType>
void Foam::SnowWeightWindows<CloudType>::readRegions(const dictionary& dict)
{
    names_.clear();
    boxes_.clear();
    importance_.clear();

    if (dict.found("regions"))
    {
        if (!dict.isDict("regions"))
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'regions' in " << dict.name() << " must be a"
                << " dictionary { <name> { box (min) (max); importance"
                << " <I > 0>; } ... }" << nl << exit(FatalIOError);
        }
        for (const word& key : dict.subDict("regions").toc())
        {
            const dictionary& rd = dict.subDict("regions");
            if (!rd.isDict(key))
            {
                FatalIOErrorInFunction(rd)
                    << "Entry " << key << " of 'regions' in " << rd.name()
                    << " must be a dictionary { box (min) (max); importance"
                    << " <I > 0>; }" << nl << exit(FatalIOError);
            }
            const dictionary& r = rd.subDict(key);
            snowDict::checkKeywords
            (
                r,
                wordList({"box", "importance"}),
                "the weight-window region " + key
            );
            const boundBox bb(snowDict::get<boundBox>(r, "box"));
            if (bb.empty() || !(bb.volume() > 0))
            {
                FatalIOErrorInFunction(r)
                    << "Entry 'box' " << bb << " of region " << key << " in "
                    << r.name() << ": min must be below max in every"
                    << " direction" << nl << exit(FatalIOError);
            }
            names_.append(key);
            boxes_.append(bb);
            importance_.append
            (
                snowDict::getBounded
                (
                    r, "importance", 0, snowDict::unbounded, true
                )
            );
        }
        if (dict.found("margin") || dict.found("importance")
         || dict.found("sensors"))
        {
            FatalIOErrorInFunction(dict)
                << "Entries 'margin', 'importance' and 'sensors' of "
                << dict.name() << " are for the regions made from the"
                << " sensors; with 'regions' give the importance in each"
                << " region" << nl << exit(FatalIOError);
        }
    }
    else
    {
        const scalar margin = snowDict::readBounded
        (
            dict, "margin", 0.03, 0, snowDict::unbounded
        );
        const scalar importance = snowDict::readBounded
        (
            dict, "importance", 4, 0, snowDict::unbounded, true
        );
        sensorBoxes(dict, margin, importance);
    }

    if (names_.empty())
    {
        FatalIOErrorInFunction(dict)
            << "snowWeightWindows " << this->modelName() << " ("
            << dict.name() << "): no region" << nl << exit(FatalIOError);
    }

    // The background
    importance_.append(1);
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

template<class CloudType>
void Foam::SnowWeightWindows<CloudType>::write()
{
    this->setModelProperty("massGained", massGained_);
    this->setModelProperty("massRemoved", massRemoved_);
    this->setModelProperty("nCopies", nCopies_);
    this->setModelProperty("nRouletted", nRouletted_);
    this->setModelProperty("nRemoved", nRemoved_);

    Info<< "Weight windows of cloud " << this->owner().name() << " ("
        << this->modelName() << "): " << nCopies_ << " copies made, "
        << nRouletted_ << " parcels rouletted, " << nRemoved_ << " removed;"
        << " mass gained " << massGained_ << " kg, removed " << massRemoved_
        << " kg, net " << massNet() << " kg" << nl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::SnowWeightWindows<CloudType>::SnowWeightWindows
(
    const dictionary& dict,
    CloudType& owner,
    const word& modelName
)
:
    CloudFunctionObject<CloudType>(dict, owner, modelName, typeName),
    names_(),
    boxes_(),
    importance_(),
    seed_(snowDict::readLabelAtLeast(dict, "seed", 1, 0)),
    rnd_
    (
        seed_ + 7919*Pstream::myProcNo()
      + 104729*owner.mesh().time().timeIndex()
    ),
    levels_(),
    massGained_(0),
    massRemoved_(0),
    nCopies_(0),
    nRouletted_(0),
    nRemoved_(0),
    started_(false)
{
    snowDict::checkKeywords
    (
        dict,
        wordList
        ({"type", "seed", "regions", "margin", "importance", "sensors"}),
        "the snowWeightWindows cloud function " + modelName
    );
    readRegions(dict);

    Info<< "    snowWeightWindows " << modelName << ": split and roulette"
        << " by region (background importance 1):" << nl;
    forAll(names_, i)
    {
        Info<< "        " << names_[i] << ": box " << boxes_[i]
            << ", importance " << importance_[i] << nl;
    }
    Info<< "    the largest weight factor 1/min(I) = " << maxWeightFactor()
        << " (background included) bounds the deposit's w_M" << nl;
}


template<class CloudType>
Foam::SnowWeightWindows<CloudType>::SnowWeightWindows
(
    const SnowWeightWindows<CloudType>& sww
)
:
    CloudFunctionObject<CloudType>(sww),
    names_(sww.names_),
    boxes_(sww.boxes_),
    importance_(sww.importance_),
    seed_(sww.seed_),
    rnd_(sww.rnd_),
    levels_(sww.levels_),
    massGained_(sww.massGained_),
    massRemoved_(sww.massRemoved_),
    nCopies_(sww.nCopies_),
    nRouletted_(sww.nRouletted_),
    nRemoved_(sww.nRemoved_),
    started_(sww.started_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::SnowWeightWindows<CloudType>::preEvolve(SNOWFOAM_CFO_EVOLVE_ARGS)
{
    CloudType& cloud = this->owner();

    if (!started_)
    {
        started_ = true;

        // A restart: the totals stored at the write time
        massGained_ = this->getModelProperty("massGained", scalar(0));
        massRemoved_ = this->getModelProperty("massRemoved", scalar(0));
        nCopies_ = this->getModelProperty("nCopies", scalar(0));
        nRouletted_ = this->getModelProperty("nRouletted", scalar(0));
        nRemoved_ = this->getModelProperty("nRemoved", scalar(0));
    }

    // The deposit's w_M must cover a rouletted survivor (the deposit is
    // made by the wall model, after the cloud functions)
    const word name(snowDeposits::objectName(cloud.name()));
    if (cloud.mesh().template foundObject<snowDeposits>(name))
    {
        cloud.mesh().template lookupObjectRef<snowDeposits>(name)
            .noteWeightFactorBound(maxWeightFactor());
    }
}


template<class CloudType>
void Foam::SnowWeightWindows<CloudType>::postEvolve(SNOWFOAM_CFO_EVOLVE_ARGS)
{
    typedef typename CloudType::parcelType parcelType;
    CloudType& cloud = this->owner();
    const label background = importance_.size() - 1;

    // 1. Every parcel with its level; the levels of parcels no longer here
    //    stay in levels_ (deposited, escaped, or moved to another rank)
    DynamicList<parcelType*> parcels(cloud.size());
    DynamicList<label> level(cloud.size());
    DynamicList<label> unknown;
    for (parcelType& p : cloud)
    {
        const labelPair key(p.origProc(), p.origId());
        const auto iter = levels_.cfind(key);
        if (iter.found())
        {
            level.append(*iter);
            levels_.erase(key);
        }
        else
        {
            level.append(-1);
            unknown.append(parcels.size());
        }
        parcels.append(&p);
    }

    // 2. The parcels that moved here from another rank: the levels they
    //    left behind, exchanged (origProc, origId, level triples)
    labelPairLookup arrived;
    if (Pstream::parRun())
    {
        List<labelList> left(Pstream::nProcs());
        labelList& mine = left[Pstream::myProcNo()];
        mine.setSize(3*levels_.size());
        label i = 0;
        forAllConstIters(levels_, iter)
        {
            mine[i++] = iter.key().first();
            mine[i++] = iter.key().second();
            mine[i++] = *iter;
        }
        Pstream::gatherList(left);
        Pstream::scatterList(left);
        forAll(left, proci)
        {
            if (proci == Pstream::myProcNo())
            {
                continue;
            }
            const labelList& l = left[proci];
            for (label j = 0; j + 2 < l.size(); j += 3)
            {
                arrived.set(labelPair(l[j], l[j+1]), l[j+2]);
            }
        }
    }
    levels_.clear();

    // A parcel without a level was injected in this step (or was present
    // at the start of the run): its weight belongs to the background
    for (const label k : unknown)
    {
        const parcelType& p = *parcels[k];
        const auto iter = arrived.cfind(labelPair(p.origProc(), p.origId()));
        level[k] = iter.found() ? *iter : background;
    }

    // 3. Split and roulette, applied after the walk over the cloud
    scalar gained = 0, removedMass = 0;
    scalar copies = 0, rouletted = 0, removed = 0;
    DynamicList<parcelType*> added;
    DynamicList<parcelType*> toDelete;
    forAll(parcels, k)
    {
        parcelType& p = *parcels[k];
        const label here = regionOf(p.position());
        const scalar I = importance_[here];
        const scalar L = importance_[level[k]];
        const scalar m = p.nParticle()*p.mass();

        if (I > L)
        {
            const scalar r = I/L;
            const label kMin = label(r);
            const label n =
                kMin + ((rnd_.template sample01<scalar>() < r - kMin) ? 1 : 0);
            p.nParticle() /= r;
            for (label c = 1; c < n; ++c)
            {
                parcelType* cPtr = new parcelType(p);
                cPtr->origProc() = Pstream::myProcNo();
                cPtr->origId() = cPtr->getNewParticleID();
                added.append(cPtr);
                levels_.set
                (
                    labelPair(cPtr->origProc(), cPtr->origId()), here
                );
            }
            copies += n - 1;
            const scalar dm = (scalar(n)/r - 1)*m;
            if (dm > 0)
            {
                gained += dm;
            }
            else
            {
                removedMass -= dm;
            }
        }
        else if (I < L)
        {
            const scalar pKeep = I/L;
            rouletted += 1;
            if (rnd_.template sample01<scalar>() < pKeep)
            {
                p.nParticle() /= pKeep;
                gained += (1/pKeep - 1)*m;
            }
            else
            {
                removed += 1;
                removedMass += m;
                toDelete.append(&p);
                continue;
            }
        }
        levels_.set(labelPair(p.origProc(), p.origId()), here);
    }
    for (parcelType* pPtr : toDelete)
    {
        cloud.deleteParticle(*pPtr);
    }
    for (parcelType* pPtr : added)
    {
        cloud.addParticle(pPtr);
    }

    // 4. The global totals, and the step's line
    scalarField step(5);
    step[0] = gained;
    step[1] = removedMass;
    step[2] = copies;
    step[3] = rouletted;
    step[4] = removed;
    reduce(step, sumOp<scalarField>());
    massGained_ += step[0];
    massRemoved_ += step[1];
    nCopies_ += step[2];
    nRouletted_ += step[3];
    nRemoved_ += step[4];

    Info<< "    Snow weight windows: " << step[2] << " copies, " << step[3]
        << " parcels rouletted (" << step[4] << " removed); net mass "
        << step[0] - step[1] << " kg this step, " << massNet()
        << " kg in all" << endl;

    if (cloud.db().time().writeTime())
    {
        write();
    }
}


// ************************************************************************* //
