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

#include "SnowMultiShot.H"
#include "snowDictionary.H"

// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

template<class CloudType>
bool Foam::SnowMultiShot<CloudType>::enabled(const dictionary& coeffs)
{
    if (coeffs.found("multiShot") && !coeffs.isDict("multiShot"))
    {
        FatalIOErrorInFunction(coeffs)
            << "Entry 'multiShot' must be a dictionary"
            << " { window <s>; shot <s>; spinUp <s>; }" << nl
            << exit(FatalIOError);
    }
    return coeffs.isDict("multiShot");
}


template<class CloudType>
typename Foam::SnowMultiShot<CloudType>::settings
Foam::SnowMultiShot<CloudType>::read
(
    const dictionary& coeffs,
    const Time& time
)
{
    const dictionary& d = coeffs.subDict("multiShot");
    snowDict::checkKeywords(d, wordList({"window", "shot", "spinUp"}));

    settings s;
    s.window = snowDict::getBounded(d, "window", 0, snowDict::unbounded, true);
    s.shot = snowDict::getBounded(d, "shot", s.window, snowDict::unbounded);
    s.spinUp = snowDict::getBounded(d, "spinUp", 0, snowDict::unbounded);

    if (time.controlDict().getOrDefault<bool>("adjustTimeStep", false))
    {
        FatalIOErrorInFunction(d)
            << "multiShot needs a fixed time step (adjustTimeStep no;):"
            << " its windows are counted in steps" << nl
            << exit(FatalIOError);
    }

    // Windows and spin-up in whole steps
    const scalar dt = time.deltaTValue();
    const scalar eps = 1e-6;
    for (const word key : {"window", "spinUp"})
    {
        const scalar v = key == "window" ? s.window : s.spinUp;
        const scalar n = v/dt;
        if (mag(n - std::round(n)) > eps*max(n, scalar(1)))
        {
            FatalIOErrorInFunction(d)
                << "Entry '" << key << "' = " << v << " s in dictionary "
                << d.name() << " is not a multiple of the time step deltaT"
                << " = " << dt << " s" << nl << exit(FatalIOError);
        }
    }
    s.windowSteps = label(std::round(s.window/dt));
    s.spinUpSteps = label(std::round(s.spinUp/dt));
    return s;
}


template<class CloudType>
bool Foam::SnowMultiShot<CloudType>::startsWindow
(
    const settings& s,
    const label timeIndex
)
{
    // Step timeIndex covers (timeIndex - 1, timeIndex] dt
    const label k = timeIndex - 1 - s.spinUpSteps;
    return k >= 0 && k % s.windowSteps == 0;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::SnowMultiShot<CloudType>::SnowMultiShot
(
    const dictionary& coeffs,
    CloudType& owner,
    snowDeposits& deposits
)
:
    CloudFunctionObject<CloudType>(coeffs, owner, typeName, typeName),
    settings_(read(coeffs, owner.mesh().time())),
    deposits_(deposits)
{
    const scalar F = settings_.shot/settings_.window;
    Info<< "    Snow multi-shot: windows of " << settings_.window << " s ("
        << settings_.windowSteps << " steps) of tracking stand for shots of "
        << settings_.shot << " s of driving (factor " << F << "), after a"
        << " spin-up of " << settings_.spinUp << " s" << nl << endl;
}


template<class CloudType>
Foam::SnowMultiShot<CloudType>::SnowMultiShot
(
    const SnowMultiShot<CloudType>& sms
)
:
    CloudFunctionObject<CloudType>(sms),
    settings_(sms.settings_),
    deposits_(sms.deposits_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::SnowMultiShot<CloudType>::preEvolve(SNOWFOAM_CFO_EVOLVE_ARGS)
{
    const label timeIndex = this->owner().db().time().timeIndex();
    if (!startsWindow(settings_, timeIndex))
    {
        return;
    }

    // The impacts of the window meet the wall state of the deposit so far
    deposits_.refreshWallState();

    const label k = (timeIndex - 1 - settings_.spinUpSteps)/settings_.windowSteps;
    Info<< "    Snow multi-shot: shot " << k + 1 << ", driving time "
        << settings_.spinUp + k*settings_.shot << " s to "
        << settings_.spinUp + (k + 1)*settings_.shot << " s" << endl;
}


// ************************************************************************* //
