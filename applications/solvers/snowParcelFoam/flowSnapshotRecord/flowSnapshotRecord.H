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
    Foam::flowSnapshotRecord

Description
    The set of flow snapshots named by constant/flowSnapshots, as stored on
    disk: reads and checks the source case, the snapshot times (times or
    timeRange), the period and timeOffset, and the replayed fields; checks
    that every snapshot holds every field and that the snapshots' mesh is
    this case's; reads the fields of one snapshot.  The replay in time (the
    pair of snapshots around a flow time, the blend into the live fields)
    is flowSnapshots.

    Errors are FatalIOErrors naming constant/flowSnapshots and the entry,
    or FatalErrors naming the file (see flowSnapshots.H for the list).

SourceFiles
    flowSnapshotRecord.C

\*---------------------------------------------------------------------------*/

#ifndef flowSnapshotRecord_H
#define flowSnapshotRecord_H

#include "volFields.H"
#include "surfaceFields.H"
#include "IOdictionary.H"
#include "instantList.H"
#include "autoPtr.H"
#include "PtrList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class flowSnapshotRecord Declaration
\*---------------------------------------------------------------------------*/

class flowSnapshotRecord
{
public:

    //- The replayed fields of one snapshot, in the order of the names
    struct snapshot
    {
        label index = -1;
        PtrList<volScalarField> scalars;
        PtrList<volVectorField> vectors;
        PtrList<surfaceScalarField> fluxes;
    };


private:

    // Private Data

        //- The mesh of this case
        const fvMesh& mesh_;

        //- constant/flowSnapshots
        IOdictionary dict_;

        //- The source case (absolute)
        fileName source_;

        //- The directory holding this processor's snapshots: source_ or
        //  source_/processor<N>
        fileName snapshotDir_;

        //- The snapshot times
        instantList times_;

        //- Flow time minus snow time [s]
        scalar timeOffset_;

        //- Period [s]; 0: no cycling
        scalar period_;

        //- Replayed fields, as listed, and by type
        wordList names_;
        wordList scalarNames_;
        wordList vectorNames_;
        wordList fluxNames_;

        //- True if phi is computed from U (not replayed)
        bool fluxFromU_;


    // Private Member Functions

        //- Read and check the source, the times and the period
        void readRecord();

        //- Read and check the field names against this case's fields
        void readFields();

        //- Check every snapshot directory: files present, no mesh
        void checkFiles() const;

        //- Check the snapshots' mesh (face owners, patch sizes) if present
        void checkMesh() const;

        //- Read one field of snapshot i, with the context of an error
        template<class GeoField>
        autoPtr<GeoField> readField(const word& name, const label i) const;

        //- The registered field names of type GeoField in this case
        template<class GeoField>
        wordList caseFields() const;

        //- The file of field name of snapshot i
        fileName fieldFile(const word& name, const label i) const;


public:

    // Static Data

        //- The dictionary's name: flowSnapshots (in constant/)
        static const word dictName;

        //- Relative tolerance of time comparisons (times written with 6 to
        //  10 significant digits)
        static const scalar timeTol;


    // Static Functions

        //- Tolerance of time comparisons on a record of the given span [s]
        static scalar timeTolerance(const scalar span);

        //- The names of a list, as one line: (a b c)
        static string nameList(const wordList& names);


    // Constructors

        //- Construct from the mesh: read constant/flowSnapshots, check the
        //  record and report it
        explicit flowSnapshotRecord(const fvMesh& mesh);

        //- No copy construct
        flowSnapshotRecord(const flowSnapshotRecord&) = delete;

        //- No copy assignment
        void operator=(const flowSnapshotRecord&) = delete;


    // Member Functions

        // Access

            //- constant/flowSnapshots
            const IOdictionary& dict() const
            {
                return dict_;
            }

            //- constant/flowSnapshots, for messages
            fileName dictFile() const
            {
                return mesh_.time().constant()/dictName;
            }

            //- The snapshot times
            const instantList& times() const
            {
                return times_;
            }

            //- The snapshot times as numbers [s]
            scalarList timeValues() const;

            //- Flow time minus snow time [s]
            scalar timeOffset() const
            {
                return timeOffset_;
            }

            //- The period [s]; 0: no cycling
            scalar period() const
            {
                return period_;
            }

            //- The replayed volScalarFields
            const wordList& scalarNames() const
            {
                return scalarNames_;
            }

            //- The replayed volVectorFields
            const wordList& vectorNames() const
            {
                return vectorNames_;
            }

            //- The replayed surfaceScalarFields
            const wordList& fluxNames() const
            {
                return fluxNames_;
            }

            //- True if phi is computed from U (not replayed)
            bool fluxFromU() const
            {
                return fluxFromU_;
            }


        // Reading

            //- Read the replayed fields of snapshot i
            autoPtr<snapshot> read(const label i) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
