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

#include "flowSnapshotRecord.H"
#include "snowDictionary.H"
#include "Time.H"
#include "IFstream.H"
#include "OSspecific.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::word Foam::flowSnapshotRecord::dictName("flowSnapshots");

const Foam::scalar Foam::flowSnapshotRecord::timeTol = 1e-9;


// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::flowSnapshotRecord::timeTolerance(const scalar span)
{
    return timeTol*max(span, scalar(1e-12));
}


Foam::string Foam::flowSnapshotRecord::nameList(const wordList& names)
{
    string s;
    for (const word& w : names)
    {
        s += (s.empty() ? "" : " ") + w;
    }
    return "(" + s + ")";
}


// * * * * * * * * * * * * * * Private Templates * * * * * * * * * * * * * * //

template<class GeoField>
Foam::wordList Foam::flowSnapshotRecord::caseFields() const
{
    return mesh_.sortedNames<GeoField>();
}


template<class GeoField>
Foam::autoPtr<GeoField> Foam::flowSnapshotRecord::readField
(
    const word& name,
    const label i
) const
{
    const fileName file(fieldFile(name, i));

    IOobject io(file, mesh_, IOobject::MUST_READ, IOobject::NO_WRITE, false);
    if (!io.typeHeaderOk<GeoField>(false))
    {
        FatalErrorInFunction
            << "Flow snapshot field " << file << " cannot be read"
            << " (field " << name << " of snapshot " << times_[i].name()
            << ", in 'fields' of " << dictFile() << ")" << nl
            << exit(FatalError);
    }
    if (io.headerClassName() != GeoField::typeName)
    {
        FatalErrorInFunction
            << "Flow snapshot field " << file << " is a "
            << io.headerClassName() << ", this case's " << name
            << " is a " << GeoField::typeName << nl
            << exit(FatalError);
    }

    // Turn a mismatch with the mesh (sizes of the internal field and of
    // the patches, patch names) into an error that says what was read
    const bool throwingIO = FatalIOError.throwExceptions(true);
    const bool throwing = FatalError.throwExceptions(true);
    string message;
    autoPtr<GeoField> fld;
    try
    {
        fld.reset(new GeoField(io, mesh_));
    }
    catch (const Foam::IOerror& err)
    {
        message = err.message() + "\n    (" + err.ioFileName()
            + ", line " + Foam::name(err.ioStartLineNumber()) + ")";
    }
    catch (const Foam::error& err)
    {
        message = err.message();
    }
    FatalIOError.throwExceptions(throwingIO);
    FatalError.throwExceptions(throwing);

    if (!fld)
    {
        FatalErrorInFunction
            << "Flow snapshot field " << file << " does not fit the mesh of"
            << " this case (" << mesh_.nCells() << " cells, "
            << mesh_.boundaryMesh().size() << " patches"
            << (Pstream::parRun() ? ", this processor" : "") << "):" << nl
            << "    " << message.c_str() << nl
            << "    The snapshots must be written on this case's mesh"
            << (Pstream::parRun() ? ", decomposed as this case is" : "")
            << nl << exit(FatalError);
    }

    return fld;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::fileName Foam::flowSnapshotRecord::fieldFile
(
    const word& name,
    const label i
) const
{
    return snapshotDir_/times_[i].name()/name;
}


void Foam::flowSnapshotRecord::readRecord()
{
    const Time& runTime = mesh_.time();

    // The source case
    if (!dict_.found("source", keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'source' (the case holding the flow snapshots, e.g."
            << " source \"../flowTransient\";) is missing in "
            << dictFile() << nl << exit(FatalIOError);
    }
    fileName src(snowDict::get<fileName>(dict_, "source"));
    src.expand();
    if (!src.isAbsolute())
    {
        src = runTime.globalPath()/src;
    }
    src.clean();
    fileName self(runTime.globalPath());
    self.clean();
    if (src == self)
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'source' in " << dictFile() << " is this case ("
            << src << "): the snapshots must be another case (the snow run"
            << " writes its own time directories)" << nl
            << exit(FatalIOError);
    }
    if (!isDir(src))
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'source' in " << dictFile() << ": no directory "
            << src << nl << exit(FatalIOError);
    }
    source_ = src;

    if (Pstream::parRun())
    {
        snapshotDir_ = src/("processor" + Foam::name(Pstream::myProcNo()));
        if (!isDir(snapshotDir_))
        {
            FatalIOErrorInFunction(dict_)
                << "Parallel run: no directory " << snapshotDir_
                << " (entry 'source' in " << dictFile() << ")." << nl
                << "    Each processor reads its snapshots from"
                << " <source>/processor<N>/<time>: decompose the snapshots"
                << " as this case is (decomposePar -case <source>"
                << " -decomposeParDict <this case>/system/decomposeParDict"
                << " -time 't0:t1'), or run the flow in parallel on this"
                << " case's decomposition"
                << nl << exit(FatalIOError);
        }
    }
    else
    {
        snapshotDir_ = src;
    }

    const instantList all(TimePaths::findTimes(snapshotDir_));
    if (all.empty())
    {
        FatalIOErrorInFunction(dict_)
            << "No time directories in " << snapshotDir_
            << " (entry 'source' in " << dictFile() << ")"
            << (
                   !Pstream::parRun() && isDir(src/"processor0")
                 ? ": the snapshots are decomposed: run this case in"
                   " parallel (decomposed the same way), or reconstructPar"
                   " them"
                 : ""
               )
            << nl << exit(FatalIOError);
    }
    const scalar allSpan = all.last().value() - all.first().value();
    const scalar tol = timeTolerance(max(allSpan, mag(all.last().value())));

    const bool hasTimes = dict_.found("times", keyType::LITERAL);
    const bool hasRange = dict_.found("timeRange", keyType::LITERAL);
    if (hasTimes == hasRange)
    {
        FatalIOErrorInFunction(dict_)
            << "Give exactly one of 'times' (a list of snapshot times, e.g."
            << " times (0.1 0.11 0.12);) or 'timeRange' (the first and last"
            << " time, e.g. timeRange (0.1 0.3);) in " << dictFile()
            << nl << exit(FatalIOError);
    }

    DynamicList<instant> selected;
    if (hasTimes)
    {
        const scalarList t(snowDict::get<scalarList>(dict_, "times"));
        for (label i = 1; i < t.size(); ++i)
        {
            if (t[i] <= t[i-1])
            {
                FatalIOErrorInFunction(dict_)
                    << "Entry 'times' in " << dictFile()
                    << " is not strictly increasing: " << t[i-1]
                    << " is followed by " << t[i] << " (entries " << i - 1
                    << " and " << i << "). List the snapshots in time"
                    << " order, each once" << nl << exit(FatalIOError);
            }
        }
        for (const scalar ti : t)
        {
            label found = -1;
            forAll(all, j)
            {
                if (mag(all[j].value() - ti) <= tol)
                {
                    found = j;
                    break;
                }
            }
            if (found < 0)
            {
                FatalIOErrorInFunction(dict_)
                    << "Time " << ti << " of entry 'times' in "
                    << dictFile() << ": no such time directory in "
                    << snapshotDir_ << " (it has " << all.size()
                    << " times, " << all.first().name() << " to "
                    << all.last().name() << ")" << nl << exit(FatalIOError);
            }
            selected.append(all[found]);
        }
    }
    else
    {
        const scalarList r(snowDict::get<scalarList>(dict_, "timeRange"));
        if (r.size() != 2 || !(r[1] > r[0]))
        {
            FatalIOErrorInFunction(dict_)
                << "Entry 'timeRange' in " << dictFile() << " must be"
                << " (t0 t1) with t0 < t1, the first and last snapshot"
                << " time [s]; read " << r << nl << exit(FatalIOError);
        }
        for (const instant& ti : all)
        {
            if (ti.value() >= r[0] - tol && ti.value() <= r[1] + tol)
            {
                selected.append(ti);
            }
        }
    }

    if (selected.size() < 2)
    {
        FatalIOErrorInFunction(dict_)
            << "Entry '" << (hasTimes ? "times" : "timeRange") << "' in "
            << dictFile() << " selects " << selected.size()
            << " snapshot(s) of " << snapshotDir_ << " (times there: "
            << all.first().name() << " to " << all.last().name()
            << "): at least 2 are needed to interpolate in time (a single"
            << " field is the frozen flow: remove " << dictFile() << ")"
            << nl << exit(FatalIOError);
    }
    times_.transfer(selected);

    // The processors must agree on the record
    const label nMin = returnReduce(times_.size(), minOp<label>());
    const label nMax = returnReduce(times_.size(), maxOp<label>());
    if (nMin != nMax)
    {
        FatalErrorInFunction
            << "The processor directories of " << source_ << " hold"
            << " different snapshot times (" << nMin << " to " << nMax
            << " selected): decompose every snapshot" << nl
            << exit(FatalError);
    }

    const scalar span = times_.last().value() - times_.first().value();

    // The period: a number > 0, or none
    period_ = 0;
    if (dict_.found("period", keyType::LITERAL))
    {
        snowDict::checkNotDict(dict_, "period");
        ITstream& is = dict_.lookup("period", keyType::LITERAL);
        if (is.size() == 1 && is[0].isWord())
        {
            if (is[0].wordToken() != "none")
            {
                FatalIOErrorInFunction(dict_)
                    << "Entry 'period' in " << dictFile() << " must be a"
                    << " time > 0 [s] or none; read " << is[0].wordToken()
                    << nl << exit(FatalIOError);
            }
        }
        else
        {
            period_ = snowDict::getBounded
            (
                dict_, "period", 0, snowDict::unbounded, true
            );
            if (span > period_*(1 + timeTol))
            {
                FatalIOErrorInFunction(dict_)
                    << "Entry 'period' " << period_ << " s in "
                    << dictFile() << " is shorter than the snapshots,"
                    << " which span " << span << " s ("
                    << times_.first().name() << " to "
                    << times_.last().name() << "). A cycle is one period:"
                    << " select the snapshots of one period (times or"
                    << " timeRange), or give a longer period" << nl
                    << exit(FatalIOError);
            }
        }
    }

    timeOffset_ = snowDict::getOrDefault<scalar>
    (
        dict_, "timeOffset", times_.first().value()
    );
}


void Foam::flowSnapshotRecord::readFields()
{
    wordList names;
    if (dict_.found("fields", keyType::LITERAL))
    {
        names = snowDict::get<wordList>(dict_, "fields");
    }
    else
    {
        names = wordList({"U", "phi"});
        for (const word w : {"k", "epsilon", "omega", "nut", "nuTilda"})
        {
            if (mesh_.foundObject<volScalarField>(w))
            {
                names.append(w);
            }
        }
    }

    if (!names.found("U"))
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'fields' " << nameList(names).c_str() << " in "
            << dictFile() << " must contain U (the carrier velocity of"
            << " the parcels)" << nl << exit(FatalIOError);
    }

    // Fields of this case that are not a flow solution: the air's constant
    // properties (transportProperties) and the wall distance
    const wordList derived({"rho", "mu", "nu", "y", "yWall"});

    wordList valid;
    for
    (
        const wordList& l
      : {
            caseFields<volVectorField>(),
            caseFields<volScalarField>(),
            caseFields<surfaceScalarField>()
        }
    )
    {
        for (const word& w : l)
        {
            if (!derived.found(w))
            {
                valid.append(w);
            }
        }
    }

    forAll(names, i)
    {
        const word& name = names[i];
        if (names.find(name) != i)
        {
            FatalIOErrorInFunction(dict_)
                << "Field " << name << " is listed twice in entry 'fields'"
                << " of " << dictFile() << nl << exit(FatalIOError);
        }
        if (!valid.found(name))
        {
            FatalIOErrorInFunction(dict_)
                << "Field " << name << " of entry 'fields' in "
                << dictFile() << " is not a field of this case that can be"
                << " replayed (the solver's U and phi and the turbulence"
                << " model's fields can)." << nl << "    Valid: "
                << nameList(valid).c_str() << nl << exit(FatalIOError);
        }
        if (mesh_.foundObject<volVectorField>(name))
        {
            vectorNames_.append(name);
        }
        else if (mesh_.foundObject<volScalarField>(name))
        {
            scalarNames_.append(name);
        }
        else if (mesh_.foundObject<surfaceScalarField>(name))
        {
            fluxNames_.append(name);
        }
    }

    names_ = names;
    fluxFromU_ =
        !fluxNames_.found("phi") && mesh_.foundObject<surfaceScalarField>("phi");
}


void Foam::flowSnapshotRecord::checkFiles() const
{
    wordList names;
    names.append(vectorNames_);
    names.append(scalarNames_);
    names.append(fluxNames_);

    DynamicList<fileName> missing;
    forAll(times_, i)
    {
        const fileName dir(snapshotDir_/times_[i].name());
        if (isDir(dir/"polyMesh"))
        {
            FatalErrorInFunction
                << "Flow snapshot " << dir << " has a mesh (polyMesh): the"
                << " replay needs the fixed mesh of this case (no moving or"
                << " changing mesh)" << nl << exit(FatalError);
        }
        for (const word& name : names)
        {
            if (!isFile(fieldFile(name, i)))
            {
                missing.append(fieldFile(name, i));
            }
        }
    }

    if (missing.size())
    {
        OStringStream files;
        for (label i = 0; i < min(missing.size(), label(8)); ++i)
        {
            files<< "    " << missing[i].c_str() << nl;
        }
        FatalIOErrorInFunction(dict_)
            << missing.size() << " field file(s) of the flow snapshots are"
            << " missing, e.g." << nl << files.str().c_str()
            << "Every snapshot must hold every field of entry 'fields' "
            << nameList(names).c_str() << " of " << dictFile()
            << " (list only the fields the snapshots have; phi, if not"
            << " listed, is the flux of U)" << nl << exit(FatalIOError);
    }
}


void Foam::flowSnapshotRecord::checkMesh() const
{
    const fileName meshDir(snapshotDir_/"constant"/"polyMesh");
    const fileName boundaryFile(meshDir/"boundary");
    const fileName ownerFile(meshDir/"owner");

    const bool present = isFile(boundaryFile) && isFile(ownerFile);
    if (!returnReduce(present, andOp<bool>()))
    {
        Info<< "    Flow snapshots: no mesh in " << meshDir.c_str()
            << ": the mesh is checked by the sizes of the"
            << " fields read" << endl;
        return;
    }

    IOobject io(ownerFile, mesh_, IOobject::NO_READ, IOobject::NO_WRITE, false);

    // Patches: names and sizes
    {
        IFstream is(boundaryFile);
        if (!is.good() || !io.readHeader(is))
        {
            FatalErrorInFunction
                << "Cannot read " << boundaryFile << nl << exit(FatalError);
        }
        PtrList<entry> patchEntries(is);
        const polyBoundaryMesh& pbm = mesh_.boundaryMesh();

        wordList theirs(patchEntries.size());
        forAll(patchEntries, i)
        {
            theirs[i] = patchEntries[i].keyword();
        }
        if (theirs != pbm.names())
        {
            FatalErrorInFunction
                << "The mesh of the flow snapshots (" << boundaryFile
                << ") has the patches " << nameList(theirs).c_str() << nl
                << "    this case has " << nameList(pbm.names()).c_str()
                << nl << "    The snapshots must be written on this case's"
                << " mesh" << (Pstream::parRun() ? ", decomposed as this"
                " case is" : "") << nl << exit(FatalError);
        }
        forAll(patchEntries, i)
        {
            const label n = patchEntries[i].dict().get<label>("nFaces");
            if (n != pbm[i].size())
            {
                FatalErrorInFunction
                    << "The mesh of the flow snapshots (" << boundaryFile
                    << ") has " << n << " faces on patch " << pbm[i].name()
                    << ", this case " << pbm[i].size() << nl
                    << "    The snapshots must be written on this case's"
                    << " mesh" << (Pstream::parRun() ? ", decomposed as"
                    " this case is" : "") << nl << exit(FatalError);
            }
        }
    }

    // Cells and faces: the face owners
    {
        IFstream is(ownerFile);
        if (!is.good() || !io.readHeader(is))
        {
            FatalErrorInFunction
                << "Cannot read " << ownerFile << nl << exit(FatalError);
        }
        const labelList owner(is);
        const label nCells = owner.size() ? max(owner) + 1 : 0;
        if (owner != mesh_.faceOwner())
        {
            label first = -1;
            for (label i = 0; i < min(owner.size(), mesh_.nFaces()); ++i)
            {
                if (owner[i] != mesh_.faceOwner()[i])
                {
                    first = i;
                    break;
                }
            }
            OStringStream where;
            if (first >= 0)
            {
                where<< ": the owner of face " << first << " differs";
            }
            FatalErrorInFunction
                << "The mesh of the flow snapshots (" << meshDir << ": "
                << nCells << " cells, " << owner.size() << " faces) is not"
                << " the mesh of this case (" << mesh_.nCells() << " cells, "
                << mesh_.nFaces() << " faces)" << where.str().c_str()
                << nl << "    The snapshots must be written on this case's"
                << " mesh" << (Pstream::parRun() ? ", decomposed as this"
                " case is (same decomposeParDict, same mesh)" : "")
                << nl << exit(FatalError);
        }
    }

    Info<< "    Flow snapshots: mesh " << meshDir.c_str()
        << " matches this case (patches, face owners)"
        << endl;
}


Foam::autoPtr<Foam::flowSnapshotRecord::snapshot>
Foam::flowSnapshotRecord::read
(
    const label i
) const
{
    Info<< "    Flow snapshots: reading " << snapshotDir_.name()
        << "/" << times_[i].name() << endl;

    autoPtr<snapshot> s(new snapshot);
    s->index = i;

    s->vectors.setSize(vectorNames_.size());
    forAll(vectorNames_, k)
    {
        s->vectors.set
        (
            k, readField<volVectorField>(vectorNames_[k], i).ptr()
        );
    }
    s->scalars.setSize(scalarNames_.size());
    forAll(scalarNames_, k)
    {
        s->scalars.set
        (
            k, readField<volScalarField>(scalarNames_[k], i).ptr()
        );
    }
    s->fluxes.setSize(fluxNames_.size());
    forAll(fluxNames_, k)
    {
        s->fluxes.set
        (
            k, readField<surfaceScalarField>(fluxNames_[k], i).ptr()
        );
    }

    return s;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::flowSnapshotRecord::flowSnapshotRecord(const fvMesh& mesh)
:
    mesh_(mesh),
    dict_
    (
        IOobject
        (
            dictName,
            mesh.time().constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    ),
    source_(),
    snapshotDir_(),
    times_(),
    timeOffset_(0),
    period_(0),
    names_(),
    scalarNames_(),
    vectorNames_(),
    fluxNames_(),
    fluxFromU_(false)
{
    snowDict::checkKeywords
    (
        dict_,
        wordList
        ({
            "source", "times", "timeRange", "period", "timeOffset",
            "fields", "active"
        }),
        "the transient flow"
    );

    readRecord();
    readFields();

    const scalar t0 = times_.first().value();
    const scalar tn = times_.last().value();
    Info<< "Transient flow (" << dictFile().c_str() << "): "
        << times_.size() << " snapshots of " << source_.c_str() << " from "
        << times_.first().name() << " to " << times_.last().name()
        << " s (mean spacing " << (tn - t0)/(times_.size() - 1) << " s), ";
    if (period_ > 0)
    {
        Info<< "cycled with period " << period_ << " s";
    }
    else
    {
        Info<< "not cycled";
    }
    Info<< nl << "    snow time t reads the flow at t + " << timeOffset_
        << " s, interpolated linearly between snapshots; each step"
        << " (t - dt, t] tracks through the flow at t - dt/2" << nl
        << "    replayed: " << nameList(names_).c_str()
        << (fluxFromU_ ? "; phi is the flux of U" : "") << endl;

    checkFiles();
    checkMesh();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalarList Foam::flowSnapshotRecord::timeValues() const
{
    scalarList tv(times_.size());
    forAll(times_, i)
    {
        tv[i] = times_[i].value();
    }
    return tv;
}


// ************************************************************************* //
