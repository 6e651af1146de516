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

#include "SnowMassBalance.H"
#include "snowDictionary.H"
#include "Pstream.H"
#include "snowMassSource.H"

// * * * * * * * * * * * * * * * * * terms * * * * * * * * * * * * * * * * * //

template<class CloudType>
Foam::scalar Foam::SnowMassBalance<CloudType>::terms::error() const
{
    const scalar in = injected + initial + extrapolated + windows;
    const scalar out = airborne + deposited + escaped + melted;
    return mag(in - out)/max(mag(in), ROOTVSMALL);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
Foam::scalar Foam::SnowMassBalance<CloudType>::windowsMass()
{
    scalar m = 0;
    const auto& functions = this->owner().functions();
    forAll(functions, i)
    {
        const snowMassSource* src =
            dynamic_cast<const snowMassSource*>(&functions[i]);
        if (src)
        {
            m += src->massNet();
        }
    }
    return m;
}


template<class CloudType>
typename Foam::SnowMassBalance<CloudType>::terms
Foam::SnowMassBalance<CloudType>::evaluate()
{
    const CloudType& cloud = this->owner();
    const snowPatchCounters::totals t(deposits_.counters().global());

    terms b;
    const auto& injectors = cloud.injectors();
    forAll(injectors, i)
    {
        b.injected += injectors[i].massInjected();
    }
    b.initial = massInitial_;
    b.extrapolated = t.massSum(snowPatchCounters::extrapolated);
    b.windows = windowsMass();
    b.airborne = returnReduce(cloud.massInSystem(), sumOp<scalar>());
    b.deposited =
        t.massSum(snowPatchCounters::stick)
      - t.massSum(snowPatchCounters::removed);
    b.escaped = t.massSum(snowPatchCounters::escape);
    b.melted = t.massSum(snowPatchCounters::melted);
    return b;
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

template<class CloudType>
void Foam::SnowMassBalance<CloudType>::write()
{
    this->setModelProperty("massInitial", massInitial_);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::SnowMassBalance<CloudType>::SnowMassBalance
(
    const dictionary& coeffs,
    CloudType& owner,
    const snowDeposits& deposits
)
:
    CloudFunctionObject<CloudType>(coeffs, owner, typeName, typeName),
    deposits_(deposits),
    tolerance_
    (
        snowDict::readBounded(coeffs, "massBalanceTolerance", 1e-8, 0, 1)
    ),
    started_(false),
    massInitial_(0),
    error_(0),
    filePtr_()
{
    if (Pstream::master())
    {
        const fileName dir
        (
            owner.mesh().time().globalPath()/functionObject::outputPrefix
           /"lagrangian"/owner.name()/typeName/owner.mesh().time().timeName()
        );
        mkDir(dir);
        filePtr_.reset(new OFstream(dir/(typeName + ".dat")));
        OFstream& os = *filePtr_;
        os.precision(12);
        os  << "# Snow mass balance of cloud " << owner.name()
            << ": injected + initial + extrapolated + windows = airborne"
            << " + deposited + escaped + melted [kg]" << nl << "# Time" << tab
            << "massInjected" << tab << "massInitial" << tab
            << "massExtrapolated" << tab << "massAirborne" << tab
            << "massDeposited" << tab << "massEscaped" << tab
            << "massMelted" << tab << "massBalanceError" << tab
            << "massWindows" << endl;
    }
}


template<class CloudType>
Foam::SnowMassBalance<CloudType>::SnowMassBalance
(
    const SnowMassBalance<CloudType>& smb
)
:
    CloudFunctionObject<CloudType>(smb),
    deposits_(smb.deposits_),
    tolerance_(smb.tolerance_),
    started_(smb.started_),
    massInitial_(smb.massInitial_),
    error_(smb.error_),
    filePtr_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::SnowMassBalance<CloudType>::preEvolve(SNOWFOAM_CFO_EVOLVE_ARGS)
{
    if (started_)
    {
        return;
    }
    started_ = true;

    // Whatever is airborne, deposited or escaped at the start beyond what
    // the injectors put in: mapped parcels, or parcels of another case
    massInitial_ = 0;
    const terms b(evaluate());
    massInitial_ =
        b.airborne + b.deposited + b.escaped + b.melted
      - b.injected - b.extrapolated - b.windows;

    // A restart of this case stored the same value at its write time
    const scalar stored =
        this->getModelProperty("massInitial", scalar(0));
    const scalar scale = max
    (
        max
        (
            mag(stored),
            b.injected + b.extrapolated + b.windows + massInitial_
        ),
        ROOTVSMALL
    );
    if (mag(massInitial_ - stored) > max(tolerance_, SMALL)*scale)
    {
        Info<< "    Snow mass balance: " << massInitial_ << " kg present at"
            << " the start that the injectors do not account for"
            << " (mapped or restarted parcels); stored before: " << stored
            << " kg" << endl;
    }
}


template<class CloudType>
void Foam::SnowMassBalance<CloudType>::postEvolve(SNOWFOAM_CFO_EVOLVE_ARGS)
{
    const terms b(evaluate());
    error_ = b.error();

    Info<< "    Snow mass balance: injected " << b.injected;
    if (b.initial != 0)
    {
        Info<< " + initial " << b.initial;
    }
    if (b.extrapolated != 0)
    {
        Info<< " + extrapolated " << b.extrapolated;
    }
    if (b.windows != 0)
    {
        Info<< " + windows " << b.windows;
    }
    Info<< " = airborne " << b.airborne
        << " + deposited " << b.deposited
        << " + escaped " << b.escaped;
    if (b.melted != 0 || deposits_.setup().melting)
    {
        Info<< " + melted " << b.melted;
    }
    Info<< "; relative error " << error_ << endl;

    if
    (
        b.injected + b.initial + b.extrapolated + b.windows > 0
     && error_ > tolerance_
    )
    {
        WarningInFunction
            << "Snow mass balance of cloud " << this->owner().name()
            << " off by " << error_ << " (relative), more than"
            << " massBalanceTolerance " << tolerance_ << ": injected "
            << b.injected << " + initial " << b.initial << " + extrapolated "
            << b.extrapolated << " + windows " << b.windows << ", accounted "
            << b.airborne + b.deposited + b.escaped + b.melted << endl;
    }

    if (filePtr_.valid())
    {
        OFstream& os = *filePtr_;
        os  << this->owner().time().value() << tab << b.injected << tab
            << b.initial << tab << b.extrapolated << tab << b.airborne << tab
            << b.deposited << tab
            << b.escaped << tab << b.melted << tab << error_ << tab
            << b.windows << endl;
    }

    if (this->owner().time().writeTime())
    {
        write();
    }
}


// ************************************************************************* //
