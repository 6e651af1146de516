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
    Foam::SnowResuspension

Group
    grpLagrangianIntermediateFunctionObjects

Description
    Aerodynamic removal (resuspension) of the snow deposited by the
    snowInteraction model: at the start of every \c interval-th step (by
    time index, so a restart keeps the rhythm of an uninterrupted run) the
    deposit of each face of a snow patch, kept in size classes, is compared
    class by class with the load of the local wall shear stress
    tau_w = rho nuEff |(I - nn).dU/dn| (O'Neill 1968 drag and torque on a
    sphere at a wall) against the JKR rolling resistance (4.11) and the
    adhesive sliding resistance (2.21), with the contact the impacts meet
    (snowContact: the contact temperature of the rule, snow on snow
    included).  Where the flow wins, the class
    leaves the wall as a new parcel just off the face, inside the face's
    cell, with the cell's flow velocity and typeId -2; it is booked as
    removed per face (<cloud>:snowRemoved) and per patch.  The wall shear
    stress is written as <cloud>:snowWallShearStress.  With multiShot the
    removal acts at its interval within the tracking windows too: it is a
    fast process (a grain the flow can lift does not stay for a shot), part
    of the net deposition a window measures.

    A cloud function object that the snowInteraction model adds to the
    cloud's list when \c resuspension is active (it is not selected in
    cloudFunctions): the cloud calls it at the start of every step, in every
    kinematic-cloud solver whose turbulence model is registered under the
    standard name (snowParcelFoam, uncoupledKinematicParcelFoam, ...).

Usage
    In snowInteractionCoeffs:
    \verbatim
        resuspension
        {
            active       true;
            interval     1;          // every N steps, >= 1
            dGammaRatio  1;          // adhesion hysteresis, thesis 4.2
            ft           0.3;        // sliding friction (2.21)
            sizeClasses  (30e-6 60e-6 120e-6 250e-6 500e-6); // edges [m]
        }
    \endverbatim

SourceFiles
    SnowResuspension.C

\*---------------------------------------------------------------------------*/

#ifndef SnowResuspension_H
#define SnowResuspension_H

#include "CloudFunctionObject.H"
#include "volFields.H"
#include "snowContact.H"
#include "snowTemperature.H"
#include "snowFoamVersion.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class SnowResuspension Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class SnowResuspension
:
    public CloudFunctionObject<CloudType>
{
    // Private Data

        //- The deposit of the cloud
        snowDeposits& deposits_;

        //- The contact met on a face (the model's)
        const snowContact& contact_;

        //- The patch settings (the model's)
        const snowPatchSettingsList& patches_;

        //- The grain temperature (the model's)
        const snowTemperature& T_;

        //- Name of the carrier velocity field
        word UName_;

        //- Evaluate every interval-th time step (by time index)
        label interval_;

        //- Adhesion hysteresis dgamma/gamma (thesis sect. 4.2: 1 for ice)
        scalar dGammaRatio_;

        //- Sliding friction coefficient f_t of (2.21)
        scalar slidingFriction_;

        //- Name of the wall shear stress field (owned by the registry)
        word tauName_;


    // Private Member Functions

        //- Wall shear stress magnitude [Pa] per face of mesh patch patchi
        tmp<scalarField> wallShearStress(const label patchi) const;

        //- Remove what the flow can lift, re-inject it
        void resuspend();


public:

    //- Runtime type information
    TypeName("snowResuspension");


    // Static Functions

        //- True if the coefficients switch resuspension on
        static bool enabled(const dictionary& coeffs);

        //- The size-class edges [m] of the deposit: those of an active
        //  resuspension dictionary (checked), else none
        static scalarList sizeClasses(const dictionary& coeffs);


    // Constructors

        //- Construct from the resuspension dictionary, the cloud and the
        //  parts of the snowInteraction model it reads (which live as long
        //  as the cloud)
        SnowResuspension
        (
            const dictionary& dict,
            CloudType& owner,
            snowDeposits& deposits,
            const snowContact& contact,
            const snowPatchSettingsList& patches,
            const snowTemperature& T,
            const word& UName
        );

        //- Construct copy
        SnowResuspension(const SnowResuspension<CloudType>& sr);

        //- Construct and return a clone
        virtual autoPtr<CloudFunctionObject<CloudType>> clone() const
            override
        {
            return autoPtr<CloudFunctionObject<CloudType>>
            (
                new SnowResuspension<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~SnowResuspension() = default;


    // Member Functions

        //- Pre-evolve hook: removal at the start of every interval-th step
        virtual void preEvolve(SNOWFOAM_CFO_EVOLVE_ARGS) override;

        //- Post-evolve hook: nothing to write (the fields are registered)
        virtual void postEvolve(SNOWFOAM_CFO_EVOLVE_ARGS) override
        {}
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "SnowResuspension.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
