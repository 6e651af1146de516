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

#include "flowSnapshots.H"
#include "snowDictionary.H"
#include "Time.H"
#include "fvcFlux.H"
#include "OSspecific.H"

#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(flowSnapshots, 0);
}

// * * * * * * * * * * * * * * Private Templates * * * * * * * * * * * * * * //

template<class GeoField>
void Foam::flowSnapshots::blend
(
    GeoField& live,
    const GeoField& a,
    const GeoField& b,
    const scalar w
)
{
    live.primitiveFieldRef() =
        (1 - w)*a.primitiveField() + w*b.primitiveField();

    auto& bf = live.boundaryFieldRef();
    forAll(bf, patchi)
    {
        bf[patchi] ==
            (1 - w)*a.boundaryField()[patchi] + w*b.boundaryField()[patchi];
    }
}


// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

Foam::autoPtr<Foam::flowSnapshots> Foam::flowSnapshots::New
(
    const fvMesh& mesh
)
{
    const Time& runTime = mesh.time();
    const word& dictName = flowSnapshotRecord::dictName;

    if (isFile(runTime.globalPath()/runTime.system()/dictName))
    {
        WarningInFunction
            << runTime.system()/dictName << " is not read: the transient"
            << " flow is set in " << runTime.constant()/dictName << endl;
    }

    IOobject io
    (
        dictName,
        runTime.constant(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (!io.typeHeaderOk<IOdictionary>(true))
    {
        Info<< "Frozen flow (no " << (runTime.constant()/dictName).c_str()
            << ")" << endl;
        return nullptr;
    }

    {
        const IOdictionary d(io);
        if (!snowDict::getOrDefault<bool>(d, "active", true))
        {
            Info<< "Frozen flow (" << (runTime.constant()/dictName).c_str()
                << ": active false)" << endl;
            return nullptr;
        }
    }

    return autoPtr<flowSnapshots>(new flowSnapshots(mesh));
}


Foam::flowSnapshots::bracket Foam::flowSnapshots::locate
(
    const scalarList& t,
    const scalar period,
    const scalar tau,
    bool& ok
)
{
    bracket b;
    ok = true;

    const label n = t.size();
    const scalar t0 = t[0];
    const scalar tn = t[n-1];
    const scalar tol =
        flowSnapshotRecord::timeTolerance(max(tn - t0, period));

    scalar x = tau;
    if (period > 0)
    {
        x = t0 + (tau - t0) - period*std::floor((tau - t0)/period);
        if (x >= t0 + period)
        {
            x -= period;
        }
        if (x < t0)
        {
            x = t0;
        }
    }
    else if (tau < t0 - tol || tau > tn + tol)
    {
        ok = false;
        b.flowTime = tau;
        return b;
    }
    b.flowTime = x;

    if (period > 0 && x >= tn)
    {
        // The closing interval: the last snapshot back into the first
        b.lower = n - 1;
        b.upper = 0;
        const scalar gap = t0 + period - tn;
        b.weight = gap > 0 ? min(max((x - tn)/gap, scalar(0)), scalar(1)) : 0;
        return b;
    }

    // The interval [t_i, t_i+1] holding x, i <= n - 2
    const label i = min
    (
        label(std::upper_bound(t.begin(), t.end(), x) - t.begin()) - 1,
        n - 2
    );
    b.lower = max(i, label(0));
    b.upper = b.lower + 1;
    b.weight = min
    (
        max((x - t[b.lower])/(t[b.upper] - t[b.lower]), scalar(0)),
        scalar(1)
    );
    return b;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::flowSnapshots::flowSnapshots(const fvMesh& mesh)
:
    mesh_(mesh),
    record_(mesh),
    lower_(),
    upper_(),
    current_()
{
    // A run that leaves a record without a period stops now, not later
    const Time& runTime = mesh_.time();
    const scalarList tv(record_.timeValues());
    const scalar offset = record_.timeOffset();
    const instantList& times = record_.times();
    for (const scalar t : {runTime.startTime().value(), runTime.endTime().value()})
    {
        bool ok = true;
        locate(tv, record_.period(), t + offset, ok);
        if (!ok)
        {
            FatalIOErrorInFunction(record_.dict())
                << "The snow run from " << runTime.startTime().value()
                << " to " << runTime.endTime().value() << " s reads the"
                << " flow from " << runTime.startTime().value() + offset
                << " to " << runTime.endTime().value() + offset
                << " s (timeOffset " << offset << " s), outside the"
                << " snapshots (" << times.first().name() << " to "
                << times.last().name() << " s) at snow time " << t << " s."
                << nl
                << "    Give a 'period' to cycle the record, or change"
                << " 'timeOffset' or endTime" << nl << exit(FatalIOError);
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::flowSnapshots::bracket Foam::flowSnapshots::at(const scalar t) const
{
    const scalar offset = record_.timeOffset();
    const instantList& times = record_.times();

    bool ok = true;
    const bracket b =
        locate(record_.timeValues(), record_.period(), t + offset, ok);
    if (!ok)
    {
        FatalErrorInFunction
            << "Snow time " << t << " s reads the flow at " << t + offset
            << " s, outside the snapshots (" << times.first().name()
            << " to " << times.last().name() << " s) and no period is"
            << " given in " << record_.dictFile() << nl << exit(FatalError);
    }
    return b;
}


void Foam::flowSnapshots::update(const scalar t, const bool report)
{
    const bracket b = at(t);

    // The pair of b: keep what is loaded, free the rest, then read
    autoPtr<snapshot> lo;
    autoPtr<snapshot> up;
    for (autoPtr<snapshot>* slot : {&lower_, &upper_})
    {
        if (slot->valid() && (*slot)->index == b.lower && !lo.valid())
        {
            lo = std::move(*slot);
        }
        else if (slot->valid() && (*slot)->index == b.upper && !up.valid())
        {
            up = std::move(*slot);
        }
    }
    lower_.clear();
    upper_.clear();
    if (!lo.valid())
    {
        lo = record_.read(b.lower);
    }
    if (!up.valid())
    {
        up = record_.read(b.upper);
    }

    const wordList& vectorNames = record_.vectorNames();
    const wordList& scalarNames = record_.scalarNames();
    const wordList& fluxNames = record_.fluxNames();
    const scalar w = b.weight;
    forAll(vectorNames, k)
    {
        blend
        (
            mesh_.lookupObjectRef<volVectorField>(vectorNames[k]),
            lo->vectors[k], up->vectors[k], w
        );
    }
    forAll(scalarNames, k)
    {
        blend
        (
            mesh_.lookupObjectRef<volScalarField>(scalarNames[k]),
            lo->scalars[k], up->scalars[k], w
        );
    }
    forAll(fluxNames, k)
    {
        blend
        (
            mesh_.lookupObjectRef<surfaceScalarField>(fluxNames[k]),
            lo->fluxes[k], up->fluxes[k], w
        );
    }

    volVectorField& U = mesh_.lookupObjectRef<volVectorField>("U");
    if (record_.fluxFromU())
    {
        mesh_.lookupObjectRef<surfaceScalarField>("phi") = fvc::flux(U);
    }
    // The velocity's conditions (inletOutlet etc.) with the new phi
    for (const word& name : vectorNames)
    {
        mesh_.lookupObjectRef<volVectorField>(name).correctBoundaryConditions();
    }

    lower_ = std::move(lo);
    upper_ = std::move(up);
    current_ = b;

    if (report)
    {
        Info<< "Flow snapshots: flow time " << b.flowTime << " s, "
            << 1 - w << " x " << record_.times()[b.lower].name() << " + " << w
            << " x " << record_.times()[b.upper].name() << endl;
    }
}


void Foam::flowSnapshots::checkDispersion(const word& dispersionType) const
{
    if (dispersionType == "none")
    {
        return;
    }

    const wordList& replayed = record_.scalarNames();
    wordList missing;
    for (const word w : {"k", "epsilon", "omega"})
    {
        if (mesh_.foundObject<volScalarField>(w) && !replayed.found(w))
        {
            missing.append(w);
        }
    }
    if (missing.size())
    {
        FatalIOErrorInFunction(record_.dict())
            << "The dispersion model " << dispersionType << " takes k and"
            << " epsilon from the turbulence model, but entry 'fields' of "
            << record_.dictFile() << " does not replay "
            << flowSnapshotRecord::nameList(missing).c_str()
            << ": they would stay at their start values while U changes."
            << nl << "    Add them to 'fields', or set dispersionModel none"
            << " (a flow that resolves its turbulence, e.g. LES)" << nl
            << exit(FatalIOError);
    }
    if (mesh_.foundObject<volScalarField>("nut") && !replayed.found("nut"))
    {
        WarningInFunction
            << "nut is not replayed (entry 'fields' of " << record_.dictFile()
            << "): it stays at its start value (the resuspension's wall"
            << " shear uses it)" << endl;
    }
}


void Foam::flowSnapshots::checkMultiShot(const scalar window) const
{
    const scalar period = record_.period();
    if (period <= 0)
    {
        return;
    }

    const scalar r = window/period;
    const scalar nr = std::round(r);
    if (nr < 1 || mag(r - nr) > 1e-6*max(r, scalar(1)))
    {
        WarningInFunction
            << "The multi-shot window " << window << " s is not a whole"
            << " number of flow periods (" << period << " s, "
            << record_.dictFile() << "): window/period = " << r << "." << nl
            << "    Each shot stands for its window's phases of the cycle,"
            << " so the shots weight the phases unevenly. Use a window of"
            << " N periods" << endl;
    }
    else
    {
        Info<< "    Flow snapshots: the multi-shot window is " << label(nr)
            << " flow period(s)" << endl;
    }
}


// ************************************************************************* //
