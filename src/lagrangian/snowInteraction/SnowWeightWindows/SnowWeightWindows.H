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
    Foam::SnowWeightWindows

Group
    grpLagrangianIntermediateFunctionObjects

Description
    Splitting and Russian roulette by importance regions (weight windows):
    more parcels where the answer is wanted (a sensor), fewer elsewhere,
    unbiased in expectation (docs/physics.md, "Weight windows").

    Each region is a box with an importance I > 0; a point in no box has
    the background importance 1, a point in several boxes the largest of
    theirs.  Every parcel carries a level L, the importance its weight
    belongs to: 1 (the background) for a parcel injected in the step or
    present at the start of the run.  At the end of every step, for every parcel at x with
    I = I(x) != L:
      - I > L (a more important region): split.  r = I/L, k = floor(r) + 1
        with probability r - floor(r), else floor(r); the parcel becomes k
        parcels of nParticle/r each, at the same state (position, cell,
        velocity, size, turbulence state), with new particle ids;
        E[k nParticle/r] = nParticle;
      - I < L (a less important region): roulette.  p = I/L; the parcel is
        kept with probability p at nParticle/p, else removed;
        E = p nParticle/p = nParticle;
    and the level becomes I.  A parcel's weight is thus always its
    injected weight times 1/L: the largest factor is 1/min(I) (background
    included; 1 if no region is below 1), which goes to the deposit
    (snowDeposits::noteWeightFactorBound) so that w_M, the largest
    contribution one parcel can make, covers a rouletted survivor.

    Where parcels are added and removed: in postEvolve, after the cloud's
    evolve (injection, tracking, wall interactions and processor transfers
    are done) and before the snowMassBalance of the wall model (the wall
    model adds its function objects after those of cloudFunctions, so the
    balance of the step sees the windows' step).  Not in postMove:
    postMove runs inside Cloud::move, which walks the parcel list and
    transfers parcels between processors; a parcel added there would be
    tracked again in the same sweep or lost in the transfer.  The copies
    and removals are collected during the walk over the cloud and applied
    after it.  Split copies stay on the rank of their parent.

    Parallel: the levels are kept per rank by particle id (origProc,
    origId); the levels of parcels that left a rank are exchanged once a
    step (gatherList/scatterList of the ids that left), so a parcel that
    changed processor keeps its level.  The levels are not written: after
    a restart the parcels in flight start again at level 1 (split where
    their region is more important: unbiased), and with regions below 1
    such a parcel can carry 1/min(I) times its weight at the restart.  The
    split and roulette draws come from a generator per rank (seed, rank,
    start time index): runs on different decompositions agree
    statistically, not parcel by parcel.

    Mass: a split changes the airborne mass by (k/r - 1) m, a roulette by
    (1/p - 1) m (kept) or -m (removed), m the parcel's physical mass
    nParticle x grain mass.  The gains and losses are booked (massGained,
    massRemoved; stored at write times for a restart) and the wall model's
    snowMassBalance adds their net to its left side:
        injected + initial + extrapolated + windows
      = airborne + deposited + escaped + melted.

    Statistics: the deposit's S^2 treats every parcel as independent.
    Copies of one split parcel are not: on deterministic tracks (no
    dispersion) all k copies land together and S^2 of the split part is
    up to k times too small.  With windows, use the interval from the
    scatter of independent runs (seeds) where the copies are not
    decorrelated by the turbulent dispersion (tests/cases/weightWindows).

Usage
    In constant/<cloud>Properties:
    \verbatim
    cloudFunctions
    {
        windows
        {
            type        snowWeightWindows;
            seed        1;          // optional, integer >= 0 (default 1)
            regions                 // optional: boxes with importances
            {
                rearCamera
                {
                    box         (1.0 0 0.05) (1.1 0.13 0.23);   // [m]
                    importance  8;  // > 0; < 1: roulette region
                }
            }
            // Without regions: every box sensor of system/snowSensorsDict
            // (and the bounding box of the faces of a faceZone or patch
            // sensor) grown by margin on every side, with importance
            margin      0.03;       // [m] >= 0 (default 0.03)
            importance  4;          // > 0 (default 4)
            sensors     (rearCamera rearWindow);    // optional: only these
        }
    }
    \endverbatim
    Prints a line per step (copies made, parcels rouletted and removed,
    net mass) and a summary at write times.

SourceFiles
    SnowWeightWindows.C

\*---------------------------------------------------------------------------*/

#ifndef SnowWeightWindows_H
#define SnowWeightWindows_H

#include "CloudFunctionObject.H"
#include "boundBox.H"
#include "Random.H"
#include "labelPairHashes.H"
#include "snowMassSource.H"
#include "snowFoamVersion.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class SnowWeightWindows Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class SnowWeightWindows
:
    public CloudFunctionObject<CloudType>,
    public snowMassSource
{
    // Private Data

        //- Region names
        wordList names_;

        //- Region boxes [m]
        List<boundBox> boxes_;

        //- Importance of each region, then (last) the background's, 1
        scalarList importance_;

        //- Seed of the random generator
        label seed_;

        //- The generator (split counts, roulette), per rank
        Random rnd_;

        //- Level of every parcel on this rank: the index into importance_
        //  of the importance its weight belongs to, by (origProc, origId)
        labelPairLookup levels_;

        //- Global totals since the start [kg]: mass added by splits and
        //  roulette survivors, mass taken by splits and removed parcels
        scalar massGained_;
        scalar massRemoved_;

        //- Global counts since the start: copies made, parcels rouletted
        //  (kept or removed), parcels removed
        scalar nCopies_;
        scalar nRouletted_;
        scalar nRemoved_;

        //- The first step of the run has started
        bool started_;


    // Private Member Functions

        //- Read the regions (or the sensors' boxes) of dict
        void readRegions(const dictionary& dict);

        //- Index into importance_ of the region of point x (the
        //  background's, importance_.size() - 1, outside every box)
        label regionOf(const point& x) const;

        //- The sensors of system/snowSensorsDict as boxes grown by margin
        void sensorBoxes
        (
            const dictionary& dict,
            const scalar margin,
            const scalar importance
        );


protected:

    // Protected Member Functions

        //- Store the totals as model properties and print them
        virtual void write() override;

        //- Write the sub-model's settings (the base's; not hidden)
        virtual void write(Ostream& os) const override
        {
            CloudSubModelBase<CloudType>::write(os);
        }


public:

    //- Runtime type information
    TypeName("snowWeightWindows");


    // Constructors

        //- Construct from dictionary
        SnowWeightWindows
        (
            const dictionary& dict,
            CloudType& owner,
            const word& modelName
        );

        //- Construct copy
        SnowWeightWindows(const SnowWeightWindows<CloudType>& sww);

        //- Construct and return a clone
        virtual autoPtr<CloudFunctionObject<CloudType>> clone() const
            override
        {
            return autoPtr<CloudFunctionObject<CloudType>>
            (
                new SnowWeightWindows<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~SnowWeightWindows() = default;


    // Member Functions

        //- The net mass the windows added to the cloud since the start
        //  [kg] (gained - removed; global): a term of the mass balance
        virtual scalar massNet() const override
        {
            return massGained_ - massRemoved_;
        }

        //- The largest factor by which a parcel's weight can grow:
        //  1/min(I), background (1) included
        scalar maxWeightFactor() const
        {
            return 1/min(importance_);
        }

        //- Pre-evolve hook: at the first step the stored totals; the
        //  weight factor bound to the deposit
        virtual void preEvolve(SNOWFOAM_CFO_EVOLVE_ARGS) override;

        //- Post-evolve hook: split and roulette every parcel whose
        //  region's importance differs from its level
        virtual void postEvolve(SNOWFOAM_CFO_EVOLVE_ARGS) override;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "SnowWeightWindows.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
