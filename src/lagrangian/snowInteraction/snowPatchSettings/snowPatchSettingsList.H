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
    Foam::snowPatchSettingsList

Group
    grpLagrangianIntermediatePatchInteractionSubModels

Description
    The patches entry of the snowInteraction model, the analogue of ESI's
    patchInteractionDataList: one snowPatchSettings per entry (a patch
    name, a patch group or a regular expression), each mesh patch that is
    not a constraint patch matched by exactly one entry of the highest rank
    (name, then group, then regular expression).

    The covered patches, in mesh order, have one index, the report index
    ri = index(patchi) in [0, size()): the counters, the deposit, the wall
    temperatures and the reports of the model all use it.

    The entry may be a dictionary or a LocalInteraction-style list
    ( key { type ...; } ... ).  A key that matches no patch, a key given
    twice, two entries of the same rank for one patch, a patch left out or
    type none on a non-constraint patch are FatalIOErrors listing the
    patches.

SourceFiles
    snowPatchSettingsList.C

\*---------------------------------------------------------------------------*/

#ifndef snowPatchSettingsList_H
#define snowPatchSettingsList_H

#include "snowPatchSettings.H"
#include "PtrList.H"
#include "labelList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class polyBoundaryMesh;
class Ostream;

/*---------------------------------------------------------------------------*\
                    Class snowPatchSettingsList Declaration
\*---------------------------------------------------------------------------*/

class snowPatchSettingsList
{
    // Private Data

        //- Settings per entry of the patches dictionary, in the order given
        PtrList<snowPatchSettings> entries_;

        //- The covered mesh patches, in mesh order (by report index)
        labelList patches_;

        //- Per report index: the index of its entry in entries_
        labelList entry_;

        //- Per mesh patch: the report index, or -1 if not covered
        labelList index_;


    // Private Member Functions

        //- The patches entry of dict as a dictionary (it may be a list)
        static dictionary patchesDict
        (
            const dictionary& dict,
            const polyBoundaryMesh& bMesh
        );

        //- The entry of the highest rank matching patch patchi (-1: none)
        label match
        (
            const polyBoundaryMesh& bMesh,
            const label patchi,
            const dictionary& patches,
            const dictionary& coeffs
        ) const;


public:

    // Constructors

        //- Construct from the model's coefficients (entry patches), the
        //  model-level parameters and the particle material
        snowPatchSettingsList
        (
            const dictionary& coeffs,
            const polyBoundaryMesh& bMesh,
            const snowPhysics::RegimeParameters& defaults,
            const snowPhysics::Material& particle
        );


    // Member Functions

        //- Number of covered patches
        label size() const { return patches_.size(); }

        //- The covered mesh patches, by report index
        const labelList& patches() const { return patches_; }

        //- Report index of mesh patch patchi, or -1 if not covered
        label index(const label patchi) const { return index_[patchi]; }

        //- The settings of report index ri
        const snowPatchSettings& operator[](const label ri) const
        {
            return entries_[entry_[ri]];
        }

        //- The regime parameters of the model and of every snow entry
        List<snowPhysics::RegimeParameters> parameterSets
        (
            const snowPhysics::RegimeParameters& defaults
        ) const;

        //- Mesh patches on which snow deposits (type snow or stick)
        labelList depositPatches() const;

        //- The per-ri snow-on-snow thresholds, by mesh patch (-1 elsewhere)
        scalarList snowOnSnowThresholds(const label nMeshPatches) const;

        //- Print one line per covered patch: its settings and the entry
        void print(const polyBoundaryMesh& bMesh, Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
