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

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

inline Foam::label Foam::snowDeposits::sizeClass(const scalar d) const
{
    const scalarList& edges = settings_.classEdges;
    label k = 0;
    while (k < edges.size() && d >= edges[k])
    {
        ++k;
    }
    return k;
}


inline void Foam::snowDeposits::updateDerived
(
    const label patchi,
    const label facei,
    const bool wallState
)
{
    const scalar m = (*values_[mass][patchi])[facei];
    const scalar magSf = mesh_.magSf().boundaryField()[patchi][facei];
    (*values_[massPerArea][patchi])[facei] = m/magSf;

    if (settings_.freezeWallState && !wallState)
    {
        return;
    }

    scalar f = 0;
    if (m > 0)
    {
        scalar threshold = settings_.threshold[patchi];
        if (threshold <= 0)
        {
            // One layer of grains of the deposit's mass-mean diameter:
            // phi (2/3) rho d (snowPhysics::monolayerMassPerArea)
            threshold =
                settings_.layerCoverage*(2.0/3.0)*settings_.rho
               *(*values_[meanDiameter][patchi])[facei];
        }
        f = threshold > 0 ? min(scalar(1), m/magSf/threshold) : scalar(1);
    }
    (*values_[coverage][patchi])[facei] = f;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline void Foam::snowDeposits::addImpact
(
    const label patchi,
    const label facei,
    const scalar Vn,
    const scalar dm,
    const label typeId
)
{
    // Running mean: exact, and continues from the written mean on restart
    scalar& n = (*values_[impacts][patchi])[facei];
    scalar& mean = (*values_[meanImpactSpeed][patchi])[facei];
    n += 1;
    mean += (Vn - mean)/n;
    (*values_[impactMass][patchi])[facei] += dm;
    noteParcel(dm, typeId);
}


inline void Foam::snowDeposits::addDeposit
(
    const label patchi,
    const label facei,
    const scalar dm,
    const scalar d,
    const scalar nParticle
)
{
    scalar& m = (*values_[mass][patchi])[facei];
    scalar& dMean = (*values_[meanDiameter][patchi])[facei];
    if (m + dm > 0)
    {
        dMean = (m*dMean + dm*d)/(m + dm);
    }
    m += dm;
    (*values_[massSqr][patchi])[facei] += dm*dm;
    scalar& mMax = (*values_[massMax][patchi])[facei];
    mMax = max(mMax, dm);
    (*values_[stuck][patchi])[facei] += 1;

    if (classMass_.size())
    {
        const label k = sizeClass(d);
        (*classMassValues_[k][patchi])[facei] += dm;
        (*classNumberValues_[k][patchi])[facei] += nParticle;
        (*classMassSqrValues_[k][patchi])[facei] += dm*dm;
    }

    updateDerived(patchi, facei);
}


inline void Foam::snowDeposits::addMelt
(
    const label patchi,
    const label facei,
    const scalar dm,
    const scalar dq
)
{
    (*values_[melted][patchi])[facei] += dm;
    (*values_[meltedSqr][patchi])[facei] += dm*dm;
    scalar& mMax = (*values_[meltedMax][patchi])[facei];
    mMax = max(mMax, dm);
    (*values_[meltedParcels][patchi])[facei] += 1;
    (*values_[meltHeat][patchi])[facei] += dq;
    (*values_[meltHeatSqr][patchi])[facei] += dq*dq;
    scalar& qMax = (*values_[meltHeatMax][patchi])[facei];
    qMax = max(qMax, dq);
}


// ************************************************************************* //
