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
    Foam::SnowInjection

Group
    grpLagrangianIntermediateInjectionSubModels

Description
    Snow injected at uniformly random positions over an area (a rectangle,
    e.g. a plane ahead of the car spanning its frontal area, or a patch)
    with a given mass flux per area, with optional unbiased importance
    sampling in grain size and in position.

    - Positions: uniform over the area, a rectangle or a patch's faces
      (snowInjectionSource, which also finds the cell).
    - Mass: massFlux [kg/m2/s] over the area A, or concentration [kg/m3]
      times |U0 . n| (rectangle, fixed velocity), from SOI for duration
      seconds: mass flow rate mdot = massFlux A.  parcelsPerSecond parcels
      a second (floor(parcelsPerSecond t) parcels by time t after SOI);
      the mass injected in a step, mdot dt, is shared by the step's parcels
      in proportion to their weights.  Nominal parcel mass
      m0 = mdot/parcelsPerSecond (nominalParcelMass()).  After every step
      the largest parcel the model can have made (the step's mass per
      parcel times the largest weight) goes to the deposit, which bounds
      its estimates with it (w_M, docs/physics.md).
    - Grain size from a MASS distribution, with optional importance
      sampling in size and in position (snowImportanceSampling over the
      core's snowPhysics/snowSampling.hpp).
    - The parcel mass is m0 times the product of the weights (nParticle set
      accordingly): the injected mass flux per area and per size are those
      of the plain model in expectation, and the mean weight is 1.  Every
      parcel is injected whatever its nParticle (no minParticlesPerParcel).

    Random numbers: the model has its own generator, seeded from
    \c seed, the model name and the time index at the start of the run (so
    two injectors or a restarted run do not repeat a stream).  It is the
    same on every processor and every processor draws every parcel's five
    numbers (focus choice, three for the position, size); the processor
    whose mesh holds the position injects it.  The injected parcels are
    therefore the same for any decomposition.  A position outside the mesh
    (or found twice) is a FatalError naming the entries.
    The cloud's own generator (rndGen(), used by the dispersion and other
    stochastic models) is seeded by OpenFOAM from the processor number
    only, so every run repeats it.  With \c reseedCloudRandom true it is
    reset at construction from \c seed, the processor number and the start
    time index: repeated runs with different seeds are then independent
    also in the turbulent dispersion.  (If several injectors reseed, the
    last one constructed wins.)

    Transient clouds only.  Every entry is checked: an unknown, missing or
    out-of-range entry is a FatalIOError naming it and the valid range.

    Statistical background and tests: docs/physics.md ("Snow injection with
    importance sampling"), tests/unit/snowPhysics/samplingTests.cpp,
    tests/cases/snowInjection.

Usage
    In constant/<cloud>Properties, subModels/injectionModels:
    \verbatim
    thirdParty
    {
        type            snowInjection;
        SOI             0;              // start of injection [s]
        duration        1;              // [s], > 0
        parcelsPerSecond 20000;         // > 0
        seed            1;              // optional, integer >= 0 (default 1)
        reseedCloudRandom true;         // optional (default false)
        injectorID      0;              // optional (OpenFOAM's)

        massFlux        0.05;           // [kg/m2/s] > 0, or
        // concentration 2e-3;          // [kg/m3] > 0: massFlux = c |U0.n|

        velocityType    fixed;          // fixed (U0) or flow (the carrier
        U0              (25 0 0);       // velocity in the parcel's cell)

        area            rectangle;      // rectangle or patch
        rectangle
        {
            origin      (-0.5 0 0.05);  // a corner [m]
            edge1       (0 0.3 0);      // the two edges from it [m]
            edge2       (0 0 0.4);
        }
        // area         patch;
        // patch        inlet;

        positionImportance              // optional
        {
            fraction    0.5;            // [0, 1): share drawn in the focus
            origin      (-0.5 0.1 0.2); // rectangle: a sub-rectangle in the
            edge1       (0 0.05 0);     // plane of and inside the area
            edge2       (0 0 0.05);
            // min      (-1 0.1 0.2);   // patch: the faces whose centres
            // max      (1 0.2 0.3);    // lie in the box [min, max]
        }

        sizeDistribution                // OpenFOAM syntax (mass basis)
        {
            type        RosinRammler;   // RosinRammler, uniform, fixedValue
            RosinRammlerDistribution
            {
                minValue    20e-6;      // [m]
                maxValue    1e-3;
                d           250e-6;
                n           1.3;
            }
            // uniformDistribution    { minValue ..; maxValue ..; }
            // fixedValueDistribution { value ..; }
        }

        sizeImportance                  // optional
        {
            type        powerLaw;       // w = (d/dRef)^beta, or table
            dRef        250e-6;         // [m] > 0
            beta        2;
            // table    ((50e-6 1) (200e-6 4) (1e-3 8)); // (d [m] w [-])
            defensiveFraction 0.1;      // optional, [0, 1] (default 0.1)
            nBins       1000;           // optional, [2, 1e7] (default 1000)
        }
    }
    \endverbatim
    The rectangle must lie inside the fluid, not on a boundary (keep it a
    little off the inlet).  Load with \c libs ("libsnowInteraction.so");
    in controlDict.

SourceFiles
    SnowInjection.C

\*---------------------------------------------------------------------------*/

#ifndef SnowInjection_H
#define SnowInjection_H

#include "InjectionModel.H"
#include "Random.H"

#include "snowInjectionSource.H"
#include "snowImportanceSampling.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class SnowInjection Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class SnowInjection
:
    public InjectionModel<CloudType>
{
public:

    // Public Data Types

        //- How the injection velocity is set
        enum class velocityType { fixed, flow };


private:

    // Private Data

        // Timing and mass

            //- Injection duration [s]
            scalar duration_;

            //- Parcels per second [1/s]
            scalar parcelsPerSecond_;

            //- Mass flux per area [kg/m2/s]
            scalar massFlux_;

            //- Mass flow rate, massFlux_ times the area [kg/s]
            scalar massFlowRate_;

            //- Reference density of the volume bookkeeping of the base
            //  class (constantProperties rho0) [kg/m3]
            scalar rho0_;


        // Velocity

            //- fixed or flow
            velocityType velocityType_;

            //- Injection velocity (velocityType fixed) [m/s]
            vector U0_;


        // Where and how

            //- The injection area and its focus
            snowInjectionSource source_;

            //- The size distribution and the importance weights
            snowImportanceSampling sampling_;


        // Random numbers

            //- User seed
            label seed_;

            //- The model's own generator (the same on every processor)
            Random rnd_;


        // The parcel being injected (set by setPositionAndCell)

            //- Diameter [m]
            scalar currentD_;

            //- Weight (position x size) [-]
            scalar currentWeight_;

            //- Parcels drawn in the current step (every processor)
            label nDrawn_;

            //- Largest parcel mass [kg] this model can have made in any
            //  step so far: the step's mass per parcel times the largest
            //  weight (this processor; reduced in postInjectCheck)
            scalar maxParcelMass_;


    // Private Member Functions

        //- The dictionary for the base class: the user's, checked for
        //  unknown and for OpenFOAM entries that have no meaning here
        //  (massTotal, parcelBasisType, ...), plus the massTotal and
        //  parcelBasisType the base class reads (set properly later)
        static dictionary baseDict(const dictionary& dict);

        //- Read the mass flux (massFlux or concentration)
        void readMassFlux();


public:

    //- Runtime type information
    TypeName("snowInjection");


    // Constructors

        //- Construct from dictionary
        SnowInjection
        (
            const dictionary& dict,
            CloudType& owner,
            const word& modelName
        );

        //- Construct copy
        SnowInjection(const SnowInjection<CloudType>& im);

        //- Construct and return a clone
        virtual autoPtr<InjectionModel<CloudType>> clone() const override
        {
            return autoPtr<InjectionModel<CloudType>>
            (
                new SnowInjection<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~SnowInjection() = default;


    // Member Functions

        // Access

            //- Area of the injection surface [m2]
            scalar area() const
            {
                return source_.area();
            }

            //- Mass flow rate [kg/s]
            scalar massFlowRate() const
            {
                return massFlowRate_;
            }

            //- Nominal (mean) parcel mass m0 = massFlowRate/parcelsPerSecond
            //  [kg]
            scalar nominalParcelMass() const
            {
                return massFlowRate_/parcelsPerSecond_;
            }


        // Mapping

            //- Rebuild the patch triangles after a mesh change
            virtual void updateMesh() override;


        // Global information

            //- Return the end-of-injection time
            virtual scalar timeEnd() const override;

            //- Number of parcels to introduce relative to SOI
            virtual label parcelsToInject
            (
                const scalar time0,
                const scalar time1
            ) override;

            //- Volume of parcels to introduce relative to SOI (the mass
            //  over rho0; the base class uses it as a fraction of the
            //  total)
            virtual scalar volumeToInject
            (
                const scalar time0,
                const scalar time1
            ) override;


        // Injection geometry

            //- Draw the next parcel (every processor): position, owner
            //  cell (-1 unless this processor holds it), size and weight
            virtual void setPositionAndCell
            (
                const label parcelI,
                const label nParcels,
                const scalar time,
                vector& position,
                label& cellOwner,
                label& tetFacei,
                label& tetPti
            ) override;

            //- Set the parcel's diameter and velocity
            virtual void setProperties
            (
                const label parcelI,
                const label nParcels,
                const scalar time,
                typename CloudType::parcelType& parcel
            ) override;

            //- The model does not set every parcel property
            virtual bool fullyDescribed() const override;

            //- Every parcel is injected
            virtual bool validInjection(const label parcelI) override;


protected:

    // Protected Member Functions

        //- nParticle from the step's mass and the parcel's weight
        virtual scalar setNumberOfParticles
        (
            const label parcels,
            const scalar volumeFraction,
            const scalar diameter,
            const scalar rho
        ) override;

        //- Check that every drawn parcel was injected by exactly one
        //  processor, then the base class's bookkeeping
        virtual void postInjectCheck
        (
            const label parcelsAdded,
            const scalar massAdded
        ) override;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "SnowInjection.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
