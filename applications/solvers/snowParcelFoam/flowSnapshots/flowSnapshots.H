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
    Foam::flowSnapshots

Description
    A stored transient flow replayed as the carrier flow of snowParcelFoam:
    the time directories (snapshots) of a transient run (pimpleFoam: URANS,
    DES, LES) of another case on the same mesh, interpolated linearly in
    time, optionally cycled with a period.

    The snow time t reads the flow at the flow time
        tau = t + timeOffset,
    cycled into [t_0, t_0 + period) when a period is given:
        tau <- t_0 + (tau - t_0) mod period.
    Between the snapshots t_i <= tau <= t_i+1 each replayed field is
        f = (1 - w) f_i + w f_i+1,   w = (tau - t_i)/(t_i+1 - t_i),
    in every cell and on every boundary face (the values the flow solver
    wrote, processor patches included).  With a period, the last interval
    [t_n-1, t_0 + period] blends the last snapshot back into the first, so
    that a record of snapshots every dt from t_0 to t_n-1 is cycled
    uniformly with period = t_n-1 - t_0 + dt.

    At most two snapshots are held in memory: the two around the current
    flow time; moving into the next interval reads one snapshot.  The pair
    is found from the time alone, so a restart (or a jump in time) loads
    the right pair.  In parallel each processor reads the snapshots of its
    own processor directory <source>/processor<N>/<time> (the source must
    be decomposed as this case is); a serial run reads <source>/<time>.

    The replayed fields are updated in place: U and phi of the solver, and
    the turbulence model's registered fields (k, omega or epsilon, nut), so
    that the dispersion model (its k and epsilon), the resuspension (the
    wall shear from nut and U) and anything else that looks them up see
    one consistent flow.  The boundary conditions of U are re-evaluated
    after the update (they may depend on phi); those of the turbulence
    fields are not (the wall functions of omega and epsilon can only be
    evaluated inside the turbulence model's solve): their patch values are
    the interpolated values the flow solver wrote.  phi, if not replayed,
    is the face flux of the replayed U.

    Checked, with FatalIOErrors naming this dictionary and the entry, or
    FatalErrors naming the file: a source that is missing or this case
    itself, fewer than two snapshots, times not strictly increasing or not
    found, a missing field file, a field that is not a field of this case
    or of another type, a snapshot mesh that does not match (the face
    owners of <source>/constant/polyMesh, when present; the cell and patch
    sizes of every field read), a changing mesh, a period shorter than the
    record, a flow time outside the record without a period, and a
    dispersion model without its turbulence fields.

Usage
    constant/flowSnapshots (its presence switches the replay on):
    \verbatim
        source      "../flowTransient";  // the case holding the snapshots:
                                         // relative to this case, or
                                         // absolute; $VARIABLES expanded
        times       (0.10 0.11 0.12);    // the snapshots, or
        // timeRange (0.10 0.30);        // every time directory in range
        period      0.2;                 // [s] > 0, or none (default):
                                         // the run must stay in the record
        timeOffset  0.10;                // [s] flow time - snow time
                                         // (default: the first snapshot)
        fields      (U phi k omega nut); // optional, default: U, phi and
                                         // the turbulence model's fields
        active      true;                // optional, default true
    \endverbatim
    For a resolved flow (LES/DES snapshots, turbulence laminar in this
    case, dispersionModel none): fields (U phi);.

    Reading and checking the record is flowSnapshotRecord; this class is
    the replay in time.

SourceFiles
    flowSnapshots.C

\*---------------------------------------------------------------------------*/

#ifndef flowSnapshots_H
#define flowSnapshots_H

#include "flowSnapshotRecord.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class flowSnapshots Declaration
\*---------------------------------------------------------------------------*/

class flowSnapshots
{
public:

    //- Where a flow time lies in the record: between snapshots lower and
    //  upper, with weight w of the upper one
    struct bracket
    {
        label lower = -1;           //!< index of the earlier snapshot
        label upper = -1;           //!< index of the later snapshot
        scalar weight = 0;          //!< w in [0, 1]
        scalar flowTime = 0;        //!< tau, cycled into the record [s]
    };


private:

    // Private Typedefs

        //- The replayed fields of one snapshot
        typedef flowSnapshotRecord::snapshot snapshot;


    // Private Data

        //- The mesh of this case
        const fvMesh& mesh_;

        //- The snapshots on disk: constant/flowSnapshots, checked
        flowSnapshotRecord record_;

        //- The two snapshots in memory
        autoPtr<snapshot> lower_;
        autoPtr<snapshot> upper_;

        //- Where the last update was
        bracket current_;


    // Private Member Functions

        //- live = (1 - w) a + w b, internal and boundary values
        template<class GeoField>
        static void blend
        (
            GeoField& live,
            const GeoField& a,
            const GeoField& b,
            const scalar w
        );


public:

    //- Runtime type information
    ClassName("flowSnapshots");


    // Static Functions

        //- The replay of mesh's case if constant/flowSnapshots exists (and
        //  is active), else null (the frozen flow)
        static autoPtr<flowSnapshots> New(const fvMesh& mesh);

        //- Where flow time tau lies in a record of times t (strictly
        //  increasing, >= 2) cycled with period (0: none); ok is false if
        //  tau is outside a record without a period
        static bracket locate
        (
            const scalarList& t,
            const scalar period,
            const scalar tau,
            bool& ok
        );


    // Constructors

        //- Construct from the mesh: the record (flowSnapshotRecord) and
        //  the check that the run stays in it
        explicit flowSnapshots(const fvMesh& mesh);

        //- No copy construct
        flowSnapshots(const flowSnapshots&) = delete;

        //- No copy assignment
        void operator=(const flowSnapshots&) = delete;


    //- Destructor
    ~flowSnapshots() = default;


    // Member Functions

        //- The snapshot times
        const instantList& times() const
        {
            return record_.times();
        }

        //- The period [s]; 0: no cycling
        scalar period() const
        {
            return record_.period();
        }

        //- Where the last update was
        const bracket& current() const
        {
            return current_;
        }

        //- The flow time of snow time t (cycled into the record)
        bracket at(const scalar t) const;

        //- Set the replayed fields to the flow at snow time t; report:
        //  print where t lies in the record
        void update(const scalar t, const bool report = true);

        //- Check the cloud's dispersion model (its type name) against the
        //  replayed fields: a turbulent dispersion model needs the
        //  turbulence fields replayed
        void checkDispersion(const word& dispersionType) const;

        //- Check a multi-shot window [s] against the period: warn unless
        //  the window is a whole number of periods
        void checkMultiShot(const scalar window) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
