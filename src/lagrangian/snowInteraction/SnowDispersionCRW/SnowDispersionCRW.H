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
    Foam::SnowDispersionCRW

Group
    grpLagrangianIntermediateDispersionSubModels

Description
    Near-wall continuous random walk (CRW) dispersion model for RAS
    turbulence: the fluid velocity fluctuation seen by a parcel follows a
    normalised Langevin equation with a drift correction (Iliopoulos &
    Hanratty 1999; Bocksell & Loth 2006; Dehbi 2008), so that tracers stay
    well mixed in inhomogeneous turbulence, with anisotropic near-wall rms
    velocities and Lagrangian time scales as functions of the parcel's y+
    from channel-flow DNS fits (Dehbi 2008; Kallio & Reeks 1989), blended
    into the isotropic RANS values sqrt(2k/3) and C_L k/epsilon away from
    walls, optionally (inertialDrift) the drift reduced by
    1/(1 + tau_p/T_L) for inertial parcels (measured on the channel: V+ at
    tau+ 30 0.16 -> 0.20, no effect at tau+ 3), and (optional, beta > 0) Csanady's crossing-trajectory
    correction of the time scale, with u' = sqrt(2k/3) of the local rms
    velocities.  beta defaults to 0: on the channel benchmark (docs/
    validation.md) beta = 1 lowers V+ at tau+ 30 from 0.14 (in the
    correlation band 0.13-0.18) to 0.056, because the near-wall streamwise
    slip of inertial parcels shortens their wall-normal time scale; the
    DNS-fit CRW models this one follows (Dehbi 2008) have no such term.
    Use it for slip driven by gravity.
    flatness (default 3, the Gaussian model; valid range [3, 30.7]): the
    flatness of the wall-normal velocity seen, through Thomson's (1987)
    well-mixed model with a Hermite (Winterstein 1988) pdf, in the
    normalised variable z (u = sigma_n c (z + h z^3); explicit Euler
    step; snowPhysics/snowDispersion.hpp).  The near-wall wall-normal
    velocity of channel DNS has flatness 12 at y+ 5 and 3.8 at y+ 30
    (Moser, Kim & Mansour 1999); a Gaussian velocity seen deposits almost
    nothing at tau+ 1-3 (docs/validation.md, h24).
    The equations and their sources are in snowPhysics/snowDispersion.hpp.

    The parcel's y+ = y u_tau/nu uses its distance to the nearest wall and
    that wall face's friction velocity from the turbulence model's wall
    shear stress (snowNearWall), so the model works on wall-resolved and
    wall-function meshes alike.  Components: wall-normal (n, from the wall
    into the fluid), streamwise (the mean velocity's direction tangential
    to the wall) and spanwise (n x streamwise).

    Interception (on by default): a parcel whose centre comes within d/2
    of a wall while moving towards it touches the wall with its surface.
    Its centre is then carried the rest of the way to the nearest wall
    face along the wall normal (a tracking step of zero time; tracking
    stops at the first boundary face), and the cloud's tracking loop hands
    it to the patch-interaction model on that face (hitFace after
    postMove): snowInteraction decides stick or rebound with the parcel's
    velocity and books the deposit on that face, so the mass balance and
    the per-face deposits include intercepted grains.  The model counts
    them (log line "snowCRW: intercepted parcels").

    The Langevin step needs the parcel's position and diameter, which
    DispersionModel::update does not get: the model adds a cloud function
    object (SnowCRWTracking) to the cloud's list that advances the velocity
    seen at the end of every tracking sub-step (postMove) and checks
    interception; update() returns the carrier velocity plus that
    fluctuation.  A new parcel (tTurb = 0) starts with a fluctuation drawn
    from the local statistics at its cell centre.

    The carrier fields the model needs per cell (k, epsilon, nu,
    grad sqrt(2k/3), the wall friction velocity and the streamwise and
    spanwise directions) are computed once and
    again only when U, k or nu was modified (their event numbers), every
    step if one of them is computed on request, and on a changing mesh:
    once for a frozen flow, every step for a solved or replayed one (the
    log line "carrier fields computed N times").

    stock true reproduces OpenFOAM's stochasticDispersionRAS exactly (it
    calls it), for comparisons on one case; no interception then.

    Random numbers (common random numbers, issue 23): not the cloud's
    shared rndGen but a counter-based stream per parcel and step
    (snowPhysics::sampling::CounterRandom), keyed on seed, the parcel's
    origProc and origId and its step count (kept in tTurb: 1 after the
    initial draw, +1 per Langevin step).  Two runs that differ only in the
    wall model give a parcel the same kicks at its n-th step, so their
    deposits differ by less than those of independent runs (different
    seeds).  The initial fluctuation of a new parcel (drawn in update(),
    which does not see the parcel) is keyed on seed, the time index, the
    processor and the parcel's rank among the new parcels of the step.

Usage
    \verbatim
    subModels
    {
        dispersionModel snowCRW;

        snowCRWCoeffs                // optional, defaults shown
        {
            stock        false;      // true: stochasticDispersionRAS
            interception true;       // a parcel whose centre comes
                                     // within d/2 of a wall hits the
                                     // nearest wall face (decided and
                                     // booked by the wall model)
            yPlusInner   100;        // near-wall fits below
            yPlusOuter   200;        // RANS above (the fits end at 200)
            CL           0.3;        // T_L = C_L k/epsilon (RANS)
            beta         0;          // crossing trajectories, >= 0
            inertialDrift false;     // true: drift x 1/(1 + tau_p/T_L)
            seed         1;          // integer >= 0: the random streams
        }
    }
    \endverbatim

    Needs a RAS or LES turbulence model giving k and epsilon or omega, and
    a wall patch (not in stock mode): FatalError otherwise.

SourceFiles
    SnowDispersionCRW.C

\*---------------------------------------------------------------------------*/

#ifndef SnowDispersionCRW_H
#define SnowDispersionCRW_H

#include "DispersionRASModel.H"
#include "StochasticDispersionRAS.H"
#include "snowNearWall.H"
#include "snowDispersion.hpp"
#include "snowCounterRandom.hpp"
#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class turbulenceModel;

/*---------------------------------------------------------------------------*\
                      Class SnowDispersionCRW Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class SnowDispersionCRW
:
    public DispersionRASModel<CloudType>
{
public:

    typedef typename CloudType::parcelType parcelType;


private:

    // Private Data

        //- Reproduce stochasticDispersionRAS
        bool stock_;

        //- Hand parcels whose centre comes within d/2 of a wall to the
        //  patch-interaction model on the nearest wall face
        bool interception_;

        //- Crossing-trajectory coefficient beta
        scalar beta_;

        //- Reduce the drift by 1/(1 + St) for inertial parcels
        bool inertialDrift_;

        //- Flatness of the wall-normal velocity seen (3: Gaussian)
        scalar flatness_;

        //- Its Hermite transform (h = 0 for flatness 3)
        snowPhysics::dispersion::HermiteTransform hermite_;

        //- Blend of the near-wall fits and the RANS values
        snowPhysics::dispersion::BlendParameters blend_;

        //- The stock model (stock mode)
        autoPtr<StochasticDispersionRAS<CloudType>> stockModel_;

        //- Wall distance, normal and friction velocity (shared by clones)
        std::shared_ptr<snowNearWall> wall_;

        //- The turbulence model (set by cacheFields)
        const turbulenceModel* turb_;

        //- Cached carrier fields of the cells, refreshed by cacheFields
        //  only when the carrier changed (see carrierEvents): turbulent
        //  kinetic energy k [m2/s2], its dissipation rate epsilon [m2/s3],
        //  the kinematic viscosity [m2/s] and grad sqrt(2k/3) [1/s]
        scalarField k_;
        scalarField epsilon_;
        scalarField nu_;
        vectorField gradSigmaRans_;

        //- Cached streamwise and spanwise unit directions of the cells
        //  (the mean velocity's direction tangential to the wall, and
        //  n x that), refreshed with the carrier fields
        vectorField streamwise_;
        vectorField spanwise_;

        //- Event numbers of U, k and nu when the cache was filled (-1: a
        //  computed field, which has none; the cache is then refreshed
        //  every step)
        FixedList<label, 3> cachedEvents_;

        //- Times the carrier fields were computed (1 for a frozen flow)
        label nCarrierUpdates_;

        //- Intercepted parcels (handed to the wall model) and their mass
        //  [kg], this processor
        label nIntercepted_;
        scalar massIntercepted_;

        //- Seed of the per-parcel random streams
        label seed_;

        //- New parcels given an initial fluctuation in time step
        //  newTimeIndex_ (the key of their streams)
        label nNew_;
        label newTimeIndex_;


    // Private Member Functions

        //- The local turbulence at wall distance y in cell celli
        snowPhysics::dispersion::LocalTurbulence local
        (
            const scalar y,
            const label celli
        ) const;

        //- Streamwise and spanwise directions of a cell with carrier
        //  velocity Uc and wall normal n (fills the cache)
        static void frame
        (
            const vector& Uc,
            const vector& n,
            vector& es,
            vector& ew
        );

        //- The cached streamwise and spanwise directions of cell celli
        void frame(const label celli, vector& es, vector& ew) const
        {
            es = streamwise_[celli];
            ew = spanwise_[celli];
        }

        //- The turbulence model or FatalError naming the model
        const turbulenceModel& turbulence() const;

        //- Event numbers of the carrier's U, k and nu (regIOobject::
        //  eventNo, advanced whenever a field is modified); -1 for a field
        //  the turbulence model computes on request
        FixedList<label, 3> carrierEvents() const;


public:

    //- Runtime type information
    TypeName("snowCRW");


    // Constructors

        //- Construct from the cloud's sub-models dictionary
        SnowDispersionCRW(const dictionary& dict, CloudType& owner);

        //- Construct copy
        SnowDispersionCRW(const SnowDispersionCRW<CloudType>& dm);

        //- Construct and return a clone
        virtual autoPtr<DispersionModel<CloudType>> clone() const override
        {
            return autoPtr<DispersionModel<CloudType>>
            (
                new SnowDispersionCRW<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~SnowDispersionCRW() = default;


    // Member Functions

        //- Stock (stochasticDispersionRAS) mode
        bool stock() const
        {
            return stock_;
        }

        //- Cache (store true) or release the carrier fields
        virtual void cacheFields(const bool store) override;

        //- The carrier velocity seen: Uc + UTurb
        virtual vector update
        (
            const scalar dt,
            const label celli,
            const vector& U,
            const vector& Uc,
            vector& UTurb,
            scalar& tTurb
        ) override;

        //- Advance the fluctuation seen by parcel p over the sub-step dt
        //  that ended at its position (it started at position0); returns
        //  true if the parcel was intercepted by a wall
        bool step(parcelType& p, const scalar dt, const point& position0);

        //- Intercepted parcels and mass [kg], global
        void intercepted(label& n, scalar& mass) const;

        //- Times the cached carrier fields were computed
        label nCarrierUpdates() const
        {
            return nCarrierUpdates_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "SnowDispersionCRW.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
