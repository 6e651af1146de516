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

#include "snowInjectionSource.H"
#include "snowDictionary.H"
#include "DynamicList.H"
#include "Pstream.H"

#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::snowInjectionSource::readRectangle
(
    const dictionary& dict,
    point& origin,
    vector& edge1,
    vector& edge2
)
{
    origin = snowDict::get<point>(dict, "origin");
    edge1 = snowDict::get<vector>(dict, "edge1");
    edge2 = snowDict::get<vector>(dict, "edge2");

    const scalar m1 = mag(edge1), m2 = mag(edge2);
    if (!(m1 > VSMALL) || !(m2 > VSMALL) || mag(edge1 ^ edge2) < 1e-9*m1*m2)
    {
        FatalIOErrorInFunction(dict)
            << "Entries 'edge1' = " << edge1 << " and 'edge2' = " << edge2
            << " in dictionary " << dict.name() << " do not span a"
            << " rectangle." << nl
            << "    Valid: two non-zero, non-parallel edge vectors [m] from"
            << " 'origin' (the area is |edge1 x edge2|)" << nl
            << exit(FatalIOError);
    }
}


void Foam::snowInjectionSource::rectangleCoordinates
(
    const point& o,
    const vector& e1,
    const vector& e2,
    const point& p,
    scalar& s,
    scalar& t
)
{
    // Dual basis in the plane of e1, e2
    const vector n = e1 ^ e2;
    const vector g1 = (e2 ^ n)/(e1 & (e2 ^ n));
    const vector g2 = (n ^ e1)/(e2 & (n ^ e1));
    s = (p - o) & g1;
    t = (p - o) & g2;
}


void Foam::snowInjectionSource::readFocus
(
    const dictionary& pi,
    const word& aType
)
{
    const wordList keys
    (
        type_ == areaType::rectangle
      ? wordList({"fraction", "origin", "edge1", "edge2"})
      : wordList({"fraction", "min", "max"})
    );
    for (const entry& e : pi)
    {
        if (!keys.found(e.keyword()))
        {
            FatalIOErrorInFunction(pi)
                << "Unknown entry '" << e.keyword() << "' in dictionary "
                << pi.name() << " (area " << aType << ")" << nl
                << "    Valid entries: " << keys << nl
                << exit(FatalIOError);
        }
    }

    if (type_ == areaType::rectangle)
    {
        readRectangle(pi, focusOrigin_, focusEdge1_, focusEdge2_);
        focusArea_ = mag(focusEdge1_ ^ focusEdge2_);

        // In the plane of the area and inside it
        const vector n = rectangleNormal();
        const scalar L = max(mag(edge1_), mag(edge2_));
        const scalar tol = 1e-6;
        const bool coplanar =
            mag((focusOrigin_ - origin_) & n) <= tol*L
         && mag(focusEdge1_ & n) <= tol*mag(focusEdge1_)
         && mag(focusEdge2_ & n) <= tol*mag(focusEdge2_);
        bool inside = true;
        const point corners[4] =
        {
            focusOrigin_, focusOrigin_ + focusEdge1_,
            focusOrigin_ + focusEdge2_,
            focusOrigin_ + focusEdge1_ + focusEdge2_
        };
        for (const point& c : corners)
        {
            scalar s, t;
            rectangleCoordinates(origin_, edge1_, edge2_, c, s, t);
            inside = inside
                && s >= -tol && s <= 1 + tol && t >= -tol && t <= 1 + tol;
        }
        if (!coplanar || !inside)
        {
            FatalIOErrorInFunction(pi)
                << "The focus rectangle (origin " << focusOrigin_
                << ", edge1 " << focusEdge1_ << ", edge2 " << focusEdge2_
                << ") in dictionary " << pi.name() << " is not "
                << (coplanar ? "inside" : "in the plane of")
                << " the injection rectangle (origin " << origin_
                << ", edge1 " << edge1_ << ", edge2 " << edge2_ << ")."
                << nl << "    Valid: a rectangle in the plane of and"
                << " within the area" << nl << exit(FatalIOError);
        }
    }
    else
    {
        focusMin_ = snowDict::get<point>(pi, "min");
        focusMax_ = snowDict::get<point>(pi, "max");
        if
        (
            !(focusMax_.x() > focusMin_.x())
         || !(focusMax_.y() > focusMin_.y())
         || !(focusMax_.z() > focusMin_.z())
        )
        {
            FatalIOErrorInFunction(pi)
                << "Entries 'min' = " << focusMin_ << " and 'max' = "
                << focusMax_ << " in dictionary " << pi.name()
                << " are not a box." << nl
                << "    Valid: max > min in every component" << nl
                << exit(FatalIOError);
        }
    }
}


void Foam::snowInjectionSource::setPatchGeometry()
{
    const polyPatch& patch = mesh_.boundaryMesh()[patchId_];
    const pointField& points = mesh_.points();

    DynamicList<face> triFaces(2*patch.size());
    DynamicList<label> triToFace(2*patch.size());
    DynamicList<scalar> cum(2*patch.size() + 1);
    DynamicList<face> tris(8);
    cum.append(0);

    const bool useFocus = focusActive_ && type_ == areaType::patch;
    DynamicList<label> focusTris;
    DynamicList<scalar> focusCum;
    focusCum.append(0);
    DynamicList<bool> inFocus(2*patch.size());

    forAll(patch, facei)
    {
        const face& f = patch[facei];
        const point c = f.centre(points);
        const bool faceInFocus =
            useFocus
         && c.x() >= focusMin_.x() && c.x() <= focusMax_.x()
         && c.y() >= focusMin_.y() && c.y() <= focusMax_.y()
         && c.z() >= focusMin_.z() && c.z() <= focusMax_.z();

        tris.clear();
        f.triangles(points, tris);
        for (const face& t : tris)
        {
            const scalar a = t.mag(points);
            if (faceInFocus)
            {
                focusTris.append(triFaces.size());
                focusCum.append(focusCum.last() + a);
            }
            inFocus.append(faceInFocus);
            triFaces.append(t);
            triToFace.append(facei);
            cum.append(cum.last() + a);
        }
    }

    triFaces_.transfer(triFaces);
    triToFace_.transfer(triToFace);
    triCumulative_.transfer(cum);
    triInFocus_.transfer(inFocus);
    focusTris_.transfer(focusTris);
    focusCumulative_.transfer(focusCum);

    // Per-processor totals, gathered on every processor, as cumulative sums
    auto procCum = [](const scalar local)
    {
        scalarList all(Pstream::nProcs(), Zero);
        all[Pstream::myProcNo()] = local;
        Pstream::listCombineGather(all, maxEqOp<scalar>());
        Pstream::listCombineScatter(all);
        scalarList c(all.size() + 1, Zero);
        forAll(all, i)
        {
            c[i + 1] = c[i] + all[i];
        }
        return c;
    };
    procCumulative_ = procCum(triCumulative_.last());
    focusProcCumulative_ = procCum(focusCumulative_.last());

    area_ = procCumulative_.last();
    if (useFocus)
    {
        focusArea_ = focusProcCumulative_.last();
    }
}


Foam::label Foam::snowInjectionSource::pickTriangle
(
    const scalar x,
    const scalarList& procCum,
    const scalarList& cum,
    const labelList& tris
) const
{
    // The processor: procCum[p] <= x < procCum[p + 1]
    label proci =
        label
        (
            std::upper_bound(procCum.begin() + 1, procCum.end(), x)
          - (procCum.begin() + 1)
        );
    proci = min(proci, Pstream::nProcs() - 1);
    // Skip processors without area (x exactly on a boundary)
    while (proci > 0 && procCum[proci + 1] <= procCum[proci]) --proci;

    if (proci != Pstream::myProcNo() || cum.size() < 2)
    {
        return -1;
    }

    const scalar xLocal = x - procCum[proci];
    label k =
        label
        (
            std::upper_bound(cum.begin() + 1, cum.end(), xLocal)
          - (cum.begin() + 1)
        );
    k = min(k, cum.size() - 2);
    return tris.size() ? tris[k] : k;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::snowInjectionSource::snowInjectionSource
(
    const dictionary& dict,
    const polyMesh& mesh
)
:
    mesh_(mesh),
    type_(areaType::rectangle),
    area_(0),
    origin_(Zero),
    edge1_(Zero),
    edge2_(Zero),
    patchName_(),
    patchId_(-1),
    focusActive_(dict.found("positionImportance", keyType::LITERAL)),
    focusOrigin_(Zero),
    focusEdge1_(Zero),
    focusEdge2_(Zero),
    focusMin_(Zero),
    focusMax_(Zero),
    focusArea_(0)
{
    const word aType(snowDict::get<word>(dict, "area"));
    if (aType == "rectangle")
    {
        type_ = areaType::rectangle;
        if (dict.found("patch", keyType::LITERAL))
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'patch' in dictionary " << dict.name()
                << " is not used with 'area rectangle'; remove it" << nl
                << exit(FatalIOError);
        }
        readRectangle(dict.subDict("rectangle"), origin_, edge1_, edge2_);
        area_ = mag(edge1_ ^ edge2_);
    }
    else if (aType == "patch")
    {
        type_ = areaType::patch;
        if (dict.found("rectangle", keyType::LITERAL))
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'rectangle' in dictionary " << dict.name()
                << " is not used with 'area patch'; remove it" << nl
                << exit(FatalIOError);
        }
        patchName_ = snowDict::get<word>(dict, "patch");
        const polyBoundaryMesh& bMesh = mesh_.boundaryMesh();
        patchId_ = bMesh.findPatchID(patchName_);
        if (patchId_ < 0)
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'patch' = " << patchName_ << " in dictionary "
                << dict.name() << " is not a patch of the mesh." << nl
                << "    Patches of the mesh: " << bMesh.names() << nl
                << exit(FatalIOError);
        }
    }
    else
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'area' = " << aType << " in dictionary " << dict.name()
            << " is not valid." << nl
            << "    Valid: rectangle, patch" << nl << exit(FatalIOError);
    }

    if (focusActive_)
    {
        readFocus(dict.subDict("positionImportance"), aType);
    }

    if (type_ == areaType::patch)
    {
        setPatchGeometry();

        if (focusActive_ && !(focusArea_ > 0))
        {
            const dictionary& pi = dict.subDict("positionImportance");
            FatalIOErrorInFunction(pi)
                << "No face of patch " << patchName_ << " has its centre in"
                << " the box min " << focusMin_ << " max " << focusMax_
                << " of dictionary " << pi.name() << nl
                << "    Valid: a box holding at least one face centre"
                << nl << exit(FatalIOError);
        }
    }

    if (!(area_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "The injection area (" << aType << ") of dictionary "
            << dict.name() << " is zero" << nl << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::snowInjectionSource::locate
(
    const bool fromFocus,
    const scalar u1,
    const scalar u2,
    const scalar u3,
    point& position,
    label& celli,
    label& tetFacei,
    label& tetPti
) const
{
    bool inFocus = false;
    celli = -1;
    tetFacei = -1;
    tetPti = -1;

    if (type_ == areaType::rectangle)
    {
        if (fromFocus)
        {
            position = focusOrigin_ + u1*focusEdge1_ + u2*focusEdge2_;
        }
        else
        {
            position = origin_ + u1*edge1_ + u2*edge2_;
        }
        if (focusActive_)
        {
            scalar s, t;
            rectangleCoordinates
            (
                focusOrigin_, focusEdge1_, focusEdge2_, position, s, t
            );
            inFocus = s >= 0 && s <= 1 && t >= 0 && t <= 1;
        }

        // Local search only (octree): the processor holding the point
        // finds it (snowInjection checks that exactly one did)
        mesh_.findCellFacePt(position, celli, tetFacei, tetPti);
        if (celli < 0 || tetFacei < 0 || tetPti < 0)
        {
            celli = -1;
            tetFacei = -1;
            tetPti = -1;
        }
    }
    else
    {
        const label trii =
            fromFocus
          ? pickTriangle
            (
                u1*focusProcCumulative_.last(), focusProcCumulative_,
                focusCumulative_, focusTris_
            )
          : pickTriangle
            (
                u1*procCumulative_.last(), procCumulative_,
                triCumulative_, labelList()
            );

        if (trii >= 0)
        {
            const polyPatch& patch = mesh_.boundaryMesh()[patchId_];
            const pointField& points = mesh_.points();
            const face& tf = triFaces_[trii];

            // Uniform point in the triangle (a, b, c): sqrt trick
            const scalar r = std::sqrt(u2);
            const point pf =
                (1 - r)*points[tf[0]]
              + r*(1 - u3)*points[tf[1]]
              + r*u3*points[tf[2]];

            celli = patch.faceCells()[triToFace_[trii]];
            const point& pc = mesh_.cellCentres()[celli];
            position = pf + 1e-3*(pc - pf);
            mesh_.findTetFacePt(celli, position, tetFacei, tetPti);
            if (tetFacei < 0 || tetPti < 0)
            {
                // A warped cell: fall back to the cell centre
                position = pc;
                mesh_.findTetFacePt(celli, position, tetFacei, tetPti);
            }
            inFocus = focusActive_ && triInFocus_[trii];
        }
    }

    if (celli < 0)
    {
        position = pTraits<vector>::max;
    }
    return inFocus;
}


void Foam::snowInjectionSource::updateMesh()
{
    if (type_ == areaType::patch)
    {
        setPatchGeometry();
    }
}


// ************************************************************************* //
