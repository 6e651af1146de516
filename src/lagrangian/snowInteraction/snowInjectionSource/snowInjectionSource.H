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

Class
    Foam::snowInjectionSource

Group
    grpLagrangianIntermediateInjectionSubModels

Description
    The area over which snowInjection draws its parcels: a rectangle or a
    patch, with an optional focus sub-area (the position importance).  It
    maps uniform random numbers to a point, uniform over the area or over
    the focus, and finds the cell that holds it.

    - Rectangle (origin, edge1, edge2): p = origin + u1 edge1 + u2 edge2;
      the focus is a sub-rectangle in its plane and inside it.  The cell is
      found by a local search, so only the processor holding the point
      finds it.
    - Patch: the local faces are triangulated; a triangle is chosen with
      probability proportional to its area from the per-processor
      cumulative areas (the same on every processor), the point uniform in
      it (moved 1e-3 of the way to the cell centre).  The focus is the set
      of faces whose centres lie in a box (min, max).

    Reads the entries area, rectangle, patch and the geometry of
    positionImportance (origin, edge1, edge2 or min, max); the fraction is
    read by snowImportanceSampling.  Every entry is checked (FatalIOError
    naming it and the valid choices).

SourceFiles
    snowInjectionSource.C

\*---------------------------------------------------------------------------*/

#ifndef snowInjectionSource_H
#define snowInjectionSource_H

#include "polyMesh.H"
#include "faceList.H"
#include "boolList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class snowInjectionSource Declaration
\*---------------------------------------------------------------------------*/

class snowInjectionSource
{
public:

    // Public Data Types

        //- Where the parcels enter
        enum class areaType { rectangle, patch };


private:

    // Private Data

        //- The mesh
        const polyMesh& mesh_;

        //- rectangle or patch
        areaType type_;

        //- Total area [m2]
        scalar area_;


        // Rectangle

            //- A corner and the two edges from it [m]
            point origin_;
            vector edge1_;
            vector edge2_;


        // Patch

            //- Name and index
            word patchName_;
            label patchId_;

            //- Triangles of the local faces (mesh point labels)
            faceList triFaces_;

            //- Local patch face of each triangle
            labelList triToFace_;

            //- Cumulative triangle areas, size nTri + 1 [m2]
            scalarList triCumulative_;

            //- Cumulative area per processor, size nProcs + 1 [m2]
            scalarList procCumulative_;


        // Focus (position importance)

            //- A focus is defined
            bool focusActive_;

            //- Rectangle focus: a corner and the two edges [m]
            point focusOrigin_;
            vector focusEdge1_;
            vector focusEdge2_;

            //- Patch focus: the box holding the focus faces' centres [m]
            point focusMin_;
            point focusMax_;

            //- Focus area [m2]
            scalar focusArea_;

            //- Patch focus: local triangles in the focus
            labelList focusTris_;

            //- Patch focus: cumulative areas of focusTris_, size n + 1 [m2]
            scalarList focusCumulative_;

            //- Patch focus: cumulative focus area per processor [m2]
            scalarList focusProcCumulative_;

            //- Patch: triangle in the focus
            boolList triInFocus_;


    // Private Member Functions

        //- Read the rectangle (origin, edge1, edge2) of a dictionary;
        //  FatalIOError if an edge is zero or the edges are parallel
        static void readRectangle
        (
            const dictionary& dict,
            point& origin,
            vector& edge1,
            vector& edge2
        );

        //- Local coordinates (s, t) of p in the rectangle (o, e1, e2):
        //  p = o + s e1 + t e2 + normal part
        static void rectangleCoordinates
        (
            const point& o,
            const vector& e1,
            const vector& e2,
            const point& p,
            scalar& s,
            scalar& t
        );

        //- Read the focus geometry of positionImportance and check it
        void readFocus(const dictionary& pi, const word& aType);

        //- Patch: triangulate the local faces, cumulative areas, focus
        void setPatchGeometry();

        //- Pick the triangle holding the fraction x of the area of a
        //  per-processor cumulative list (procCum) and a local one (cum,
        //  over the triangles tris, or all triangles if tris is empty);
        //  -1 if another processor holds it
        label pickTriangle
        (
            const scalar x,
            const scalarList& procCum,
            const scalarList& cum,
            const labelList& tris
        ) const;


public:

    // Constructors

        //- Construct from the injection model's coefficients
        snowInjectionSource(const dictionary& dict, const polyMesh& mesh);


    // Member Functions

        // Access

            //- rectangle or patch
            areaType type() const
            {
                return type_;
            }

            //- The patch name (empty for a rectangle)
            const word& patchName() const
            {
                return patchName_;
            }

            //- Total area [m2] (all processors)
            scalar area() const
            {
                return area_;
            }

            //- A focus is defined
            bool focusActive() const
            {
                return focusActive_;
            }

            //- Focus area [m2] (all processors)
            scalar focusArea() const
            {
                return focusArea_;
            }

            //- Unit normal of the rectangle
            vector rectangleNormal() const
            {
                return (edge1_ ^ edge2_)/mag(edge1_ ^ edge2_);
            }


        // Evaluation

            //- The point for the uniform numbers u1, u2, u3 in [0, 1),
            //  uniform over the focus (fromFocus) or the whole area, with
            //  its cell, tet face and tet point.  Unless this processor
            //  holds it: cell, tet face and tet point -1 and the position
            //  pTraits<vector>::max.  Returns true if the point lies in the
            //  focus (false without a focus).
            bool locate
            (
                const bool fromFocus,
                const scalar u1,
                const scalar u2,
                const scalar u3,
                point& position,
                label& celli,
                label& tetFacei,
                label& tetPti
            ) const;

            //- Rebuild the patch triangles and areas after a mesh change
            void updateMesh();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
