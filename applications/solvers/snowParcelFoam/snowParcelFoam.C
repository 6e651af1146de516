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

Application
    snowParcelFoam

Group
    grpLagrangianSolvers

Description
    Transient tracking of snow (ice-grain) parcels through a frozen,
    pre-computed incompressible aerodynamic field (a simpleFoam solution:
    U, k, omega or epsilon, nut), with the snow wall-interaction model
    deciding at each wall impact whether the grain sticks or rebounds.

    Writes, besides the lagrangian fields:
    - the deposit fields <cloud>:snow* at write times (paraFoam; see
      snowDeposits);
    - VTK deposition maps VTK/snowDeposit_<time>.vtk of the snow walls,
      with the sensor regions marked (ParaView);
    - time series of the named sensor regions of system/snowSensorsDict in
      postProcessing/snowSensors/<startTime>/<sensor>.dat, and a summary;
    - the per-patch totals and mass balance of the wall model in
      postProcessing/lagrangian/<cloud>/patchInteractionModel/.

    Runs in parallel (decomposePar; mpirun -np N snowParcelFoam -parallel).

Usage
    \b snowParcelFoam [-cloud name] [-noVTK]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "singlePhaseTransportModel.H"
#include "turbulentTransportModel.H"
#include "basicKinematicCloud.H"
#include "SnowInteraction.H"
#include "snowSensors.H"
#include "snowDepositVTK.H"
#include "SnowMultiShot.H"
#include "flowSnapshots.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Tracks snow parcels through a frozen incompressible flow field and"
        " accumulates their deposits on walls and sensor regions"
    );
    argList::addOption
    (
        "cloud",
        "name",
        "Alternative cloud name (default: kinematicCloud)"
    );
    argList::addBoolOption("noVTK", "Do not write the VTK deposition maps");

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createFields.H"

    const bool writeVTK = !args.found("noVTK");

    // The snow walls for the VTK maps: patches with deposits and sensors
    // (and the melt water and heat flux if a wall is heated)
    wordList vtkNames
    ({
        "snowMass", "snowMassPerArea", "snowImpacts", "snowStuck",
        "snowMeanImpactSpeed", "snowRemoved"
    });
    if (deposits.setup().melting)
    {
        vtkNames.append("snowMelted");
        vtkNames.append("snowMeltHeatFlux");
    }

    // * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.loop())
    {
        Info<< "Time = " << runTime.timeName() << nl << endl;

        // Transient flow: the step (t - dt, t] tracks through the flow at
        // its mid-time (midpoint rule)
        if (flowSnapshotsPtr.valid())
        {
            flowSnapshotsPtr->update
            (
                runTime.value() - 0.5*runTime.deltaTValue()
            );
        }

        kinematicCloud.evolve();

        // ... and the fields of time t (written, seen by function objects)
        // are the flow at t
        if (flowSnapshotsPtr.valid())
        {
            flowSnapshotsPtr->update(runTime.value(), false);
        }

        // The sensors' deposits with their uncertainty
        sensors.update();

        if (writeVTK && runTime.writeTime())
        {
            snowDepositVTK::write
            (
                deposits, snowPatches, vtkNames, sensors,
                runTime.globalPath()/"VTK"
               /("snowDeposit_" + runTime.timeName() + ".vtk")
            );
        }

        runTime.write();

        Info<< "ExecutionTime = " << runTime.elapsedCpuTime() << " s"
            << "  ClockTime = " << runTime.elapsedClockTime() << " s"
            << nl << endl;
    }

    sensors.writeSummary(Info);


    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
