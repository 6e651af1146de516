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
    Foam::snowDeposits

Group
    grpLagrangianIntermediatePatchInteractionSubModels

Description
    The snow deposit of a cloud on the wall faces: registered per-face
    fields (volScalarFields whose patch values hold the data; the internal
    field is zero), read back on restart (READ_IF_PRESENT) and written at
    write times (AUTO_WRITE) like any field of the case, so that paraFoam,
    reconstructPar, stock function objects (surfaceFieldValue on a patch)
    and the snow sensors find them by name:
    \verbatim
        <cloud>:snowMass             deposited mass, net of removal [kg]
        <cloud>:snowMassSqr          sum of the squared deposited parcel
                                     masses (their variance estimate) [kg2]
        <cloud>:snowMassMax          largest deposited parcel mass [kg]
        <cloud>:snowImpacts          parcel impacts [-]
        <cloud>:snowImpactMass       mass of the impacting parcels [kg]
        <cloud>:snowStuck            parcels stuck [-]
        <cloud>:snowMeanImpactSpeed  impact-weighted mean normal speed [m/s]
        <cloud>:snowMeanDiameter     mass-mean diameter of the deposit [m]
        <cloud>:snowRemoved          mass removed by the flow [kg]
        <cloud>:snowMelted           melt water: mass of the grains melted
                                     on a heated face [kg]
        <cloud>:snowMeltedSqr        sum of their squared masses [kg2]
        <cloud>:snowMeltedMax        largest melted parcel mass [kg]
        <cloud>:snowMeltedParcels    parcels melted [-]
        <cloud>:snowMeltHeat         heat the melting took (sensible and
                                     latent) [J]
        <cloud>:snowMeltHeatSqr      sum of the squared parcel heats [J2]
        <cloud>:snowMeltHeatMax      largest parcel heat [J]
        <cloud>:snowMassPerArea      snowMass/face area [kg/m2] (derived)
        <cloud>:snowCoverage         covered fraction of the face [-]
                                     (derived, the wall state)
        <cloud>:snowMeltHeatFlux     mean heat flux the face gave the snow
                                     since time 0: snowMeltHeat/(area x
                                     driving time) [W/m2] (derived)
    \endverbatim
    The melt fields (snowMelted ... snowMeltHeatFlux) are written only if
    a face of the deposit is heated (a wall temperature at or above the
    melting point); they are read back on restart in any case.
    With size classes (resuspension), per class k also
    <cloud>:snowMass_c<k> [kg], :snowNumber_c<k> [-] and :snowMassSqr_c<k>
    [kg2].

    The object registers itself as <cloud>:snowDeposits, so that code that
    does not own it (sensors, the VTK writer, the solver) finds it with
    snowDeposits::find.  Updates touch single faces and cost no
    allocation: the patch fields are addressed through pointers set once.

    Wall state (snow on snow, docs/physics.md): a face's deposit covers the
    fraction f = min(1, m''/m''_c) of it, m''_c = phi (2/3) rho d of one
    layer of grains of the deposit's mass-mean diameter d, or a fixed
    threshold per patch.

SourceFiles
    snowDeposits.C

\*---------------------------------------------------------------------------*/

#ifndef snowDeposits_H
#define snowDeposits_H

#include "regIOobject.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "PtrList.H"
#include "snowPhysics.hpp"
#include "snowStatistics.hpp"
#include "snowPatchCounters.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class snowDeposits Declaration
\*---------------------------------------------------------------------------*/

class snowDeposits
:
    public regIOobject
{
public:

    // Static Data

        //- The typeId of resuspended snow (SnowResuspension): a deposit's
        //  mass, already extrapolated, booked once when it lands again
        static constexpr label resuspendedTypeId = -2;


    //- The per-face quantities
    enum quantity : label
    {
        mass,
        massSqr,
        massMax,
        impacts,
        impactMass,
        stuck,
        meanImpactSpeed,
        meanDiameter,
        removed,
        melted,
        meltedSqr,
        meltedMax,
        meltedParcels,
        meltHeat,
        meltHeatSqr,
        meltHeatMax,
        massPerArea,
        coverage,
        meltHeatFlux,
        nQuantities
    };

    //- The first derived (not read) quantity
    static constexpr label firstDerived = massPerArea;

    //- Field name suffixes of the quantities ("snowMass", ...)
    static const wordList quantityNames;

    //- Settings of the deposit, given by the owning model
    struct settings
    {
        //- Patches that carry deposit fields (mesh patch indices)
        labelList patches;

        //- Grain density [kg/m3] (number of grains, monolayer mass)
        scalar rho = 917;

        //- Snow on snow (impacts meet the deposit by its coverage) on/off
        bool snowOnSnow = false;

        //- Area coverage of one layer of grains (snow on snow)
        scalar layerCoverage = 0.9069;

        //- Per mesh patch: fixed snow-on-snow threshold [kg/m2], <= 0:
        //  one layer of grains of the deposit's mass-mean diameter
        scalarList threshold;

        //- Size-class edges [m], increasing; empty: no size classes
        scalarList classEdges;

        //- Write the fields at write times
        bool write = true;

        //- Multi-shot (SnowMultiShot): driving time per tracking time
        //  F = shot/window (1: off), the spin-up [s] before the first
        //  window, and the wall state (coverage) frozen within a window
        scalar shotFactor = 1;
        scalar spinUp = 0;
        bool freezeWallState = false;

        //- A face of the deposit is heated (melts grains): the melt
        //  fields are written
        bool melting = false;

        //- Heat per kg [J/kg] of a representative melted grain (the
        //  coldest grain temperature): bounds a heat where nothing melted
        scalar meltHeatPerKg = 0;
    };

    //- The sums a deposit estimate is made of
    enum class sumKind : label
    {
        deposit,    //!< stuck parcels: snowStuck, snowMass, Sqr, Max
        melt,       //!< melt water: snowMeltedParcels, snowMelted, ...
        heat        //!< melt heat [J]: snowMeltedParcels, snowMeltHeat, ...
    };

    //- One size class of one face, as removed
    struct grainClass
    {
        scalar mass = 0;       //!< [kg]
        scalar number = 0;     //!< grains
        scalar massSqr = 0;    //!< [kg2]
        scalar d = 0;          //!< diameter from mass and number [m]
    };


private:

    // Private Data

        //- The mesh
        const fvMesh& mesh_;

        //- The settings
        const settings settings_;

        //- The fields of the quantities
        PtrList<volScalarField> fields_;

        //- Size classes: mass, number and squared mass per class
        PtrList<volScalarField> classMass_;
        PtrList<volScalarField> classNumber_;
        PtrList<volScalarField> classMassSqr_;

        //- [quantity][patchi]: the patch values (null: no deposit patch)
        List<List<scalarField*>> values_;

        //- Per-patch event counters (report index = index in patches())
        snowPatchCounters counters_;

        //- Largest physical parcel mass nParticle m [kg] seen on this
        //  processor: impacts, parcels in flight (the report), restart;
        //  of the parcels a deposit books F times (multi-shot)
        scalar parcelMassSeen_;

        //- The same of the parcels a deposit books once: resuspended snow
        //  (typeId -2, exposureFactor 1; its mass is already a deposit's,
        //  extrapolated)
        scalar parcelMassSeenOnce_;

        //- Largest parcel mass [kg] the injectors can make (global; 0:
        //  not known)
        scalar parcelMassBound_;

        //- Largest factor by which a cloud function object can raise a
        //  parcel's injected weight (SnowWeightWindows: the largest over
        //  the smallest region importance; 1: none)
        scalar weightFactorBound_;

        //- [class][patchi] for the class fields
        List<List<scalarField*>> classMassValues_;
        List<List<scalarField*>> classNumberValues_;
        List<List<scalarField*>> classMassSqrValues_;


    // Private Member Functions

        //- Dimensions of quantity q
        static dimensionSet dimensions(const quantity q);

        //- A field of the deposit, written if write
        autoPtr<volScalarField> newField
        (
            const word& name,
            const dimensionSet& dims,
            const bool read,
            const bool write
        ) const;

        //- Pointers to the patch values of fld
        List<scalarField*> patchValues(volScalarField& fld) const;

        //- Fill what a deposit written without some fields lacks
        void completeRestart(const wordList& missing);

        //- Update the derived quantities of a face (the coverage only if
        //  the wall state is not frozen, or if forced)
        inline void updateDerived
        (
            const label patchi,
            const label facei,
            const bool wallState = false
        );

        //- Size class of a grain of diameter d [m]
        inline label sizeClass(const scalar d) const;


public:

    //- Runtime type information
    TypeName("snowDeposits");


    // Constructors

        //- Construct for the cloud cloudName, reading the fields of the
        //  current time if present
        snowDeposits
        (
            const fvMesh& mesh,
            const word& cloudName,
            const settings& s
        );

        //- No copy construct
        snowDeposits(const snowDeposits&) = delete;

        //- No copy assignment
        void operator=(const snowDeposits&) = delete;


    //- Destructor
    virtual ~snowDeposits() = default;


    // Static Functions

        //- Registered name of the deposit of cloud cloudName
        static word objectName(const word& cloudName);

        //- Quantity q belongs to the melt water (melted ... meltHeatFlux)
        static bool meltQuantity(const quantity q);

        //- Create the deposit of cloud cloudName and store it in the
        //  registry (FatalError if the cloud has one: one snowInteraction
        //  model per cloud)
        static snowDeposits& New
        (
            const fvMesh& mesh,
            const word& cloudName,
            const settings& s
        );

        //- Read the optional snowOnSnow dictionary of the model's
        //  coefficients into s (active, coverage)
        static void readSnowOnSnow(const dictionary& coeffs, settings& s);

        //- The deposit of cloud cloudName in the registry (FatalError if
        //  absent: the cloud does not use the snowInteraction model)
        static const snowDeposits& find
        (
            const objectRegistry& obr,
            const word& cloudName
        );


    // Member Functions

        // Access

            //- The mesh
            const fvMesh& mesh() const { return mesh_; }

            //- The settings
            const settings& setup() const { return settings_; }

            //- Patches that carry deposits
            const labelList& patches() const { return settings_.patches; }

            //- The field of quantity q
            const volScalarField& field(const quantity q) const
            {
                return fields_[q];
            }

            //- Patch values of quantity q on mesh patch patchi
            const scalarField& values
            (
                const quantity q,
                const label patchi
            ) const
            {
                return *values_[q][patchi];
            }

            //- The per-patch event counters
            const snowPatchCounters& counters() const { return counters_; }
            snowPatchCounters& counters() { return counters_; }

            //- The largest parcel mass [kg] seen on this processor (of the
            //  parcels booked F times)
            scalar parcelMassSeen() const { return parcelMassSeen_; }

            //- The largest parcel mass [kg] seen on this processor of the
            //  parcels booked once (resuspended snow)
            scalar parcelMassSeenOnce() const { return parcelMassSeenOnce_; }

            //- Note a parcel of physical mass dm [kg] (nParticle m) and
            //  typeId (-2: resuspended snow, booked once)
            void noteParcel(const scalar dm, const label typeId)
            {
                scalar& seen =
                    typeId == resuspendedTypeId
                  ? parcelMassSeenOnce_ : parcelMassSeen_;
                seen = max(seen, dm);
            }

            //- Note the largest parcel mass [kg] an injector can make
            //  (global, the same on every processor)
            void noteParcelBound(const scalar m)
            {
                parcelMassBound_ = max(parcelMassBound_, m);
            }

            //- Note the largest factor f >= 1 by which a parcel's weight
            //  can grow after injection (weight windows); the injectors'
            //  bound is multiplied by it (global, the same everywhere)
            void noteWeightFactorBound(const scalar f)
            {
                weightFactorBound_ = max(weightFactorBound_, f);
            }

            //- Number of size classes (0: none)
            label nClasses() const { return classMass_.size(); }

            //- Covered fraction f of a face, [0, 1]
            inline scalar coverageOf
            (
                const label patchi,
                const label facei
            ) const
            {
                return (*values_[coverage][patchi])[facei];
            }


        // Exposure (multi-shot)

            //- The factor a deposit booked at time t [s] by a parcel of
            //  type typeId is counted with: F after the spin-up, 1 before
            //  and for resuspended snow (typeId -2), which is driving mass
            //  already
            inline scalar exposureFactor
            (
                const scalar t,
                const label typeId
            ) const
            {
                return
                    (t > settings_.spinUp && typeId != resuspendedTypeId)
                  ? settings_.shotFactor : scalar(1);
            }

            //- Driving time [s] at tracking time t [s]
            scalar drivingTime(const scalar t) const
            {
                return
                    t <= settings_.spinUp
                  ? t
                  : settings_.spinUp + settings_.shotFactor*(t - settings_.spinUp);
            }

            //- Recompute the wall state (coverage) of every face
            void refreshWallState();

            //- Recompute the mean heat flux of every face at time t [s]:
            //  snowMeltHeat/(area x drivingTime(t)) (0 at driving time 0)
            void refreshHeatFlux(const scalar t);


        // Updates (single faces; no allocation)

            //- An impact of a parcel of mass dm at normal speed Vn
            //  (typeId: the parcel's, -2 for resuspended snow)
            inline void addImpact
            (
                const label patchi,
                const label facei,
                const scalar Vn,
                const scalar dm,
                const label typeId
            );

            //- A parcel of mass dm [kg] (nParticle grains of diameter d)
            //  stays on the face
            inline void addDeposit
            (
                const label patchi,
                const label facei,
                const scalar dm,
                const scalar d,
                const scalar nParticle
            );

            //- A parcel of mass dm [kg] melts on the face, taking the heat
            //  dq [J]
            inline void addMelt
            (
                const label patchi,
                const label facei,
                const scalar dm,
                const scalar dq
            );

            //- Take size class k off a face (it is booked as removed);
            //  returns what was taken
            grainClass removeClass
            (
                const label patchi,
                const label facei,
                const label k
            );

            //- Size class k of a face
            grainClass classOf
            (
                const label patchi,
                const label facei,
                const label k
            ) const;


        // Global sums

            //- Sum of quantity q over the faces of mesh patch patchi, over
            //  all processors
            scalar sum(const quantity q, const label patchi) const;

            //- Add the sums of kind k of the given faces (nullptr: every
            //  face) of mesh patch patchi to s (this processor only: the
            //  estimates reduce them)
            void addSums
            (
                const sumKind k,
                const label patchi,
                const labelUList* faces,
                snowPhysics::statistics::DepositSums& s
            ) const;

            //- The largest contribution w_M [kg] (heat: [J]) one parcel can
            //  make to a sum of kind k: the multi-shot factor F times the
            //  largest parcel mass seen or possible of the parcels booked F
            //  times, or the largest resuspended parcel seen (booked once),
            //  whichever is larger (global; 0 if no parcel was ever present
            //  or injected: nothing can deposit)
            scalar largestContribution(const sumKind k) const;

            //- The same for given global largest parcel masses seen
            //  (reduced by the caller)
            scalar largestContribution
            (
                const sumKind k,
                const scalar parcelMassSeenGlobal,
                const scalar parcelMassSeenOnceGlobal
            ) const;

            //- Restore the largest parcel masses seen (a restart)
            void restoreParcelMassSeen(const scalar m, const scalar mOnce)
            {
                parcelMassSeen_ = max(parcelMassSeen_, m);
                parcelMassSeenOnce_ = max(parcelMassSeenOnce_, mOnce);
            }

            //- The estimates of the local sums (reduced here, one
            //  reduction) with their intervals, upper ends and empty-deposit
            //  bounds built with w_M of kind kinds[i] for sums[i]
            //  (docs/physics.md): several kinds in one call (a sensor's
            //  deposit, melt water and heat); names[i] names sums[i] in the
            //  FatalError for inconsistent sums; the reduction also sums the
            //  local values add over the processors (nullptr: none)
            List<snowPhysics::statistics::Estimate> estimates
            (
                List<snowPhysics::statistics::DepositSums>& sums,
                const UList<sumKind>& kinds,
                const UList<string>& names,
                scalarList* add = nullptr
            ) const;

            //- The estimates of whole mesh patches for each of kinds
            //  (names: "patch <name>"), kind by kind: that of kinds[k] on
            //  patches[i] at k*patches.size() + i; one reduction
            List<snowPhysics::statistics::Estimate> patchEstimates
            (
                const UList<sumKind>& kinds,
                const labelUList& patches
            ) const;

            //- Reduce deposit sums over processors (n, mass, squared mass
            //  add; the largest parcel is the maximum)
            static void reduceSums
            (
                UList<snowPhysics::statistics::DepositSums>& sums
            );

            //- The same, also summing the values add and taking the
            //  maximum of the values big over the processors (nullptr:
            //  none), in the same two combine operations
            static void reduceSums
            (
                UList<snowPhysics::statistics::DepositSums>& sums,
                scalarList* add,
                scalarList* big
            );


        // I-O

            //- The fields are written by the registry: nothing to write
            virtual bool writeData(Ostream&) const override
            {
                return true;
            }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "snowDepositsI.H"

#endif

// ************************************************************************* //
