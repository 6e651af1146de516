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
    Foam::SnowParcelWork

Group
    grpLagrangianIntermediateFunctionObjects

Description
    The measured tracking work of a cloud per cell: the number of parcel
    tracking steps done in each cell since the start of the run, written at
    write times as a volScalarField that decomposePar can use as its
    weightField (decomposition by the measured work instead of a guess).

    One parcel step is one pass of the parcel's tracking loop
    (KinematicParcel::move): a track to the next face or to the end of the
    time step, with the interpolation of the carrier, the dispersion, the
    forces and the integration; it is counted in the cell it is done in
    (the postMove hook, called before the parcel crosses the face).  A
    parcel stuck to a wall still steps and is counted.  The count of a
    cell is exact (a double holds integers up to 2^53).

    measure (optional, default steps): what a parcel step adds to its
    cell.  steps: 1 (the count; deterministic).  time: the wall-clock time
    [ns] of the step (steady clock, from the previous step's end on this
    processor or from the start of the time step's evolve), capped at
    100 us so that a preemption by the OS does not land on one cell.  The
    cost of a step depends on the cell (its number of tetrahedra, which
    the tracking crosses; the near-wall profiles of snowCRW), so equal
    counts are not equal work: measured on the tutorial's self scenario,
    a split of equal counts left one rank waiting 30 % of the time
    (bench/RESULTS.md, issue 22).  Use time in a serial work run for the
    decomposition weights (it costs one clock read per step, about 2 %).

    At every write time the totals are printed: parcel steps of the cloud,
    cells with steps, and the steps per processor (min, max and the
    imbalance max/mean, 1 for an even split of the work).  Also counted: the
    processor transfers, parcels that reach a processor patch and move to
    another processor (the postPatch hook; issue 22), printed as their
    total and their mean per time step.  In a parallel run also the
    step-wise imbalance: the busiest processor's work summed over the time
    steps, over the mean processor's (sum_t max_p W_pt / sum_t mean_p
    W_pt, >= the imbalance of the totals): the processors meet at least
    once per time step (the cloud's exchange of parcels and its
    reductions), so this is the loss to the balance within the steps
    that a split of equal totals does not see (1/it bounds the parallel
    efficiency of the tracking).  The count is
    that of the current run: it starts at zero (a restart does not read
    it back).

    Cells without parcels have weight 0: the weighted decomposition then
    balances the parcel work only (the frozen carrier costs little per
    cell in snowParcelFoam: snowCRW computes its carrier fields once for a
    frozen flow).  A run without any parcel step writes an all-zero field,
    which decomposePar cannot use: check the printed total.

    Optional (decomposition): cyclic slabs for a load that moves in time
    (snowPhysics/snowDecomposition.hpp).  A spray starts at its injectors
    and fills the wake later: a split that balances the run's total work
    can leave one processor with all of the first steps' work (measured
    on the tutorial: 1.85x the mean in the first 0.05 s with the total
    balanced to 1 %).  At write times of a serial run the cells, ordered
    along a direction, are cut into nProcs x slabs slabs of equal measured
    work, slab s to processor s mod nProcs, written as the labelList
    constant/<file> (default cellDecomposition) for decomposePar's manual
    method; the per-processor work is printed.  In a parallel run it is
    not written (a warning says so): the list is over the cells of the
    undecomposed mesh.  slabs 1 is the plain weighted split along the
    direction; more slabs share a moving plume better at the cost of more
    processor faces (parcel transfers).  slabs auto (or direction auto)
    records the parcel steps per cell in equal time windows of the run
    (from its start to endTime) and the parcels' crossings of every
    internal face, and takes the slab count (direction) of the best rating
    W/(nProcs (C + transferCost T)): W the work, C the sum over the windows
    of the busiest processor's work, T the crossings of the faces the
    candidate would make processor faces.  A transfer costs far more than
    a parcel step (another pass of the cloud's move loop with its
    exchange): 20 parcel steps measured on the bench (bench/RESULTS.md);
    the best candidates are printed.  The balance within a window is not seen:
    with multi-shot the windows average the shots' start-ups.

Usage
    In constant/<cloud>Properties:
    \verbatim
    cloudFunctions
    {
        parcelWork
        {
            type        snowParcelWork;
            field       cellWeight;     // optional, default parcelSteps
            measure     time;           // optional: steps (default) or
                                        // time (ns per cell)

            decomposition               // optional: cyclic slabs
            {
                nProcs      2;          // processors, >= 1
                slabs       4;          // slabs per processor, >= 1,
                                        // or auto (default 1)
                direction   y;          // x, y, z or auto (default y)
                windows     8;          // auto: time windows, >= 2
                maxSlabs    8;          // slabs auto: 1..maxSlabs
                transferCost 20;        // auto: parcel steps a processor
                                        // transfer costs, >= 0
                file        cellDecomposition;  // optional, in constant/
            }
        }
    }
    \endverbatim
    and in system/decomposeParDict (after copying the written field to the
    time decomposePar reads, e.g. 0/):
    \verbatim
    method          hierarchical;       // or simple, scotch, ...
    weightField     cellWeight;
    \endverbatim
    or, with the decomposition entry, in the decomposeParDict of the run
    \verbatim
    method          manual;
    coeffs          { dataFile "cellDecomposition"; }
    \endverbatim

SourceFiles
    SnowParcelWork.C

\*---------------------------------------------------------------------------*/

#ifndef SnowParcelWork_H
#define SnowParcelWork_H

#include "CloudFunctionObject.H"
#include "scalarField.H"
#include "DynamicList.H"
#include "snowFoamVersion.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class SnowParcelWork Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class SnowParcelWork
:
    public CloudFunctionObject<CloudType>
{
    // Private Data

        //- Name of the field written
        word fieldName_;

        //- Measure the time of the steps (measure time) instead of
        //  counting them
        bool measureTime_;

        //- Work per cell since the start of the run: parcel steps, or
        //  their time [ns] (measure time)
        scalarField steps_;

        //- Parcel steps on this processor since the start (the count, in
        //  both modes)
        scalar nSteps_;

        //- End of the last step on this processor (measure time) [ns of
        //  the steady clock]
        long long lastNs_;

        //- Processor transfers on this processor since the start
        scalar transfers_;

        //- Time index at the start of the run
        label startIndex_;

        //- Cyclic slabs (decomposition entry): processors (0: off),
        //  slabs per processor, direction (0, 1, 2) and the file name
        label decompProcs_;
        label decompSlabs_;
        direction decompDir_;
        word decompFile_;

        //- slabs auto / direction auto: chosen by the balance of the work
        //  in nWindows_ time windows of the run (windowSteps_: the parcel
        //  steps per cell in each), from 1..maxSlabs_ slabs
        bool autoSlabs_;
        bool autoDir_;
        label nWindows_;
        label maxSlabs_;
        List<scalarField> windowSteps_;

        //- Cost of a processor transfer [parcel steps] and the parcels'
        //  crossings of every internal face (slabs auto)
        scalar transferCost_;
        scalarField faceCrossings_;

        //- Start time of the run [s] and the window of the current step
        scalar startTime_;
        label window_;

        //- Work on this processor in each time step of the run (parallel
        //  runs: the step-wise balance)
        DynamicList<scalar> stepWork_;


    // Private Member Functions

        //- Read the decomposition entry of dict (if any)
        void readDecomposition(const dictionary& dict);

        //- Write the cyclic-slab decomposition of the work (serial)
        void writeDecomposition() const;

        //- The time window of the current time (equal parts of the run
        //  from its start to endTime)
        label window() const;


protected:

    // Protected Member Functions

        //- Write the field and print the totals (write times)
        virtual void write() override;

        //- Write the sub-model's settings (the base's; not hidden)
        virtual void write(Ostream& os) const override
        {
            CloudSubModelBase<CloudType>::write(os);
        }


public:

    //- Runtime type information
    TypeName("snowParcelWork");


    // Constructors

        //- Construct from dictionary
        SnowParcelWork
        (
            const dictionary& dict,
            CloudType& owner,
            const word& modelName
        );

        //- Construct copy
        SnowParcelWork(const SnowParcelWork<CloudType>& spw);

        //- Construct and return a clone
        virtual autoPtr<CloudFunctionObject<CloudType>> clone() const
            override
        {
            return autoPtr<CloudFunctionObject<CloudType>>
            (
                new SnowParcelWork<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~SnowParcelWork() = default;


    // Member Functions

        //- Work per cell since the start of the run (parcel steps, or
        //  their time [ns] with measure time)
        const scalarField& steps() const
        {
            return steps_;
        }

        //- Name of the field written
        const word& fieldName() const
        {
            return fieldName_;
        }

        //- Pre-evolve hook: the time window of the step (slabs auto)
        virtual void preEvolve(SNOWFOAM_CFO_EVOLVE_ARGS) override;

        //- Post-patch hook: a parcel at a processor patch is a transfer
        virtual SNOWFOAM_CFO_HOOK_RETURN postPatch
        (
            const typename CloudType::parcelType& p,
            const polyPatch& pp,
            SNOWFOAM_CFO_HOOK_KEEP_ARGS
        ) override;

        //- Post-face hook: a crossing of an internal face (slabs auto)
        virtual SNOWFOAM_CFO_HOOK_RETURN postFace
        (
            const typename CloudType::parcelType& p,
            SNOWFOAM_CFO_HOOK_KEEP_ARGS
        ) override;

        //- Post-move hook: one parcel step in the parcel's cell
        virtual SNOWFOAM_CFO_HOOK_RETURN postMove
        (
            typename CloudType::parcelType& p,
            const scalar dt,
            const point& position0,
            SNOWFOAM_CFO_HOOK_KEEP_ARGS
        ) override;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "SnowParcelWork.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
