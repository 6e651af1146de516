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

#include "SnowImpactStats.H"
#include "snowDictionary.H"
#include "wallPolyPatch.H"
#include "wordRes.H"
#include <algorithm>

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

template<class CloudType>
Foam::label Foam::SnowImpactStats<CloudType>::sizeClass(const scalar d) const
{
    if (diameters_.empty())
    {
        return 0;
    }
    forAll(diameters_, i)
    {
        if (mag(d - diameters_[i]) <= 0.01*diameters_[i])
        {
            return i;
        }
    }
    return -1;
}


template<class CloudType>
Foam::word Foam::SnowImpactStats<CloudType>::slotName(const label slot) const
{
    const label nc = nClasses();
    const word patch
    (
        this->owner().mesh().boundaryMesh()[patchIDs_[slot/nc]].name()
    );
    return
        diameters_.empty()
      ? patch
      : word(patch + "_d" + Foam::name(slot % nc));
}


template<class CloudType>
Foam::string Foam::SnowImpactStats<CloudType>::layout() const
{
    OStringStream os;
    os.precision(10);
    os  << "patches";
    for (const label patchi : patchIDs_)
    {
        os  << ' ' << this->owner().mesh().boundaryMesh()[patchi].name();
    }
    os  << " diameters " << diameters_ << " normalBins " << normalBins_
        << " tangentialBins " << tangentialBins_ << " weight "
        << label(weight_);
    return os.str();
}


template<class CloudType>
void Foam::SnowImpactStats<CloudType>::addToHistogram
(
    scalar* s,
    const scalarList& edges,
    const scalar v,
    const scalar w
)
{
    // k = the number of edges <= v: 0 below the first edge, the bin
    // [edges[k-1], edges[k]) for 0 < k < n, n at or above the last edge
    const label k =
        label(std::upper_bound(edges.cbegin(), edges.cend(), v) - edges.cbegin());
    s[k] += 1;
    s[edges.size() + 1 + k] += w;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::SnowImpactStats<CloudType>::SnowImpactStats
(
    const dictionary& dict,
    CloudType& owner,
    const word& modelName
)
:
    CloudFunctionObject<CloudType>(dict, owner, modelName, typeName),
    patchIDs_(),
    patchSlot_(),
    diameters_(),
    normalBins_(),
    tangentialBins_(),
    weight_(massWeight),
    local_(),
    stored_(),
    total_(),
    seriesFile_()
{
    // (a char array: a string would be written in quotes)
    const std::string whatText
    (
        "the " + typeName + " cloud function object " + modelName
    );
    const char* what = whatText.c_str();
    snowDict::checkKeywords
    (
        dict,
        {
            "type", "patches", "normalBins", "tangentialBins", "weight",
            "diameters"
        },
        whatText
    );

    // Patches: the listed names, groups or regular expressions, each of
    // which must match; default every wall patch
    const polyBoundaryMesh& bMesh = owner.mesh().boundaryMesh();
    if (dict.found("patches", keyType::LITERAL))
    {
        const wordRes names(snowDict::get<wordRes>(dict, "patches"));
        for (const wordRe& name : names)
        {
            if (bMesh.patchSet(wordRes(1, name), false).empty())
            {
                FatalIOErrorInFunction(dict)
                    << "Entry 'patches' of " << what << ": " << name
                    << " matches no patch or patch group." << nl
                    << "    Patches of the mesh: " << bMesh.names() << nl
                    << exit(FatalIOError);
            }
        }
        patchIDs_ = bMesh.patchSet(names, false).sortedToc();
    }
    else
    {
        DynamicList<label> walls;
        forAll(bMesh, patchi)
        {
            if (isA<wallPolyPatch>(bMesh[patchi]))
            {
                walls.append(patchi);
            }
        }
        patchIDs_.transfer(walls);
    }
    if (patchIDs_.empty())
    {
        FatalIOErrorInFunction(dict)
            << what << " has no patch to record: the mesh has no wall patch"
            << " and no 'patches' entry names one." << nl
            << "    Patches of the mesh: " << bMesh.names() << nl
            << exit(FatalIOError);
    }
    patchSlot_.setSize(bMesh.size(), -1);
    forAll(patchIDs_, i)
    {
        patchSlot_[patchIDs_[i]] = i;
    }

    diameters_ = snowDict::getOrDefault<scalarList>
    (
        dict, "diameters", scalarList()
    );
    if (dict.found("diameters", keyType::LITERAL))
    {
        if (diameters_.empty() || min(diameters_) <= 0)
        {
            FatalIOErrorInFunction(dict)
                << "diameters " << diameters_ << " of " << what << ": valid"
                << " entries are a non-empty list of diameters > 0 [m]"
                << exit(FatalIOError);
        }
    }

    for (const word key : {"normalBins", "tangentialBins"})
    {
        scalarList& edges =
            key == "normalBins" ? normalBins_ : tangentialBins_;
        edges = snowDict::get<scalarList>(dict, key);
        bool increasing = edges.size() >= 2;
        for (label i = 1; i < edges.size(); ++i)
        {
            increasing = increasing && edges[i] > edges[i-1];
        }
        if (!increasing)
        {
            FatalIOErrorInFunction(dict)
                << key << " " << edges << " of " << what << ": valid entries"
                << " are at least two increasing bin edges [m/s]"
                << exit(FatalIOError);
        }
    }

    const word w(snowDict::getOrDefault<word>(dict, "weight", "mass"));
    if (w == "mass")
    {
        weight_ = massWeight;
    }
    else if (w == "particles")
    {
        weight_ = particlesWeight;
    }
    else if (w == "parcels")
    {
        weight_ = parcelsWeight;
    }
    else
    {
        FatalIOErrorInFunction(dict)
            << "weight " << w << " of " << what << ": valid choices are"
            << " mass (nParticle x mass), particles (nParticle) and parcels"
            << " (1)" << exit(FatalIOError);
    }

    const label n = patchIDs_.size()*nClasses()*slotSize();
    local_.setSize(n, Zero);
    stored_.setSize(n, Zero);

    // A restart: the sums of the run it continues (every processor holds
    // the global sums)
    const string storedLayout
    (
        this->getModelProperty("layout", string::null)
    );
    if (!storedLayout.empty())
    {
        const scalarList sums(this->getModelProperty("sums", scalarList()));
        if (storedLayout != layout() || sums.size() != n)
        {
            FatalErrorInFunction
                << what << ": the impact sums stored in the cloud's output"
                << " properties (uniform/lagrangian/" << owner.name()
                << ") were made with other settings:" << nl
                << "    stored:  " << storedLayout << nl
                << "    current: " << layout() << nl
                << "    Restore the settings of the run this one restarts"
                << " from, or give the object another name (it starts from"
                << " zero then)." << exit(FatalError);
        }
        stored_ = sums;
        scalar nImpacts = 0;
        for (label slot = 0; slot < patchIDs_.size()*nClasses(); ++slot)
        {
            nImpacts += stored_[slot*slotSize() + mCount];
        }
        Info<< "    " << typeName << " " << modelName << ": continues the"
            << " stored sums (" << nImpacts << " impacts)" << endl;
    }
    total_ = stored_;

    if (Pstream::master())
    {
        const fileName dir
        (
            owner.mesh().time().globalPath()/functionObject::outputPrefix
           /"lagrangian"/owner.name()/modelName
           /owner.mesh().time().timeName()
        );
        mkDir(dir);
        seriesFile_.reset(new OFstream(dir/"impactStats.dat"));
        OFstream& os = *seriesFile_;
        os.precision(10);
        os  << "# Impact speeds since the start of the case: V_n normal"
            << " (towards the wall), V_t tangential [m/s], weight " << w
            << "; n impacts, W summed weight, weighted mean, rms and the"
            << " standard error of the mean" << nl;
        if (!diameters_.empty())
        {
            os  << "# Classes _d<i>: d [m] = " << diameters_ << nl;
        }
        os  << "# Time";
        for (label s = 0; s < patchIDs_.size()*nClasses(); ++s)
        {
            const word sn(slotName(s));
            for
            (
                const word c
              : {
                    "n", "W", "meanVn", "rmsVn", "meanVnSE", "meanVt",
                    "rmsVt", "meanVtSE"
                }
            )
            {
                os  << tab << sn << "_" << c;
            }
        }
        os  << endl;
    }
}


template<class CloudType>
Foam::SnowImpactStats<CloudType>::SnowImpactStats
(
    const SnowImpactStats<CloudType>& is
)
:
    CloudFunctionObject<CloudType>(is),
    patchIDs_(is.patchIDs_),
    patchSlot_(is.patchSlot_),
    diameters_(is.diameters_),
    normalBins_(is.normalBins_),
    tangentialBins_(is.tangentialBins_),
    weight_(is.weight_),
    local_(is.local_),
    stored_(is.stored_),
    total_(is.total_),
    seriesFile_(is.seriesFile_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
SNOWFOAM_CFO_HOOK_RETURN Foam::SnowImpactStats<CloudType>::postPatch
(
    const typename CloudType::parcelType& p,
    const polyPatch& pp,
    SNOWFOAM_CFO_HOOK_KEEP_ARGS
)
{
    const label patchSlot = patchSlot_[pp.index()];
    const label c = patchSlot < 0 ? -1 : sizeClass(p.d());
    if (c < 0)
    {
        SNOWFOAM_CFO_HOOK_KEEP(true);
    }

    // The face's outward normal and velocity at the hit
    vector nw, Up;
    p.patchData(nw, Up);
    const vector Ur(p.U() - Up);
    const scalar vn = Ur & nw;
    const scalar vt = mag(Ur - vn*nw);
    const scalar w =
        weight_ == massWeight ? p.nParticle()*p.mass()
      : weight_ == particlesWeight ? p.nParticle()
      : 1.0;

    scalar* s = local_.begin() + (patchSlot*nClasses() + c)*slotSize();
    s[mCount] += 1;
    s[mW] += w;
    s[mW2] += w*w;
    s[mVn] += w*vn;
    s[mVn2] += w*vn*vn;
    s[mW2Vn] += w*w*vn;
    s[mW2Vn2] += w*w*vn*vn;
    s[mVt] += w*vt;
    s[mVt2] += w*vt*vt;
    s[mW2Vt] += w*w*vt;
    s[mW2Vt2] += w*w*vt*vt;
    addToHistogram(s + histOffset(0), normalBins_, vn, w);
    addToHistogram(s + histOffset(1), tangentialBins_, vt, w);

    SNOWFOAM_CFO_HOOK_KEEP(true);
}


template<class CloudType>
void Foam::SnowImpactStats<CloudType>::postEvolve(SNOWFOAM_CFO_EVOLVE_ARGS)
{
    // The sums of every processor, on every processor (each stores them
    // in its output properties); reduce is not deprecated in any release
    scalarField sums(local_);
    reduce(sums, sumOp<scalarField>());
    forAll(total_, i)
    {
        total_[i] = stored_[i] + sums[i];
    }

    if (Pstream::master())
    {
        OFstream& os = *seriesFile_;
        os  << this->owner().mesh().time().value();
        for (label slot = 0; slot < patchIDs_.size()*nClasses(); ++slot)
        {
            const scalar* s = total_.cdata() + slot*slotSize();
            const scalar W = s[mW];
            os  << tab << s[mCount] << tab << W;
            for (const label k : {label(mVn), label(mVt)})
            {
                // k: sum w v; k+1: sum w v^2; k+2: sum w^2 v; k+3: sum
                // w^2 v^2
                scalar mean = 0, rms = 0, se = 0;
                if (W > 0)
                {
                    mean = s[k]/W;
                    rms = sqrt(max(s[k+1]/W, scalar(0)));
                    se = sqrt
                    (
                        max
                        (
                            s[k+3] - 2*mean*s[k+2] + sqr(mean)*s[mW2],
                            scalar(0)
                        )
                    )/W;
                }
                os  << tab << mean << tab << rms << tab << se;
            }
        }
        os  << nl;
        os.flush();
    }

    CloudFunctionObject<CloudType>::postEvolve(SNOWFOAM_CFO_EVOLVE_PASS);
}


template<class CloudType>
void Foam::SnowImpactStats<CloudType>::write()
{
    this->setModelProperty("layout", layout());
    this->setModelProperty("sums", total_);

    if (!Pstream::master())
    {
        return;
    }
    const CloudType& cloud = this->owner();
    const fileName dir
    (
        cloud.mesh().time().globalPath()/functionObject::outputPrefix
       /"lagrangian"/cloud.name()/this->modelName()
       /cloud.mesh().time().timeName()
    );
    mkDir(dir);
    OFstream os(dir/"histograms.dat");
    os.precision(10);
    os  << "# Impact-speed histograms since the start of the case, time "
        << cloud.mesh().time().value() << ": per patch (and class) and"
        << " component the bin [low, high) [m/s], its impacts, weight and"
        << " weight fraction" << nl
        << "# slot" << tab << "component" << tab << "low" << tab << "high"
        << tab << "n" << tab << "weight" << tab << "fraction" << nl;
    for (label slot = 0; slot < patchIDs_.size()*nClasses(); ++slot)
    {
        const scalar* s = total_.cdata() + slot*slotSize();
        for (label comp = 0; comp < 2; ++comp)
        {
            const scalarList& edges = comp == 0 ? normalBins_ : tangentialBins_;
            const scalar* h = s + histOffset(comp);
            const label ne = edges.size();
            for (label k = 0; k <= ne; ++k)
            {
                os  << slotName(slot) << tab
                    << (comp == 0 ? "normal" : "tangential") << tab;
                if (k == 0)
                {
                    os  << "-inf";
                }
                else
                {
                    os  << edges[k-1];
                }
                os  << tab;
                if (k == ne)
                {
                    os  << "inf";
                }
                else
                {
                    os  << edges[k];
                }
                os  << tab << h[k] << tab << h[ne + 1 + k] << tab
                    << (s[mW] > 0 ? h[ne + 1 + k]/s[mW] : scalar(0)) << nl;
            }
        }
    }
}


// ************************************************************************* //
