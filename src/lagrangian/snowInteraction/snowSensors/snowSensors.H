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
    Foam::snowSensors

Group
    grpLagrangianIntermediatePatchInteractionSubModels

Description
    Named sensor regions of the vehicle surface (radar covers, cameras,
    lidar windows) and their deposit time series.

    A sensor is a set of wall faces: the faces of the listed patches,
    optionally restricted to those whose centres lie in a box, or to the
    faces of a faceZone (e.g. made with topoSet).  For each sensor a time
    series is written every step to
        postProcessing/snowSensors/<startTime>/<sensor>.dat
    with the (net) deposited mass [kg], mass per area [kg/m2], parcel
    impacts, parcels stuck, the deposition rate [kg/s], the mass removed
    by the flow [kg] (resuspension), and the statistical uncertainty of the
    mass: its standard error and a 95 % confidence interval from the
    parcel-level contributions (snowPhysics::statistics; docs/physics.md,
    "Statistical uncertainty of deposits").  A sensor on which no parcel
    stuck reports 0 and, as the upper end, the one-sided 95 % upper bound
    (3.0 parcels of w_M, the largest contribution one parcel can make:
    snowDeposits::largestContribution).  The last columns are w_M and a
    flag (1) where one unseen parcel of w_M would exceed 1.96 standard
    errors: the estimate rests on parcels not seen.  A summary
    table is printed at the end.  Values are reduced over processors.

    If a wall of the model is heated (Twall >= 273.15 K), the series also
    have the melt water [kg] with its standard error and 95 % interval, the
    heat the melting took [J] with its standard error, the mean heater
    power since time 0 [W] (heat per second of driving) with its standard
    error and 95 % interval, the mean heat flux [W/m2] (power per sensor
    area) and the power over the last step [W]; a second summary table
    gives the melt water and the heater power.  The power's uncertainty is
    that of the heat, from the parcel-level heat contributions
    (snowMeltHeatSqr), divided by the (exact) driving time.

Usage
    system/snowSensorsDict:
    \verbatim
    sensors
    {
        frontRadar
        {
            patches     (body);
            box         (-0.01 0.03 0.08) (0.03 0.13 0.20);   // optional
        }
        rearCamera
        {
            patches     (body);
            faceZone    rearCameraFaces;                      // optional
        }
    }
    \endverbatim

SourceFiles
    snowSensors.C

\*---------------------------------------------------------------------------*/

#ifndef snowSensors_H
#define snowSensors_H

#include "snowDeposits.H"
#include "OFstream.H"
#include "PtrList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class snowSensors Declaration
\*---------------------------------------------------------------------------*/

class snowSensors
{
public:

    //- Current values of one sensor (global)
    struct values
    {
        //- Deposit sums: stuck parcels, mass [kg], squared mass [kg2],
        //  largest parcel [kg]
        snowPhysics::statistics::DepositSums sums;

        //- Parcel impacts [-] and their mass [kg]
        scalar impacts = 0;
        scalar impactMass = 0;

        //- Mass removed by the flow [kg]
        scalar removed = 0;

        //- Deposition rate [kg/s] over the last step, per second of
        //  driving
        scalar rate = 0;

        //- Standard error, the 95 % interval [kg] and, for a sensor with
        //  no stuck parcel, the one-sided 95 % upper bound (as upper)
        scalar standardError = 0;
        scalar lower = 0;
        scalar upper = 0;

        //- The largest contribution one parcel can make w_M [kg], and the
        //  flag: one unseen parcel of w_M would exceed 1.96 SE
        scalar largest = 0;
        bool tailDominated = true;

        //- Melt sums (heated walls): parcels melted, melt water [kg],
        //  squared [kg2], largest [kg]; and the same for the heat [J]
        snowPhysics::statistics::DepositSums meltSums;
        snowPhysics::statistics::DepositSums heatSums;

        //- The melt water's and the heat's estimates (upper: the one-sided
        //  95 % upper bound where nothing melted)
        snowPhysics::statistics::Estimate melt;
        snowPhysics::statistics::Estimate heat;

        //- Heater power over the last step [W], per second of driving
        scalar powerStep = 0;

        //- Deposited mass [kg]
        scalar mass() const { return sums.sum_kg; }
    };


private:

    // Private Data

        //- The deposit the sensors sample
        const snowDeposits& deposits_;

        //- Sensor names
        wordList names_;

        //- Per sensor, per mesh patch: the selected patch-local faces
        List<List<labelList>> faces_;

        //- Per sensor: total area [m2] (global)
        scalarList area_;

        //- Per sensor: the current values
        List<values> current_;

        //- Time of the last update
        scalar lastTime_;

        //- Output files (master only)
        PtrList<OFstream> files_;


    // Private Member Functions

        //- Select the faces of one sensor
        void select(const label sensori, const dictionary& dict);

        //- Sum of quantity q over a sensor's faces (this processor)
        scalar sumOver
        (
            const label sensori,
            const snowDeposits::quantity q
        ) const;

        //- The current values of every sensor (rate 0), with the
        //  uncertainty: one call of snowDeposits::estimates for all
        //  sensors and kinds (deposit, melt water, heat), one reduction
        List<values> sample() const;


public:

    // Constructors

        //- Construct for the deposit, reading system/snowSensorsDict if
        //  present, starting from the deposit at the start time (read back
        //  on restart), so that the first deposition rate is not polluted
        explicit snowSensors(const snowDeposits& deposits);


    // Member Functions

        //- Number of sensors
        label size() const { return names_.size(); }

        //- Sensor names
        const wordList& names() const { return names_; }

        //- For the faces of mesh patch patchi: sensor index or -1
        labelList faceSensor(const label patchi) const;

        //- Update from the deposit and write a row of every time series
        void update();

        //- Print the summary table
        void writeSummary(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
