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
    Foam::SnowMassBalance

Group
    grpLagrangianIntermediateFunctionObjects

Description
    The snow mass balance of a cloud with the snowInteraction model,
    checked every step:
    \verbatim
        injected + initial + extrapolated
      = airborne + deposited + escaped + melted
    \endverbatim
    with injected the mass of the cloud's injectors, initial the mass of the
    parcels present at the start of the run that no injector accounts for
    (parcels mapped from another case, or read from a restart of another
    case), extrapolated the mass a multi-shot run books beyond the tracked
    parcels (SnowMultiShot), deposited the stuck minus the removed
    (resuspended) mass, escaped the mass that left through escape
    patches and melted the melt water of heated walls (Twall >= 273.15 K).
    With weight windows (a snowWeightWindows cloud function) the net mass
    their splits and roulette added (rouletted-away parcels negative,
    survivors' and copies' gains positive) is a further term on the left,
    "windows", written as the last column massWindows.  The relative error
    |lhs - rhs|/lhs is printed every step and written to
    postProcessing/lagrangian/<cloud>/snowMassBalance/<time>/
    snowMassBalance.dat; a warning is given above massBalanceTolerance.

    A cloud function object that the snowInteraction model adds to the
    cloud's list (it is not selected in cloudFunctions): the cloud calls it
    at the start (preEvolve) and the end (postEvolve) of every step, in
    every solver.

Usage
    In snowInteractionCoeffs:
    \verbatim
        massBalanceTolerance 1e-8;   // optional, [0, 1], default 1e-8
    \endverbatim

SourceFiles
    SnowMassBalance.C

\*---------------------------------------------------------------------------*/

#ifndef SnowMassBalance_H
#define SnowMassBalance_H

#include "CloudFunctionObject.H"
#include "snowDeposits.H"
#include "OFstream.H"
#include "snowFoamVersion.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class SnowMassBalance Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class SnowMassBalance
:
    public CloudFunctionObject<CloudType>
{
public:

    //- The terms of the balance [kg], global
    struct terms
    {
        scalar injected = 0;
        scalar initial = 0;
        scalar extrapolated = 0;
        scalar windows = 0;
        scalar airborne = 0;
        scalar deposited = 0;
        scalar escaped = 0;
        scalar melted = 0;

        //- Relative error |injected + initial + extrapolated + windows
        //  - accounted|/(injected + initial + extrapolated + windows)
        scalar error() const;
    };


private:

    // Private Data

        //- The deposit of the cloud (its counters)
        const snowDeposits& deposits_;

        //- Relative error above which a warning is given
        scalar tolerance_;

        //- The first step of the run has started
        bool started_;

        //- Mass present at the start that no injector accounts for [kg]
        scalar massInitial_;

        //- Relative error of the last step
        scalar error_;

        //- Output file (master)
        autoPtr<OFstream> filePtr_;


    // Private Member Functions

        //- The net mass the cloud's mass sources (snowMassSource: the
        //  weight windows, SnowWeightWindows) added [kg], global; 0
        //  without
        scalar windowsMass();

        //- The terms now (initial: massInitial_)
        terms evaluate();


protected:

    // Protected Member Functions

        //- Store the initial mass as a model property (write times)
        virtual void write() override;

        //- Write the sub-model's settings (the base's; not hidden)
        virtual void write(Ostream& os) const override
        {
            CloudSubModelBase<CloudType>::write(os);
        }


public:

    //- Runtime type information
    TypeName("snowMassBalance");


    // Constructors

        //- Construct from the coefficients of the snowInteraction model
        //- Construct from the snowInteraction coefficients, the cloud and
        //  its deposit
        SnowMassBalance
        (
            const dictionary& coeffs,
            CloudType& owner,
            const snowDeposits& deposits
        );

        //- Construct copy
        SnowMassBalance(const SnowMassBalance<CloudType>& smb);

        //- Construct and return a clone
        virtual autoPtr<CloudFunctionObject<CloudType>> clone() const
            override
        {
            return autoPtr<CloudFunctionObject<CloudType>>
            (
                new SnowMassBalance<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~SnowMassBalance() = default;


    // Member Functions

        //- Relative error of the last step
        scalar error() const
        {
            return error_;
        }

        //- Pre-evolve hook: at the first step of a run, the mass present
        virtual void preEvolve(SNOWFOAM_CFO_EVOLVE_ARGS) override;

        //- Post-evolve hook: the balance of the step
        virtual void postEvolve(SNOWFOAM_CFO_EVOLVE_ARGS) override;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "SnowMassBalance.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
