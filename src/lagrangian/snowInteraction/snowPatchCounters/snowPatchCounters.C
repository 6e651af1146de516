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

#include "snowPatchCounters.H"
#include "Pstream.H"
#include "error.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::wordList Foam::snowPatchCounters::eventNames
({
    "Impact", "Stick", "Rebound", "Escape", "Removed", "Extrapolated",
    "Melted"
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::snowPatchCounters::totals::totals
(
    const label nPatches,
    scalarList&& values
)
:
    nPatches_(nPatches),
    values_(std::move(values))
{}


Foam::snowPatchCounters::snowPatchCounters(const label nPatches)
:
    nPatches_(nPatches),
    local_(2*nPatches*nEvents, Zero),
    total0_(2*nPatches*nEvents, Zero)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::snowPatchCounters::totals::massSum(const event e) const
{
    scalar s = 0;
    for (label ri = 0; ri < nPatches_; ++ri)
    {
        s += mass(ri, e);
    }
    return s;
}


Foam::scalarList Foam::snowPatchCounters::totals::numbers
(
    const event e
) const
{
    scalarList l(nPatches_);
    forAll(l, ri)
    {
        l[ri] = number(ri, e);
    }
    return l;
}


Foam::scalarList Foam::snowPatchCounters::totals::masses
(
    const event e
) const
{
    scalarList l(nPatches_);
    forAll(l, ri)
    {
        l[ri] = mass(ri, e);
    }
    return l;
}


Foam::snowPatchCounters::totals Foam::snowPatchCounters::global() const
{
    scalarList t(local_);
    Pstream::listCombineGather(t, plusEqOp<scalar>());
    Pstream::listCombineScatter(t);
    forAll(t, i)
    {
        t[i] += total0_[i];
    }
    return totals(nPatches_, std::move(t));
}


void Foam::snowPatchCounters::store(const totals& t)
{
    total0_ = t.values();
    local_ = Zero;
}


void Foam::snowPatchCounters::setTotal0
(
    const event e,
    const scalarList& numbers,
    const scalarList& masses
)
{
    if (numbers.size() != nPatches_ || masses.size() != nPatches_)
    {
        FatalErrorInFunction
            << "Stored totals of " << eventNames[e] << " have "
            << numbers.size() << " and " << masses.size()
            << " entries for " << nPatches_ << " patches: the restart"
            << " time was written with other patches." << nl
            << exit(FatalError);
    }
    for (label ri = 0; ri < nPatches_; ++ri)
    {
        total0_[ri*nEvents + e] = numbers[ri];
        total0_[(nPatches_ + ri)*nEvents + e] = masses[ri];
    }
}


Foam::wordList Foam::snowPatchCounters::columnNames(const word& patchName)
{
    wordList names(2*nEvents);
    for (label e = 0; e < nEvents; ++e)
    {
        names[e] = patchName + "_n" + eventNames[e];
        names[nEvents + e] = patchName + "_mass" + eventNames[e];
    }
    return names;
}


void Foam::snowPatchCounters::writeRow
(
    Ostream& os,
    const totals& t,
    const label ri
)
{
    for (label e = 0; e < nEvents; ++e)
    {
        os  << token::TAB << t.number(ri, event(e));
    }
    for (label e = 0; e < nEvents; ++e)
    {
        os  << token::TAB << t.mass(ri, event(e));
    }
}


void Foam::snowPatchCounters::writeLine
(
    Ostream& os,
    const totals& t,
    const label ri
)
{
    const label nPatches = t.values().size()/(2*nEvents);
    for (const bool masses : {false, true})
    {
        os  << (masses ? " / " : "");
        for (label e = 0; e < nEvents; ++e)
        {
            scalar v = 0;
            for (label i = 0; i < nPatches; ++i)
            {
                if (ri < 0 || i == ri)
                {
                    v += masses ? t.mass(i, event(e)) : t.number(i, event(e));
                }
            }
            os  << (e ? ", " : "") << v;
        }
    }
}


// ************************************************************************* //
