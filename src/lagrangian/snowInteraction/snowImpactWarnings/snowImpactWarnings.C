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

#include "snowImpactWarnings.H"
#include "error.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::snowImpactWarnings::warn
(
    const kind k,
    const label ri,
    const string& what
)
{
    warned_[k*names_.size() + ri] = true;
    WarningInFunction
        << (k == range ? "Snow" : "Agglomerate") << " impact on patch "
        << names_[ri] << what.c_str() << " Warned once per patch." << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::snowImpactWarnings::snowImpactWarnings(const wordList& names)
:
    names_(names),
    warned_(nKinds*names.size(), false)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::snowImpactWarnings::warnRange
(
    const label ri,
    const scalar d,
    const scalar Vn
)
{
    OStringStream os;
    os  << " outside the range the model was derived for: grain diameter "
        << d << " m, normal impact speed " << Vn << " m/s." << nl
        << "    Valid: diameter [" << snowPhysics::dMinValid_m << ", "
        << snowPhysics::dMaxValid_m << "] m, normal speed up to "
        << snowPhysics::VnMaxValid_ms << " m/s (docs/physics.md).";
    warn(range, ri, os.str());
}


void Foam::snowImpactWarnings::warnAgglomerate
(
    const label ri,
    const scalar lambda
)
{
    const snowPhysics::AgglomerateLaw& l = snowPhysics::agglomerateLaw();
    OStringStream os;
    os  << ": the wall's stick-energy ratio lambda = " << lambda
        << " is outside the range of the DEM study, [" << l.lambdaMin
        << ", " << l.lambdaMax << "] (glass ... ice): the agglomerate law"
        << " is extrapolated (docs/physics.md, \"Agglomerates\").";
    warn(agglomerate, ri, os.str());
}


// ************************************************************************* //
