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

#include "snowDeposits.H"
#include "Time.H"
#include "surfaceFields.H"
#include "mathematicalConstants.H"
#include "snowDictionary.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(snowDeposits, 0);
}

const Foam::wordList Foam::snowDeposits::quantityNames
({
    "snowMass",
    "snowMassSqr",
    "snowMassMax",
    "snowImpacts",
    "snowImpactMass",
    "snowStuck",
    "snowMeanImpactSpeed",
    "snowMeanDiameter",
    "snowRemoved",
    "snowMelted",
    "snowMeltedSqr",
    "snowMeltedMax",
    "snowMeltedParcels",
    "snowMeltHeat",
    "snowMeltHeatSqr",
    "snowMeltHeatMax",
    "snowMassPerArea",
    "snowCoverage",
    "snowMeltHeatFlux"
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::dimensionSet Foam::snowDeposits::dimensions(const quantity q)
{
    switch (q)
    {
        case mass: case massMax: case impactMass: case removed:
        case melted: case meltedMax:
            return dimMass;
        case massSqr: case meltedSqr: return sqr(dimMass);
        case meltHeat: case meltHeatMax: return dimEnergy;
        case meltHeatSqr: return sqr(dimEnergy);
        case meltHeatFlux: return dimPower/dimArea;
        case meanImpactSpeed: return dimVelocity;
        case meanDiameter: return dimLength;
        case massPerArea: return dimMass/dimArea;
        default: return dimless;
    }
}


Foam::autoPtr<Foam::volScalarField> Foam::snowDeposits::newField
(
    const word& name,
    const dimensionSet& dims,
    const bool read,
    const bool write
) const
{
    return autoPtr<volScalarField>
    (
        new volScalarField
        (
            IOobject
            (
                name,
                mesh_.time().timeName(),
                mesh_,
                read ? IOobject::READ_IF_PRESENT : IOobject::NO_READ,
                write ? IOobject::AUTO_WRITE : IOobject::NO_WRITE
            ),
            mesh_,
            dimensionedScalar(dims, Zero)
        )
    );
}


Foam::List<Foam::scalarField*> Foam::snowDeposits::patchValues
(
    volScalarField& fld
) const
{
    List<scalarField*> ptrs(mesh_.boundary().size(), nullptr);
    volScalarField::Boundary& bf = fld.boundaryFieldRef();
    for (const label patchi : settings_.patches)
    {
        ptrs[patchi] = &bf[patchi];
    }
    return ptrs;
}


void Foam::snowDeposits::completeRestart(const wordList& missing)
{
    // A deposit without its squared or largest masses (written before
    // they were kept): as if its parcels had been equal
    for (const label patchi : settings_.patches)
    {
        const scalarField& m = *values_[mass][patchi];
        const scalarField& n = *values_[stuck][patchi];
        scalarField& m2 = *values_[massSqr][patchi];
        scalarField& mMax = *values_[massMax][patchi];
        forAll(m, facei)
        {
            if (missing.found(quantityNames[massSqr]))
            {
                m2[facei] = n[facei] > 0 ? sqr(m[facei])/n[facei] : 0;
            }
            if (missing.found(quantityNames[massMax]))
            {
                mMax[facei] = n[facei] > 0 ? m[facei]/n[facei] : 0;
            }
        }
    }

    // A deposit without size classes (written with resuspension off):
    // all of a face's deposit goes into the class of its mean diameter
    if (classMass_.size() && missing.found("snowMass_c0"))
    {
        const scalar pi = constant::mathematical::pi;
        for (const label patchi : settings_.patches)
        {
            const scalarField& m = *values_[mass][patchi];
            const scalarField& m2 = *values_[massSqr][patchi];
            const scalarField& d = *values_[meanDiameter][patchi];
            forAll(m, facei)
            {
                if (m[facei] > 0)
                {
                    const label k = sizeClass(d[facei]);
                    (*classMassValues_[k][patchi])[facei] = m[facei];
                    (*classMassSqrValues_[k][patchi])[facei] = m2[facei];
                    (*classNumberValues_[k][patchi])[facei] =
                        d[facei] > 0
                      ? m[facei]/(settings_.rho*pi*pow3(d[facei])/6)
                      : 0;
                }
            }
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::snowDeposits::snowDeposits
(
    const fvMesh& mesh,
    const word& cloudName,
    const settings& s
)
:
    regIOobject
    (
        IOobject
        (
            objectName(cloudName),
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        )
    ),
    mesh_(mesh),
    settings_(s),
    fields_(nQuantities),
    classMass_(),
    classNumber_(),
    classMassSqr_(),
    values_(nQuantities),
    counters_(s.patches.size()),
    parcelMassSeen_(0),
    parcelMassSeenOnce_(0),
    parcelMassBound_(0),
    weightFactorBound_(1),
    classMassValues_(),
    classNumberValues_(),
    classMassSqrValues_()
{
    DynamicList<word> missing;
    label nRead = 0;

    // A field of the deposit, read if present; missing ones are noted
    auto make = [&]
    (
        const word& suffix, const dimensionSet& d, bool read,
        bool write = true
    )
    {
        const word name(cloudName + ":" + suffix);
        if (read)
        {
            IOobject io(name, mesh.time().timeName(), mesh);
            if (io.typeHeaderOk<volScalarField>(true))
            {
                ++nRead;
            }
            else
            {
                missing.append(suffix);
            }
        }
        return newField(name, d, read, write && settings_.write);
    };

    for (label q = 0; q < nQuantities; ++q)
    {
        fields_.set
        (
            q,
            make
            (
                quantityNames[q], dimensions(quantity(q)), q < firstDerived,
                settings_.melting || !meltQuantity(quantity(q))
            )
        );
        values_[q] = patchValues(fields_[q]);
    }

    const label nClasses =
        settings_.classEdges.size() ? settings_.classEdges.size() + 1 : 0;
    classMass_.setSize(nClasses);
    classNumber_.setSize(nClasses);
    classMassSqr_.setSize(nClasses);
    classMassValues_.setSize(nClasses);
    classNumberValues_.setSize(nClasses);
    classMassSqrValues_.setSize(nClasses);
    for (label k = 0; k < nClasses; ++k)
    {
        const word c(Foam::name(k));
        classMass_.set(k, make("snowMass_c" + c, dimMass, true));
        classNumber_.set(k, make("snowNumber_c" + c, dimless, true));
        classMassSqr_.set(k, make("snowMassSqr_c" + c, sqr(dimMass), true));
        classMassValues_[k] = patchValues(classMass_[k]);
        classNumberValues_[k] = patchValues(classNumber_[k]);
        classMassSqrValues_[k] = patchValues(classMassSqr_[k]);
    }

    if (nRead)
    {
        completeRestart(missing);
        Info<< "    Read deposit fields " << cloudName << ":snow* from time "
            << mesh.time().timeName() << endl;
    }

    refreshWallState();
    refreshHeatFlux(mesh.time().value());
}


// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

Foam::word Foam::snowDeposits::objectName(const word& cloudName)
{
    return cloudName + ":snowDeposits";
}


bool Foam::snowDeposits::meltQuantity(const quantity q)
{
    return (q >= melted && q <= meltHeatMax) || q == meltHeatFlux;
}


Foam::snowDeposits& Foam::snowDeposits::New
(
    const fvMesh& mesh,
    const word& cloudName,
    const settings& s
)
{
    if (mesh.foundObject<snowDeposits>(objectName(cloudName)))
    {
        FatalErrorInFunction
            << "Cloud " << cloudName << " has a snow deposit already: one"
            << " snowInteraction model per cloud." << nl << exit(FatalError);
    }
    snowDeposits* ptr = new snowDeposits(mesh, cloudName, s);
    ptr->store();
    return *ptr;
}


void Foam::snowDeposits::readSnowOnSnow
(
    const dictionary& coeffs,
    settings& s
)
{
    // Hexagonal packing of one layer: pi/(2 sqrt 3) = 0.9069
    s.snowOnSnow = false;
    s.layerCoverage = 0.9069;

    if (coeffs.isDict("snowOnSnow"))
    {
        const dictionary& d = coeffs.subDict("snowOnSnow");
        snowDict::checkKeywords(d, wordList({"active", "coverage"}));
        s.snowOnSnow = snowDict::get<bool>(d, "active");
        s.layerCoverage =
            snowDict::readBounded(d, "coverage", s.layerCoverage, 0, 1, true);
    }
    else if (coeffs.found("snowOnSnow"))
    {
        FatalIOErrorInFunction(coeffs)
            << "Entry 'snowOnSnow' must be a dictionary"
            << " { active <bool>; coverage <(0, 1]>; }" << nl
            << exit(FatalIOError);
    }
}


const Foam::snowDeposits& Foam::snowDeposits::find
(
    const objectRegistry& obr,
    const word& cloudName
)
{
    const snowDeposits* ptr =
        obr.findObject<snowDeposits>(objectName(cloudName));
    if (!ptr)
    {
        FatalErrorInFunction
            << "No snow deposit of cloud " << cloudName << ": the cloud"
            << " must use patchInteractionModel snowInteraction." << nl
            << "    Snow deposits present: "
            << obr.sortedNames<snowDeposits>() << nl
            << exit(FatalError);
    }
    return *ptr;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::snowDeposits::refreshWallState()
{
    for (const label patchi : settings_.patches)
    {
        forAll(*values_[mass][patchi], facei)
        {
            updateDerived(patchi, facei, true);
        }
    }
}


void Foam::snowDeposits::refreshHeatFlux(const scalar t)
{
    const scalar td = drivingTime(t);
    for (const label patchi : settings_.patches)
    {
        const scalarField& q = *values_[meltHeat][patchi];
        scalarField& flux = *values_[meltHeatFlux][patchi];
        const scalarField& magSf = mesh_.magSf().boundaryField()[patchi];
        forAll(q, facei)
        {
            flux[facei] = td > 0 ? q[facei]/(magSf[facei]*td) : 0;
        }
    }
}


Foam::snowDeposits::grainClass Foam::snowDeposits::classOf
(
    const label patchi,
    const label facei,
    const label k
) const
{
    grainClass g;
    g.mass = (*classMassValues_[k][patchi])[facei];
    g.number = (*classNumberValues_[k][patchi])[facei];
    g.massSqr = (*classMassSqrValues_[k][patchi])[facei];
    g.d =
        g.mass > 0 && g.number > 0
      ? cbrt(6*g.mass/(constant::mathematical::pi*settings_.rho*g.number))
      : 0;
    return g;
}


Foam::snowDeposits::grainClass Foam::snowDeposits::removeClass
(
    const label patchi,
    const label facei,
    const label k
)
{
    const grainClass g(classOf(patchi, facei, k));

    scalar& m = (*values_[mass][patchi])[facei];
    scalar& dMean = (*values_[meanDiameter][patchi])[facei];
    scalar& m2 = (*values_[massSqr][patchi])[facei];
    scalar& mMax = (*values_[massMax][patchi])[facei];

    (*values_[removed][patchi])[facei] += g.mass;
    (*classMassValues_[k][patchi])[facei] = 0;
    (*classNumberValues_[k][patchi])[facei] = 0;
    (*classMassSqrValues_[k][patchi])[facei] = 0;

    // What is left is the sum of the classes left (no round-off residue)
    scalar mLeft = 0;
    scalar m2Left = 0;
    forAll(classMassValues_, c)
    {
        mLeft += (*classMassValues_[c][patchi])[facei];
        m2Left += (*classMassSqrValues_[c][patchi])[facei];
    }
    dMean = mLeft > 0 ? max(scalar(0), (m*dMean - g.mass*g.d)/mLeft) : 0;
    m = mLeft;
    m2 = m2Left;
    // No parcel left is larger than what is left
    mMax = min(mMax, mLeft);

    updateDerived(patchi, facei);

    return g;
}


Foam::scalar Foam::snowDeposits::sum
(
    const quantity q,
    const label patchi
) const
{
    scalar s = 0;
    if (values_[q][patchi])
    {
        s = Foam::sum(*values_[q][patchi]);
    }
    return returnReduce(s, sumOp<scalar>());
}


void Foam::snowDeposits::addSums
(
    const sumKind k,
    const label patchi,
    const labelUList* faces,
    snowPhysics::statistics::DepositSums& s
) const
{
    // The parcel count, sum, sum of squares and largest-value fields
    static const quantity fieldsOf[3][4] =
    {
        { stuck, mass, massSqr, massMax },
        { meltedParcels, melted, meltedSqr, meltedMax },
        { meltedParcels, meltHeat, meltHeatSqr, meltHeatMax }
    };
    const quantity* q = fieldsOf[label(k)];
    const scalarField& n = *values_[q[0]][patchi];
    const scalarField& m = *values_[q[1]][patchi];
    const scalarField& m2 = *values_[q[2]][patchi];
    const scalarField& mMax = *values_[q[3]][patchi];

    const label nFaces = faces ? faces->size() : n.size();
    for (label i = 0; i < nFaces; ++i)
    {
        const label facei = faces ? (*faces)[i] : i;
        s.n += n[facei];
        s.sum_kg += m[facei];
        s.sumSqr_kg2 += m2[facei];
        s.max_kg = max(s.max_kg, mMax[facei]);
    }
}


Foam::scalar Foam::snowDeposits::largestContribution(const sumKind k) const
{
    scalarList seen(2);
    seen[0] = parcelMassSeen_;
    seen[1] = parcelMassSeenOnce_;
    Pstream::listCombineGather(seen, maxEqOp<scalar>());
    Pstream::listCombineScatter(seen);
    return largestContribution(k, seen[0], seen[1]);
}


Foam::scalar Foam::snowDeposits::largestContribution
(
    const sumKind k,
    const scalar parcelMassSeenGlobal,
    const scalar parcelMassSeenOnceGlobal
) const
{
    // A parcel stuck after the spin-up counts F times (exposureFactor);
    // weight windows can raise an injected parcel's weight by up to
    // weightFactorBound_ (a rouletted survivor).  Resuspended snow counts
    // once: its mass is a deposit's, already extrapolated
    const scalar mMax =
        max(parcelMassSeenGlobal, weightFactorBound_*parcelMassBound_);
    const scalar w = max
    (
        max(settings_.shotFactor, scalar(1))*mMax, parcelMassSeenOnceGlobal
    );
    return k == sumKind::heat ? w*settings_.meltHeatPerKg : w;
}


Foam::List<snowPhysics::statistics::Estimate>
Foam::snowDeposits::estimates
(
    List<snowPhysics::statistics::DepositSums>& sums,
    const UList<sumKind>& kinds,
    const UList<string>& names,
    scalarList* add
) const
{
    // One reduction: the sums, the caller's values and the largest parcel
    // mass seen
    scalarList big(2);
    big[0] = parcelMassSeen_;
    big[1] = parcelMassSeenOnce_;
    reduceSums(sums, add, &big);

    List<snowPhysics::statistics::Estimate> e(sums.size());
    forAll(sums, i)
    {
        const scalar wM = largestContribution(kinds[i], big[0], big[1]);

        // A sum whose own largest parcel exceeds w_M (a restart without
        // the stored largest parcel) is bounded with its own
        const scalar w = max(wM, sums[i].max_kg);
        if (w <= 0)
        {
            // No parcel was ever present or injected: nothing can
            // deposit, the sum is empty and exactly zero
            continue;
        }
        try
        {
            e[i] = snowPhysics::statistics::estimate(sums[i], w);
        }
        catch (const snowPhysics::InputError& err)
        {
            FatalErrorInFunction
                << "Deposit statistics of " << names[i].c_str() << ": "
                << err.what() << nl << "    (" << sums[i].n << " parcels, "
                << sums[i].sum_kg << ", " << sums[i].sumSqr_kg2
                << " squared, largest " << sums[i].max_kg
                << "; largest possible parcel " << wM << ")" << nl
                << exit(FatalError);
        }
    }
    return e;
}


Foam::List<snowPhysics::statistics::Estimate>
Foam::snowDeposits::patchEstimates
(
    const UList<sumKind>& kinds,
    const labelUList& patches
) const
{
    const label nPatches = patches.size();
    List<snowPhysics::statistics::DepositSums> sums(kinds.size()*nPatches);
    List<sumKind> kindOf(sums.size());
    List<string> names(sums.size());
    forAll(kinds, k)
    {
        forAll(patches, i)
        {
            const label j = k*nPatches + i;
            addSums(kinds[k], patches[i], nullptr, sums[j]);
            kindOf[j] = kinds[k];
            names[j] = "patch " + mesh_.boundaryMesh()[patches[i]].name();
        }
    }
    return estimates(sums, kindOf, names);
}


void Foam::snowDeposits::reduceSums
(
    UList<snowPhysics::statistics::DepositSums>& sums
)
{
    reduceSums(sums, nullptr, nullptr);
}


void Foam::snowDeposits::reduceSums
(
    UList<snowPhysics::statistics::DepositSums>& sums,
    scalarList* extraAdd,
    scalarList* extraBig
)
{
    if (!Pstream::parRun())
    {
        return;
    }
    // Element-wise combine operations: each value is reduced as it would
    // be alone (the same order of the additions, the same round-off)
    const label nAdd = extraAdd ? extraAdd->size() : 0;
    const label nBig = extraBig ? extraBig->size() : 0;
    scalarList add(3*sums.size() + nAdd);
    scalarList big(sums.size() + nBig);
    forAll(sums, i)
    {
        add[3*i] = sums[i].n;
        add[3*i + 1] = sums[i].sum_kg;
        add[3*i + 2] = sums[i].sumSqr_kg2;
        big[i] = sums[i].max_kg;
    }
    for (label j = 0; j < nAdd; ++j)
    {
        add[3*sums.size() + j] = (*extraAdd)[j];
    }
    for (label j = 0; j < nBig; ++j)
    {
        big[sums.size() + j] = (*extraBig)[j];
    }
    Pstream::listCombineGather(add, plusEqOp<scalar>());
    Pstream::listCombineScatter(add);
    Pstream::listCombineGather(big, maxEqOp<scalar>());
    Pstream::listCombineScatter(big);
    forAll(sums, i)
    {
        sums[i].n = add[3*i];
        sums[i].sum_kg = add[3*i + 1];
        sums[i].sumSqr_kg2 = add[3*i + 2];
        sums[i].max_kg = big[i];
    }
    for (label j = 0; j < nAdd; ++j)
    {
        (*extraAdd)[j] = add[3*sums.size() + j];
    }
    for (label j = 0; j < nBig; ++j)
    {
        (*extraBig)[j] = big[sums.size() + j];
    }
}


// ************************************************************************* //
