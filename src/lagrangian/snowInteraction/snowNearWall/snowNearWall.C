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

#include "snowNearWall.H"
#include "patchDataWave.H"
#include "wallPointData.H"
#include "wallPolyPatch.H"
#include "turbulenceModel.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::snowNearWall::snowNearWall(const fvMesh& mesh, const word& who)
:
    mesh_(mesh),
    wallPatches_(),
    y_(mesh.nCells(), GREAT),
    n_(mesh.nCells(), Zero),
    uTau_(mesh.nCells(), Zero),
    uTauWall_(mesh.boundaryMesh().size()),
    waveDone_(false)
{
    const polyBoundaryMesh& pbm = mesh.boundaryMesh();
    forAll(pbm, patchi)
    {
        uTauWall_.set(patchi, new scalarField(pbm[patchi].size(), Zero));
        if (isA<wallPolyPatch>(pbm[patchi]))
        {
            wallPatches_.insert(patchi);
        }
    }

    if (returnReduce(wallPatches_.size(), maxOp<label>()) == 0)
    {
        FatalErrorInFunction
            << who << " needs a wall patch (a patch of type wall) to measure"
            << " the distance of the parcels to the wall; the mesh "
            << mesh.time().path() << " has none: patches "
            << pbm.names() << exit(FatalError);
    }

    // Normals of the wall faces, into the fluid
    List<vectorField> wallNormals(pbm.size());
    UPtrList<vectorField> patchData(pbm.size());
    forAll(pbm, patchi)
    {
        if (wallPatches_.found(patchi))
        {
            wallNormals[patchi] = -pbm[patchi].faceNormals();
        }
        else
        {
            wallNormals[patchi].setSize(pbm[patchi].size(), Zero);
        }
        patchData.set(patchi, &wallNormals[patchi]);
    }

    patchDataWave<wallPointData<vector>> wave
    (
        mesh, wallPatches_, patchData, true
    );

    y_ = wave.distance();
    n_ = wave.cellData();
    forAll(n_, celli)
    {
        const scalar m = mag(n_[celli]);
        n_[celli] = m > VSMALL ? n_[celli]/m : vector(Zero);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::snowNearWall::updateFrictionVelocity(const turbulenceModel& turb)
{
    const volVectorField& U = turb.U();
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();

    List<scalarField> wallValues(pbm.size());
    UPtrList<scalarField> patchData(pbm.size());

    // The wall values; the mesh wave only if one of them changed (a frozen
    // flow needs it once)
    bool changed = !waveDone_;
    forAll(pbm, patchi)
    {
        scalarField& ut = uTauWall_[patchi];
        if (wallPatches_.found(patchi))
        {
            const vectorField nf(pbm[patchi].faceNormals());
            const vectorField snGradU(U.boundaryField()[patchi].snGrad());
            const vectorField tangential(snGradU - nf*(nf & snGradU));
            const scalarField nuEffw(turb.nuEff(patchi));
            const scalarField utNew(sqrt(nuEffw*mag(tangential)));
            changed = changed || utNew != ut;
            ut = utNew;
        }
        wallValues[patchi] = ut;
        patchData.set(patchi, &wallValues[patchi]);
    }

    if (!returnReduce(changed, orOp<bool>()))
    {
        return;
    }

    patchDataWave<wallPointData<scalar>> wave
    (
        mesh_, wallPatches_, patchData, false
    );

    uTau_ = wave.cellData();
    waveDone_ = true;
}


Foam::scalar Foam::snowNearWall::meanWallFrictionVelocity() const
{
    scalar sumA = 0, sumU = 0;
    for (const label patchi : wallPatches_)
    {
        const scalarField& magSf = mesh_.boundary()[patchi].magSf();
        sumA += sum(magSf);
        sumU += sum(magSf*uTauWall_[patchi]);
    }
    reduce(sumA, sumOp<scalar>());
    reduce(sumU, sumOp<scalar>());
    return sumA > VSMALL ? sumU/sumA : 0;
}


// ************************************************************************* //
