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

#include "snowSensors.H"
#include "snowDictionary.H"
#include "IOdictionary.H"
#include "boundBox.H"
#include "Time.H"
#include "surfaceFields.H"
#include "IOmanip.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::snowSensors::select(const label sensori, const dictionary& dict)
{
    const fvMesh& mesh = deposits_.mesh();
    const polyBoundaryMesh& bMesh = mesh.boundaryMesh();

    snowDict::checkKeywords
    (
        dict,
        wordList({"patches", "box", "faceZone"}),
        "sensor " + names_[sensori]
    );

    // Patch names, groups or regular expressions
    const wordRes patchNames(snowDict::get<wordRes>(dict, "patches"));
    const labelList patchIDs(bMesh.patchSet(patchNames, false).sortedToc());
    for (const wordRe& name : patchNames)
    {
        if (bMesh.patchSet(wordRes(1, name), false).empty())
        {
            FatalIOErrorInFunction(dict)
                << "Sensor " << names_[sensori] << ": entry 'patches': "
                << name << " matches no patch or patch group." << nl
                << "    Patches of the mesh: " << bMesh.names() << nl
                << "    Patch groups: " << bMesh.groupPatchIDs().sortedToc()
                << nl << exit(FatalIOError);
        }
    }
    for (const label patchi : patchIDs)
    {
        if (!deposits_.patches().found(patchi))
        {
            FatalIOErrorInFunction(dict)
                << "Sensor " << names_[sensori] << ": patch "
                << bMesh[patchi].name() << " has no snow deposit (not a"
                << " patch of the snowInteraction model)." << nl
                << "    Patches with deposits: "
                << UIndirectList<word>(bMesh.names(), deposits_.patches())
                << nl << exit(FatalIOError);
        }
    }

    // Optional restrictions
    const bool useBox = dict.found("box");
    boundBox bb;
    if (useBox)
    {
        bb = boundBox(dict.lookup("box"));
    }

    boolList inZone;
    if (dict.found("faceZone"))
    {
        const word zoneName(snowDict::get<word>(dict, "faceZone"));
        const label zonei = mesh.faceZones().findZoneID(zoneName);
        if (zonei < 0)
        {
            FatalIOErrorInFunction(dict)
                << "Sensor " << names_[sensori] << ": no faceZone "
                << zoneName << nl
                << "    faceZones of the mesh: " << mesh.faceZones().names()
                << nl << exit(FatalIOError);
        }
        inZone.setSize(mesh.nFaces(), false);
        for (const label facei : mesh.faceZones()[zonei])
        {
            inZone[facei] = true;
        }
    }

    faces_[sensori].setSize(bMesh.size());
    scalar area = 0;
    for (const label patchi : patchIDs)
    {
        const polyPatch& pp = bMesh[patchi];
        const vectorField& Cf = mesh.Cf().boundaryField()[patchi];
        const scalarField& magSf = mesh.magSf().boundaryField()[patchi];

        DynamicList<label> sel;
        forAll(pp, i)
        {
            if (useBox && !bb.contains(Cf[i]))
            {
                continue;
            }
            if (inZone.size() && !inZone[pp.start() + i])
            {
                continue;
            }
            sel.append(i);
            area += magSf[i];
        }
        faces_[sensori][patchi].transfer(sel);
    }

    area_[sensori] = returnReduce(area, sumOp<scalar>());
    if (area_[sensori] <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "Sensor " << names_[sensori] << " selects no faces of patches "
            << patchNames << (useBox ? " inside the box " : "")
            << (useBox ? bb : boundBox()) << nl << exit(FatalIOError);
    }
}


Foam::scalar Foam::snowSensors::sumOver
(
    const label sensori,
    const snowDeposits::quantity q
) const
{
    scalar s = 0;
    forAll(faces_[sensori], patchi)
    {
        const labelList& sel = faces_[sensori][patchi];
        if (sel.size())
        {
            const scalarField& v = deposits_.values(q, patchi);
            for (const label i : sel)
            {
                s += v[i];
            }
        }
    }
    return s;
}


Foam::List<Foam::snowSensors::values> Foam::snowSensors::sample() const
{
    namespace st = snowPhysics::statistics;
    typedef snowDeposits::sumKind sk;

    // The local sums of every sensor: deposit (and, with melting, melt
    // water and heat) and the impacts, impact mass and removed mass; then
    // one reduction and the estimates of all of them
    const bool melting = deposits_.setup().melting;
    const label nKinds = melting ? 3 : 1;
    const label nSensors = names_.size();
    List<st::DepositSums> sums(nKinds*nSensors);
    List<sk> kinds(sums.size());
    List<string> names(sums.size());
    List<st::DepositSums> meltLocal(nSensors), heatLocal(nSensors);
    scalarList add(3*nSensors);
    forAll(names_, sensori)
    {
        const label i = nKinds*sensori;
        forAll(faces_[sensori], patchi)
        {
            const labelList& faces = faces_[sensori][patchi];
            if (faces.size())
            {
                deposits_.addSums(sk::deposit, patchi, &faces, sums[i]);
                deposits_.addSums
                (
                    sk::melt, patchi, &faces, meltLocal[sensori]
                );
                deposits_.addSums
                (
                    sk::heat, patchi, &faces, heatLocal[sensori]
                );
            }
        }
        kinds[i] = sk::deposit;
        names[i] = "sensor " + names_[sensori];
        if (melting)
        {
            sums[i + 1] = meltLocal[sensori];
            sums[i + 2] = heatLocal[sensori];
            kinds[i + 1] = sk::melt;
            kinds[i + 2] = sk::heat;
            names[i + 1] = names[i];
            names[i + 2] = names[i];
        }
        add[3*sensori] = sumOver(sensori, snowDeposits::impacts);
        add[3*sensori + 1] = sumOver(sensori, snowDeposits::impactMass);
        add[3*sensori + 2] = sumOver(sensori, snowDeposits::removed);
    }

    const List<st::Estimate> e = deposits_.estimates(sums, kinds, names, &add);

    List<values> vs(nSensors);
    forAll(vs, sensori)
    {
        const label i = nKinds*sensori;
        values& v = vs[sensori];
        v.sums = sums[i];
        v.standardError = e[i].standardError_kg;
        v.lower = e[i].interval.lower_kg;
        v.upper = v.sums.n > 0 ? e[i].interval.upper_kg : e[i].upperBound_kg;
        v.largest = e[i].largest_kg;
        v.tailDominated = e[i].tailDominated;

        if (melting)
        {
            v.melt = e[i + 1];
            v.heat = e[i + 2];
            v.meltSums = sums[i + 1];
            v.heatSums = sums[i + 2];
            for (st::Estimate* m : {&v.melt, &v.heat})
            {
                if (m->n == 0)
                {
                    m->interval.upper_kg = m->upperBound_kg;
                }
            }
        }

        v.impacts = add[3*sensori];
        v.impactMass = add[3*sensori + 1];
        v.removed = add[3*sensori + 2];
    }
    return vs;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::snowSensors::snowSensors(const snowDeposits& deposits)
:
    deposits_(deposits),
    names_(),
    faces_(),
    area_(),
    current_(),
    lastTime_(deposits.mesh().time().value()),
    files_()
{
    const fvMesh& mesh = deposits.mesh();

    IOobject io
    (
        "snowSensorsDict",
        mesh.time().system(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    );

    if (!io.typeHeaderOk<IOdictionary>(true))
    {
        Info<< "No system/snowSensorsDict: no sensor regions" << nl << endl;
        return;
    }

    const IOdictionary dict(io);
    const dictionary& sensorsDict = dict.subDict("sensors");

    names_ = sensorsDict.toc();
    faces_.setSize(names_.size());
    area_.setSize(names_.size(), Zero);
    current_.setSize(names_.size());

    forAll(names_, sensori)
    {
        select(sensori, sensorsDict.subDict(names_[sensori]));
    }
    current_ = sample();

    if (Pstream::master())
    {
        const fileName dir
        (
            mesh.time().globalPath()/"postProcessing"/"snowSensors"
           /mesh.time().timeName()
        );
        mkDir(dir);
        files_.setSize(names_.size());
        forAll(names_, sensori)
        {
            files_.set(sensori, new OFstream(dir/(names_[sensori] + ".dat")));
            OFstream& os = files_[sensori];
            os.precision(10);
            os  << "# Sensor " << names_[sensori] << ": area "
                << area_[sensori] << " m2" << nl
                << "# 95 % interval of the mass: low95_kg to high95_kg; with"
                << " no stuck parcel, high95_kg is the one-sided upper bound"
                << nl
                << "# largestContribution_kg: w_M, the largest mass one parcel"
                << " can add (in every upper end); tailDominated 1: one unseen"
                << " parcel of w_M would exceed 1.96 standard errors" << nl
                << "# Time mass_kg massPerArea_kgm2 impacts stuck"
                << " depositionRate_kgs removed_kg massStdErr_kg low95_kg"
                << " high95_kg drivingTime_s";
            if (deposits.setup().melting)
            {
                os  << " melted_kg meltedStdErr_kg meltedLow95_kg"
                    << " meltedHigh95_kg meltHeat_J meltHeatStdErr_J"
                    << " heatPower_W heatPowerStdErr_W heatPowerLow95_W"
                    << " heatPowerHigh95_W heatFlux_Wm2 heatPowerStep_W";
            }
            os  << " largestContribution_kg tailDominated" << endl;
        }
    }

    Info<< "Sensor regions (area [m2]):" << nl;
    forAll(names_, sensori)
    {
        Info<< "    " << names_[sensori] << ": " << area_[sensori] << nl;
    }
    Info<< endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::labelList Foam::snowSensors::faceSensor(const label patchi) const
{
    labelList s(deposits_.mesh().boundaryMesh()[patchi].size(), -1);
    forAll(faces_, sensori)
    {
        for (const label i : faces_[sensori][patchi])
        {
            s[i] = sensori;
        }
    }
    return s;
}


void Foam::snowSensors::update()
{
    // Rates per second of driving (= tracking time unless multi-shot)
    const scalar t = deposits_.mesh().time().value();
    const scalar dt =
        deposits_.drivingTime(t) - deposits_.drivingTime(lastTime_);

    // The mean heater power since time 0
    const scalar td = deposits_.drivingTime(t);
    const scalar perSecond = td > 0 ? 1/td : 0;

    if (names_.empty())
    {
        lastTime_ = t;
        return;
    }

    List<values> now(sample());
    forAll(names_, sensori)
    {
        const scalar mass0 = current_[sensori].mass();
        const scalar heat0 = current_[sensori].heatSums.sum_kg;
        values& v = current_[sensori];
        v = now[sensori];
        v.rate = dt > 0 ? (v.mass() - mass0)/dt : 0;
        v.powerStep = dt > 0 ? (v.heatSums.sum_kg - heat0)/dt : 0;

        if (files_.size())
        {
            OFstream& os = files_[sensori];
            os  << t << tab << v.mass() << tab << v.mass()/area_[sensori]
                << tab << v.impacts << tab << v.sums.n << tab << v.rate
                << tab << v.removed << tab << v.standardError
                << tab << v.lower << tab << v.upper
                << tab << td;
            if (deposits_.setup().melting)
            {
                const snowPhysics::statistics::Estimate& m = v.melt;
                const snowPhysics::statistics::Estimate& q = v.heat;
                os  << tab << m.mass_kg << tab << m.standardError_kg
                    << tab << m.interval.lower_kg << tab
                    << m.interval.upper_kg << tab << q.mass_kg << tab
                    << q.standardError_kg << tab << q.mass_kg*perSecond
                    << tab << q.standardError_kg*perSecond << tab
                    << q.interval.lower_kg*perSecond << tab
                    << q.interval.upper_kg*perSecond << tab
                    << q.mass_kg*perSecond/area_[sensori] << tab
                    << v.powerStep;
            }
            os  << tab << v.largest << tab << label(v.tailDominated) << endl;
        }
    }

    lastTime_ = t;
}


void Foam::snowSensors::writeSummary(Ostream& os) const
{
    if (names_.empty())
    {
        return;
    }

    os  << nl << "Snow deposits on the sensors at time "
        << deposits_.mesh().time().timeName()
        << " (mass with its 95 % interval from the parcel statistics;"
        << " with no stuck parcel, the 95 % upper bound)" << nl
        << "    sensor             area [m2]   mass [kg]    95 % interval [kg]"
        << "          mass/area [kg/m2]  impacts    stuck      removed [kg]"
        << nl;
    forAll(names_, sensori)
    {
        const values& v = current_[sensori];
        OStringStream interval;
        if (v.sums.n > 0)
        {
            interval<< "[" << v.lower << ", " << v.upper << "]";
        }
        else
        {
            interval<< "< " << v.upper;
        }
        os  << "    " << setw(18) << names_[sensori].c_str()
            << " " << setw(11) << area_[sensori]
            << " " << setw(12) << v.mass()
            << " " << setw(26) << interval.str().c_str()
            << " " << setw(18) << v.mass()/area_[sensori]
            << " " << setw(10) << v.impacts
            << " " << setw(10) << v.sums.n
            << " " << setw(12) << v.removed << nl;
    }
    os  << endl;

    if (!deposits_.setup().melting)
    {
        return;
    }

    const scalar td = deposits_.drivingTime(deposits_.mesh().time().value());
    const scalar perSecond = td > 0 ? 1/td : 0;
    os  << "Melt water and heater power on the sensors at time "
        << deposits_.mesh().time().timeName() << " (heated walls; power"
        << " = melt heat per second of driving since time 0, over " << td
        << " s; 95 % intervals from the parcel statistics, or the 95 %"
        << " upper bound where nothing melted)" << nl
        << "    sensor             melt water [kg]  95 % interval [kg]"
        << "          power [W]    95 % interval [W]          heat flux"
        << " [W/m2]  melted" << nl;
    forAll(names_, sensori)
    {
        const values& v = current_[sensori];
        OStringStream mInterval, qInterval;
        if (v.melt.n > 0)
        {
            mInterval<< "[" << v.melt.interval.lower_kg << ", "
                << v.melt.interval.upper_kg << "]";
            qInterval<< "[" << v.heat.interval.lower_kg*perSecond << ", "
                << v.heat.interval.upper_kg*perSecond << "]";
        }
        else
        {
            mInterval<< "< " << v.melt.interval.upper_kg;
            qInterval<< "< " << v.heat.interval.upper_kg*perSecond;
        }
        os  << "    " << setw(18) << names_[sensori].c_str()
            << " " << setw(16) << v.melt.mass_kg
            << " " << setw(26) << mInterval.str().c_str()
            << " " << setw(12) << v.heat.mass_kg*perSecond
            << " " << setw(26) << qInterval.str().c_str()
            << " " << setw(16) << v.heat.mass_kg*perSecond/area_[sensori]
            << " " << setw(8) << v.meltSums.n << nl;
    }
    os  << endl;
}


// ************************************************************************* //
