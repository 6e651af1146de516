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
    Foam::SnowMultiShot

Group
    grpLagrangianIntermediateFunctionObjects

Description
    Minutes of driving from seconds of tracking ("multi-shot", as ice-
    accretion codes do): the run is a sequence of tracking windows of
    \c window seconds, each standing for a shot of \c shot seconds of
    driving.  Within a window the deposition is taken as quasi-steady: every
    deposit is booked F = shot/window times (its variance F^2 times; the
    extra (F - 1) dm is the "extrapolated" term of the mass balance), and
    the wall state (the snow-on-snow coverage) is frozen at its value at the
    start of the window.  Between windows the wall state is updated: the
    coverage is recomputed from the deposit of the shots so far.  The
    aerodynamic removal (SnowResuspension, if active) is a fast process and
    acts at its interval throughout, on the extrapolated deposit: a grain
    the flow can lift does not stay for a shot.  Before the first
    window a spin-up of \c spinUp seconds lets the snow reach the car; its
    deposits are booked once (F = 1).  Driving time is
        t_d = t                          for t <= spinUp
        t_d = spinUp + F (t - spinUp)    after
    and is the time of the sensor series (column drivingTime_s) and of
    their deposition rates.  Resuspended snow (typeId -2) is physical mass
    already and is never extrapolated again.

    Assumptions (docs/physics.md, "Multi-shot exposure"): the flow is
    steady (or periodic with a period that divides the window), the snow
    flux is steady, and the wall state changes little within a shot;
    halving the shot length must change the result by less than its error
    bar (the tutorial shows it).

    A cloud function object that the snowInteraction model adds to the
    cloud's list when \c multiShot is given (not selected in
    cloudFunctions).

Usage
    In snowInteractionCoeffs:
    \verbatim
        multiShot
        {
            window      0.05;    // tracking time of a shot [s], > 0
            shot        60;      // driving time it stands for [s], >= window
            spinUp      0.1;     // tracking time before the first shot [s]
        }
    \endverbatim
    window and spinUp must be multiples of the time step (adjustTimeStep
    off); the exposure is spinUp + F (endTime - spinUp) of driving.

SourceFiles
    SnowMultiShot.C

\*---------------------------------------------------------------------------*/

#ifndef SnowMultiShot_H
#define SnowMultiShot_H

#include "CloudFunctionObject.H"
#include "snowDeposits.H"
#include "snowFoamVersion.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class snowDeposits;

/*---------------------------------------------------------------------------*\
                        Class SnowMultiShot Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class SnowMultiShot
:
    public CloudFunctionObject<CloudType>
{
public:

    //- The shot settings, read once
    struct settings
    {
        scalar window = 0;      //!< tracking time of a shot [s]
        scalar shot = 0;        //!< driving time of a shot [s]
        scalar spinUp = 0;      //!< tracking time before the first [s]
        label windowSteps = 0;  //!< time steps of a window
        label spinUpSteps = 0;  //!< time steps of the spin-up
    };


private:

    // Private Data

        //- The settings
        settings settings_;

        //- The deposit of the cloud (its wall state)
        snowDeposits& deposits_;


public:

    //- Runtime type information
    TypeName("snowMultiShot");


    // Static Functions

        //- True if the coefficients have a multiShot dictionary
        static bool enabled(const dictionary& coeffs);

        //- Read and check the multiShot dictionary of the coefficients
        //  against the run's time step
        static settings read(const dictionary& coeffs, const Time& time);

        //- True if the step of time index timeIndex starts a window
        static bool startsWindow(const settings& s, const label timeIndex);


    // Constructors

        //- Construct from the coefficients of the snowInteraction model
        //- Construct from the snowInteraction coefficients, the cloud and
        //  its deposit
        SnowMultiShot
        (
            const dictionary& coeffs,
            CloudType& owner,
            snowDeposits& deposits
        );

        //- Construct copy
        SnowMultiShot(const SnowMultiShot<CloudType>& sms);

        //- Construct and return a clone
        virtual autoPtr<CloudFunctionObject<CloudType>> clone() const
            override
        {
            return autoPtr<CloudFunctionObject<CloudType>>
            (
                new SnowMultiShot<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~SnowMultiShot() = default;


    // Member Functions

        //- Pre-evolve hook: at the start of a window, update the wall state
        virtual void preEvolve(SNOWFOAM_CFO_EVOLVE_ARGS) override;

        //- Post-evolve hook: nothing to write
        virtual void postEvolve(SNOWFOAM_CFO_EVOLVE_ARGS) override
        {}
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "SnowMultiShot.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
