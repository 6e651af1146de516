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

#include "SnowResuspension.H"
#include "snowDictionary.H"
#include "turbulenceModel.H"
#include "surfaceFields.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

template<class CloudType>
bool Foam::SnowResuspension<CloudType>::enabled(const dictionary& coeffs)
{
    if (coeffs.found("resuspension") && !coeffs.isDict("resuspension"))
    {
        FatalIOErrorInFunction(coeffs)
            << "Entry 'resuspension' must be a dictionary"
            << " { active <bool>; interval <steps>; ... }" << nl
            << exit(FatalIOError);
    }
    return
        coeffs.isDict("resuspension")
     && snowDict::get<bool>(coeffs.subDict("resuspension"), "active");
}


template<class CloudType>
Foam::scalarList Foam::SnowResuspension<CloudType>::sizeClasses
(
    const dictionary& coeffs
)
{
    if (!enabled(coeffs))
    {
        return scalarList();
    }

    const dictionary& d = coeffs.subDict("resuspension");
    const scalarList edges
    (
        snowDict::getOrDefault<scalarList>
        (
            d,
            "sizeClasses",
            scalarList({30e-6, 60e-6, 120e-6, 250e-6, 500e-6})
        )
    );
    forAll(edges, k)
    {
        if (!(edges[k] > 0) || (k && edges[k] <= edges[k-1]))
        {
            FatalIOErrorInFunction(d)
                << "Entry 'sizeClasses' " << edges << " in dictionary "
                << d.name() << ": diameters [m] must be positive and"
                << " increasing" << nl << exit(FatalIOError);
        }
    }
    if (edges.empty())
    {
        FatalIOErrorInFunction(d)
            << "Entry 'sizeClasses' in dictionary " << d.name()
            << " is empty: give at least one class edge [m]" << nl
            << exit(FatalIOError);
    }
    return edges;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
Foam::tmp<Foam::scalarField>
Foam::SnowResuspension<CloudType>::wallShearStress(const label patchi) const
{
    const fvMesh& mesh = this->owner().mesh();
    const volVectorField& U = mesh.lookupObject<volVectorField>(UName_);
    const turbulenceModel& turb =
        mesh.lookupObject<turbulenceModel>(turbulenceModel::propertiesName);

    // tau = rho nuEff |tangential part of dU/dn| at the wall
    const vectorField n(mesh.boundary()[patchi].nf());
    const vectorField snGradU(U.boundaryField()[patchi].snGrad());
    const vectorField snGradUt(snGradU - (snGradU & n)*n);

    return
        this->owner().rho().boundaryField()[patchi]
       *turb.nuEff(patchi)*mag(snGradUt);
}


template<class CloudType>
void Foam::SnowResuspension<CloudType>::resuspend()
{
    CloudType& cloud = this->owner();
    const fvMesh& mesh = cloud.mesh();

    if (!mesh.foundObject<turbulenceModel>(turbulenceModel::propertiesName))
    {
        FatalErrorInFunction
            << "resuspension needs the wall shear stress of the flow, from"
            << " the turbulence model (" << turbulenceModel::propertiesName
            << "), which this solver does not register." << nl
            << "    Use snowParcelFoam or uncoupledKinematicParcelFoam, or"
            << " set resuspension { active false; }" << nl
            << exit(FatalError);
    }

    snowDeposits& deposits = deposits_;
    const snowTemperature& T = T_;

    volScalarField& tauField =
        mesh.lookupObjectRef<volScalarField>(tauName_);
    const volVectorField& Uc =
        mesh.lookupObject<volVectorField>(UName_);
    const polyBoundaryMesh& bMesh = mesh.boundaryMesh();
    const scalar rho = cloud.constProps().rho0();
    const label nClasses = deposits.nClasses();

    forAll(patches_.patches(), ri)
    {
        const label patchi = patches_.patches()[ri];
        if (patches_[ri].type() != snowPatchSettings::kind::snow)
        {
            continue;
        }

        const polyPatch& pp = bMesh[patchi];
        scalarField& tau = tauField.boundaryFieldRef()[patchi];
        tau = wallShearStress(patchi);
        const scalarField& mass =
            deposits.values(snowDeposits::mass, patchi);
        const vectorField& Cf = mesh.Cf().boundaryField()[patchi];
        const labelList& faceCells = pp.faceCells();

        forAll(pp, facei)
        {
            if (mass[facei] <= 0 || tau[facei] <= 0)
            {
                continue;
            }

            // The contact the grain met when it stuck: the same
            // temperature and (snow on snow) the same blend
            const label celli = faceCells[facei];
            const scalar Tc = contact_.temperature(ri, facei, T[celli]);
            scalar W, Estar;
            contact_.properties(ri, facei, Tc, W, Estar);

            for (label k = 0; k < nClasses; ++k)
            {
                const snowDeposits::grainClass g =
                    deposits.classOf(patchi, facei, k);
                if
                (
                    g.mass <= 0 || g.number <= 0
                 || !snowPhysics::removedByShear
                    (
                        0.5*g.d, tau[facei], W, Estar,
                        dGammaRatio_, slidingFriction_
                    )
                )
                {
                    continue;
                }

                deposits.removeClass(patchi, facei, k);
                deposits.counters().add(ri, snowPatchCounters::removed, g.mass);

                // Re-inject just off the face, inside its cell, with the
                // local flow velocity
                const vector C(mesh.C()[celli]);
                const scalar dist = mag(C - Cf[facei]);
                const scalar lambda = min
                (
                    scalar(0.5),
                    max(scalar(0.01), 0.5*g.d/max(dist, VSMALL))
                );
                const point pos(Cf[facei] + lambda*(C - Cf[facei]));

                typename CloudType::parcelType* pPtr =
                    new typename CloudType::parcelType(mesh, pos, celli);
                cloud.setParcelThermoProperties(*pPtr, 0);
                pPtr->rho() = rho;
                pPtr->d() = g.d;
                pPtr->U() = Uc[celli];
                pPtr->nParticle() = g.number;
                cloud.checkParcelProperties(*pPtr, 0, true);
                pPtr->typeId() = snowDeposits::resuspendedTypeId;
                cloud.addParticle(pPtr);
            }
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::SnowResuspension<CloudType>::SnowResuspension
(
    const dictionary& dict,
    CloudType& owner,
    snowDeposits& deposits,
    const snowContact& contact,
    const snowPatchSettingsList& patches,
    const snowTemperature& T,
    const word& UName
)
:
    CloudFunctionObject<CloudType>(dict, owner, typeName, typeName),
    deposits_(deposits),
    contact_(contact),
    patches_(patches),
    T_(T),
    UName_(UName),
    interval_(snowDict::readLabelAtLeast(dict, "interval", 1, 1)),

    // Thesis sect. 4.2: dgamma/gamma ~ 1 for ice (Gundlach et al. 2011)
    dGammaRatio_
    (
        snowDict::readBounded(dict, "dGammaRatio", 1, 0, snowDict::unbounded, true)
    ),
    slidingFriction_
    (
        snowDict::readBounded(dict, "ft", 0.3, 0, snowDict::unbounded, true)
    ),
    tauName_(owner.name() + ":snowWallShearStress")
{
    snowDict::checkKeywords
    (
        dict,
        wordList({"active", "interval", "dGammaRatio", "ft", "sizeClasses"})
    );

    const fvMesh& mesh = owner.mesh();
    if (!mesh.foundObject<volScalarField>(tauName_))
    {
        volScalarField* tauPtr = new volScalarField
        (
            IOobject
            (
                tauName_,
                mesh.time().timeName(),
                mesh,
                IOobject::NO_READ,
                IOobject::AUTO_WRITE
            ),
            mesh,
            dimensionedScalar(dimPressure, Zero)
        );
        tauPtr->store();
    }

    Info<< "    Snow resuspension: every " << interval_ << " step(s), size"
        << " classes with edges "
        << SnowResuspension<CloudType>::sizeClasses(dict.parent()) << " m"
        << nl << endl;
}


template<class CloudType>
Foam::SnowResuspension<CloudType>::SnowResuspension
(
    const SnowResuspension<CloudType>& sr
)
:
    CloudFunctionObject<CloudType>(sr),
    deposits_(sr.deposits_),
    contact_(sr.contact_),
    patches_(sr.patches_),
    T_(sr.T_),
    UName_(sr.UName_),
    interval_(sr.interval_),

    dGammaRatio_(sr.dGammaRatio_),
    slidingFriction_(sr.slidingFriction_),
    tauName_(sr.tauName_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::SnowResuspension<CloudType>::preEvolve(SNOWFOAM_CFO_EVOLVE_ARGS)
{
    if (this->owner().db().time().timeIndex() % interval_ == 0)
    {
        resuspend();
    }
}


// ************************************************************************* //
