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

\*---------------------------------------------------------------------------*/

#include "snowPatchSettingsList.H"
#include "polyBoundaryMesh.H"
#include "emptyPolyPatch.H"
#include "ITstream.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::dictionary Foam::snowPatchSettingsList::patchesDict
(
    const dictionary& dict,
    const polyBoundaryMesh& bMesh
)
{
    const entry* ePtr = dict.findEntry("patches", keyType::LITERAL);
    if (!ePtr)
    {
        FatalIOErrorInFunction(dict)
            << "Missing entry 'patches' in dictionary " << dict.name() << nl
            << "    Patches of the mesh: " << bMesh.names() << nl
            << exit(FatalIOError);
    }

    if (ePtr->isDict())
    {
        return ePtr->dict();
    }

    // A LocalInteraction-style list ( key { ... } key { ... } )
    dictionary patches;
    patches.name() = dict.name() + ".patches";

    ITstream& is = ePtr->stream();
    token tok(is);
    if (!tok.isPunctuation() || tok.pToken() != token::BEGIN_LIST)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'patches' must be a dictionary or a list"
            << " ( name { type ...; } ... )" << nl << exit(FatalIOError);
    }
    while (is.good())
    {
        token t(is);
        if (t.isPunctuation() && t.pToken() == token::END_LIST)
        {
            break;
        }
        is.putBack(t);
        const keyType key(is);
        const dictionary d(is);
        if (patches.found(key, keyType::LITERAL))
        {
            FatalIOErrorInFunction(dict)
                << "Entry '" << key << "' is given twice in the list"
                << " 'patches' of dictionary " << dict.name() << nl
                << "    Give each patch, group or regular expression once."
                << nl << exit(FatalIOError);
        }
        patches.add(key, d);
    }
    return patches;
}


Foam::label Foam::snowPatchSettingsList::match
(
    const polyBoundaryMesh& bMesh,
    const label patchi,
    const dictionary& patches,
    const dictionary& coeffs
) const
{
    const polyPatch& pp = bMesh[patchi];
    const HashTable<labelList>& groups = bMesh.groupPatchIDs();

    // Rank 0: the patch's name, 1: a group of the patch, 2: a regex
    for (label rank = 0; rank < 3; ++rank)
    {
        DynamicList<label> matches;
        forAll(entries_, seti)
        {
            const keyType& key = entries_[seti].patchKey();
            const bool found =
                rank == 0 ? !key.isPattern() && key == pp.name()
              : rank == 1
              ? !key.isPattern() && groups.found(key) && groups[key].found(patchi)
              : key.isPattern() && key.match(pp.name());
            if (found)
            {
                matches.append(seti);
            }
        }

        if (matches.size() > 1)
        {
            FatalIOErrorInFunction(patches)
                << "Patch " << pp.name() << " is matched by the entries '"
                << entries_[matches[0]].patchKey() << "' and '"
                << entries_[matches[1]].patchKey() << "' of 'patches' in "
                << coeffs.name() << ", of the same rank." << nl
                << "    A patch name wins over a patch group, a group over"
                << " a regular expression; give the patch one entry of the"
                << " highest rank." << nl << exit(FatalIOError);
        }
        if (matches.size())
        {
            return matches[0];
        }
    }
    return -1;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::snowPatchSettingsList::snowPatchSettingsList
(
    const dictionary& coeffs,
    const polyBoundaryMesh& bMesh,
    const snowPhysics::RegimeParameters& defaults,
    const snowPhysics::Material& particle
)
:
    entries_(),
    patches_(),
    entry_(),
    index_(bMesh.size(), -1)
{
    const dictionary patches(patchesDict(coeffs, bMesh));

    // The model-level agglomerate option: the default of every snow patch
    const snowPatchSettings::agglomerateSettings agglomerateDefaults
    (
        snowPatchSettings::readAgglomerate
        (
            coeffs, snowPatchSettings::agglomerateSettings(),
            defaults.ice.rhoS_kgm3, "the snowInteraction coefficients"
        )
    );

    for (const entry& e : patches)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(patches)
                << "Entry '" << e.keyword() << "' of 'patches' must be a"
                << " dictionary { type <" << snowPatchSettings::kindNames
                << ">; ... }" << nl << exit(FatalIOError);
        }

        // A key that matches no patch (or group) is most likely misspelt
        if (bMesh.indices(e.keyword(), true).empty())
        {
            FatalIOErrorInFunction(patches)
                << "Entry '" << e.keyword() << "' of 'patches' in "
                << coeffs.name() << " matches no patch or patch group of the"
                << " mesh." << nl
                << "    Patches of the mesh: " << bMesh.names() << nl
                << "    Patch groups: " << bMesh.groupPatchIDs().sortedToc()
                << nl << exit(FatalIOError);
        }

        entries_.append
        (
            new snowPatchSettings
            (
                e.keyword(), e.dict(), defaults, particle, agglomerateDefaults
            )
        );
    }

    // Every non-constraint patch is covered by exactly one entry
    DynamicList<word> missing;
    DynamicList<label> covered;
    DynamicList<label> entryOf;

    forAll(bMesh, patchi)
    {
        const polyPatch& pp = bMesh[patchi];
        if
        (
            pp.coupled()
         || isA<emptyPolyPatch>(pp)
         || polyPatch::constraintType(pp.type())
        )
        {
            // Handled by the particle tracking itself
            continue;
        }

        const label seti = match(bMesh, patchi, patches, coeffs);
        if (seti < 0)
        {
            missing.append(pp.name());
            continue;
        }

        const snowPatchSettings& s = entries_[seti];
        if (s.type() == snowPatchSettings::kind::none)
        {
            FatalIOErrorInFunction(patches)
                << "Entry '" << s.patchKey() << "' of 'patches' in "
                << coeffs.name() << " gives patch " << pp.name() << " (type "
                << pp.type() << ") the type none, which leaves its parcels"
                << " to no one." << nl
                << "    Type none is for constraint patches only, which the"
                << " tracking handles itself; use one of (snow rebound"
                << " stick escape)." << nl << exit(FatalIOError);
        }

        index_[patchi] = covered.size();
        covered.append(patchi);
        entryOf.append(seti);
    }

    if (missing.size())
    {
        FatalIOErrorInFunction(patches)
            << "Patches not covered by 'patches' in " << coeffs.name()
            << ": " << missing << nl
            << "    Every patch that is not a constraint patch needs an entry"
            << " (type (snow rebound stick escape))." << nl
            << "    Patches of the mesh: " << bMesh.names() << nl
            << exit(FatalIOError);
    }

    patches_.transfer(covered);
    entry_.transfer(entryOf);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::List<snowPhysics::RegimeParameters>
Foam::snowPatchSettingsList::parameterSets
(
    const snowPhysics::RegimeParameters& defaults
) const
{
    DynamicList<snowPhysics::RegimeParameters> sets;
    sets.append(defaults);
    for (const snowPatchSettings& s : entries_)
    {
        if (s.type() == snowPatchSettings::kind::snow)
        {
            sets.append(s.parameters());
        }
    }
    return List<snowPhysics::RegimeParameters>(sets);
}


Foam::labelList Foam::snowPatchSettingsList::depositPatches() const
{
    DynamicList<label> collecting;
    forAll(patches_, ri)
    {
        if (operator[](ri).collects())
        {
            collecting.append(patches_[ri]);
        }
    }
    return labelList(collecting);
}


Foam::scalarList Foam::snowPatchSettingsList::snowOnSnowThresholds
(
    const label nMeshPatches
) const
{
    scalarList threshold(nMeshPatches, scalar(-1));
    forAll(patches_, ri)
    {
        threshold[patches_[ri]] = operator[](ri).snowOnSnowThreshold();
    }
    return threshold;
}


void Foam::snowPatchSettingsList::print
(
    const polyBoundaryMesh& bMesh,
    Ostream& os
) const
{
    forAll(patches_, ri)
    {
        const word& name = bMesh[patches_[ri]].name();
        const snowPatchSettings& s = operator[](ri);
        os  << "      " << name << ": " << s.description().c_str();
        if (s.patchKey() != name)
        {
            os  << ", from entry '" << s.patchKey() << "'";
        }
        os  << nl;
    }
}


// ************************************************************************* //
