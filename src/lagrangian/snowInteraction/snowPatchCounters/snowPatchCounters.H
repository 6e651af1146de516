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
    Foam::snowPatchCounters

Group
    grpLagrangianIntermediatePatchInteractionSubModels

Description
    Per-patch event counters of the snow wall model (number of parcels and
    their mass) for impact, stick, rebound, escape, removal, extrapolation
    (multi-shot) and melting (heated walls), kept as one
    flat list so that the global totals take one reduction.  Local counts
    since the last store are added to the global totals of the last store
    (a write time, or the start of the run).

SourceFiles
    snowPatchCounters.C

\*---------------------------------------------------------------------------*/

#ifndef snowPatchCounters_H
#define snowPatchCounters_H

#include "scalarList.H"
#include "wordList.H"
#include "Ostream.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class snowPatchCounters Declaration
\*---------------------------------------------------------------------------*/

class snowPatchCounters
{
public:

    //- The events counted
    enum event : label
    {
        impact,
        stick,
        rebound,
        escape,
        removed,
        extrapolated,
        melted,
        nEvents
    };

    //- Capitalised event names: the model properties and output columns
    //  are n<Name> and mass<Name> (nImpact, massImpact, ...).
    //  Extrapolated: the mass a multi-shot run adds to the stuck (and
    //  melted) parcels' (the stuck and melted masses include it).
    //  Melted: parcels that melted on a heated wall (the melt water)
    static const wordList eventNames;

    //- Global totals of every patch and event
    class totals
    {
        label nPatches_;
        scalarList values_;

    public:

        //- Construct from the flat list of a reduction
        totals(const label nPatches, scalarList&& values);

        //- Number of parcels of event e on reported patch ri
        scalar number(const label ri, const event e) const
        {
            return values_[ri*nEvents + e];
        }

        //- Their mass [kg]
        scalar mass(const label ri, const event e) const
        {
            return values_[(nPatches_ + ri)*nEvents + e];
        }

        //- Sum of the masses of event e over all patches [kg]
        scalar massSum(const event e) const;

        //- Numbers (or masses) of event e for every patch
        scalarList numbers(const event e) const;
        scalarList masses(const event e) const;

        //- The flat list
        const scalarList& values() const { return values_; }
    };


private:

    // Private Data

        //- Number of reported patches
        label nPatches_;

        //- This processor's counts since the last store:
        //  numbers [ri*nEvents + e], then masses
        scalarList local_;

        //- Global totals at the last store
        scalarList total0_;


public:

    // Constructors

        //- Construct for nPatches reported patches, all zero
        explicit snowPatchCounters(const label nPatches = 0);


    // Member Functions

        //- Count one parcel of mass dm [kg] for event e on patch ri
        inline void add(const label ri, const event e, const scalar dm)
        {
            local_[ri*nEvents + e] += 1;
            local_[(nPatches_ + ri)*nEvents + e] += dm;
        }

        //- Count the mass dm [kg] for event e on patch ri, no parcel
        inline void addMass(const label ri, const event e, const scalar dm)
        {
            local_[(nPatches_ + ri)*nEvents + e] += dm;
        }

        //- The output columns of a patch: <patch>_n<Event> for every
        //  event, then <patch>_mass<Event>
        static wordList columnNames(const word& patchName);

        //- Write the numbers, then the masses, of report index ri of t,
        //  each after a tab (a row of the time series)
        static void writeRow(Ostream& os, const totals& t, const label ri);

        //- Write the numbers, then the masses, of report index ri (-1: the
        //  sum over all patches) of t, each list comma-separated, as
        //  "n1, n2, ... / m1, m2, ..."
        static void writeLine(Ostream& os, const totals& t, const label ri);

        //- Global totals now (one reduction over processors)
        totals global() const;

        //- Restart the local counts from the given global totals
        void store(const totals& t);

        //- Set the stored totals of event e (restart from properties)
        void setTotal0
        (
            const event e,
            const scalarList& numbers,
            const scalarList& masses
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
