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
    Foam::snowNearWall

Description
    Wall geometry and friction velocity for near-wall particle models: for
    every cell the distance y and the unit normal n (pointing into the
    fluid) of the nearest wall face, from the mesh wave of meshTools
    (patchDataWave, as wallDist's meshWave method, with the exact
    near-wall correction), and the local friction velocity of that face,
        u_tau = sqrt(|tau_w|/rho),  tau_w/rho = nuEff_w (dU/dn)_tangential,
    from the turbulence model's effective viscosity on the wall and the
    velocity's wall-normal gradient.  On a wall-function mesh nut_w is the
    wall function's, so u_tau is the wall function's friction velocity; on
    a wall-resolved mesh nut_w = 0 and u_tau is the resolved one.

    The distance of a point p in cell c is y_c + n_c.(p - C_c) (exact for a
    plane wall, first order otherwise), so a parcel's y+ is resolved inside
    the first cell of a wall-function mesh.

    Walls are the patches of type wall.  None: FatalError naming the model
    that needs them.

SourceFiles
    snowNearWall.C

\*---------------------------------------------------------------------------*/

#ifndef snowNearWall_H
#define snowNearWall_H

#include "fvMesh.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "HashSet.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class turbulenceModel;

/*---------------------------------------------------------------------------*\
                         Class snowNearWall Declaration
\*---------------------------------------------------------------------------*/

class snowNearWall
{
    // Private Data

        const fvMesh& mesh_;

        //- The wall patches
        labelHashSet wallPatches_;

        //- Distance of the cell centre to the nearest wall face [m]
        scalarField y_;

        //- Unit normal of the nearest wall face, into the fluid
        vectorField n_;

        //- Friction velocity of the nearest wall face [m/s]
        scalarField uTau_;

        //- Friction velocity on the wall faces, per patch [m/s]
        FieldField<Field, scalar> uTauWall_;

        //- uTau_ has been set by a mesh wave
        bool waveDone_;


public:

    // Constructors

        //- Construct for mesh; who names the model that needs the walls
        //  (in the error message)
        snowNearWall(const fvMesh& mesh, const word& who);


    // Member Functions

        //- Update the friction velocity from the turbulence model (the
        //  mesh wave to the cells only when a wall value changed)
        void updateFrictionVelocity(const turbulenceModel& turb);

        //- Distance of point p in cell celli to the nearest wall [m] (>= 0)
        inline scalar distance(const point& p, const label celli) const
        {
            return max
            (
                scalar(0),
                y_[celli] + (n_[celli] & (p - mesh_.C()[celli]))
            );
        }

        //- Wall normal (into the fluid) of cell celli
        const vector& normal(const label celli) const
        {
            return n_[celli];
        }

        //- Cell-centre wall distances
        const scalarField& y() const
        {
            return y_;
        }

        //- Friction velocity of cell celli [m/s]
        scalar uTau(const label celli) const
        {
            return uTau_[celli];
        }

        //- Area-weighted mean friction velocity over the walls [m/s]
        scalar meanWallFrictionVelocity() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
