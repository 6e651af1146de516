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
    Foam::SnowImpactStats

Group
    grpLagrangianIntermediateFunctionObjects

Description
    Distribution of the impact speeds of a cloud on its walls, per patch
    (and optionally per parcel size class): the wall-normal speed
    V_n = (U - U_wall).n (n the face's outward normal, so V_n > 0 towards
    the wall) and the tangential speed V_t = |(U - U_wall) - V_n n| of every
    parcel that hits a selected patch, taken in the postPatch hook, i.e.
    before the patch-interaction model acts (the speed the wall model
    decides on).  Each impact is weighted by the parcel's mass
    (nParticle x mass, default), its number of particles (nParticle) or 1
    (parcels).  Parcels deposited without touching a face (interception of
    the snowCRW dispersion model) are not impacts and are not counted.

    Accumulated since the start of the case: the sums are stored in the
    cloud's output properties at write times and read back on a restart
    (also a serial restart of a parallel run, after reconstructPar); every
    number is reduced over the processors (Pstream), so a parallel run gives
    the serial totals.  Changing patches, classes, bins or weight between a
    run and its restart is a FatalError (the stored sums would not fit).

    Output, in postProcessing/lagrangian/<cloud>/<name>/:
    - <startTime>/impactStats.dat, every step, per patch (and class):
      impacts n, summed weight W, weighted mean and rms of V_n and V_t, and
      the standard error of each mean (sqrt(sum w^2 (v - mean)^2)/W, the
      impacts taken as independent);
    - <writeTime>/histograms.dat, at write times: per patch (and class) and
      component (normal, tangential) the bins [low, high) with the impacts
      and the weight in each and the weight fraction, plus the impacts
      below the first edge (low -inf) and at or above the last (high inf).

Usage
    \verbatim
    cloudFunctions
    {
        impactStats
        {
            type            snowImpactStats;
            patches         (body "wheel.*");   // optional: default every
                                                // wall patch
            normalBins      (0 0.01 0.1 1 10 100);  // increasing edges
            tangentialBins  (0 0.01 0.1 1 10 100);  // [m/s], >= 2 edges
            weight          mass;       // optional: mass (default),
                                        // particles or parcels
            diameters       (1e-4 5e-4);    // optional size classes [m]:
                                        // a parcel counts in the class
                                        // within 1 % of its diameter
        }
    }
    \endverbatim

SourceFiles
    SnowImpactStats.C

\*---------------------------------------------------------------------------*/

#ifndef SnowImpactStats_H
#define SnowImpactStats_H

#include "CloudFunctionObject.H"
#include "OFstream.H"
#include "snowFoamVersion.H"
#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class SnowImpactStats Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class SnowImpactStats
:
    public CloudFunctionObject<CloudType>
{
public:

    //- What an impact is weighted by
    enum weightType
    {
        massWeight,         //!< nParticle x mass [kg]
        particlesWeight,    //!< nParticle
        parcelsWeight       //!< 1
    };

    //- The moment sums of one slot (patch x class)
    enum moment
    {
        mCount,         //!< impacts
        mW,             //!< sum w
        mW2,            //!< sum w^2
        mVn,            //!< sum w vn
        mVn2,           //!< sum w vn^2
        mW2Vn,          //!< sum w^2 vn
        mW2Vn2,         //!< sum w^2 vn^2
        mVt,            //!< sum w vt
        mVt2,           //!< sum w vt^2
        mW2Vt,          //!< sum w^2 vt
        mW2Vt2,         //!< sum w^2 vt^2
        nMoments
    };


private:

    // Private Data

        //- Selected patches (mesh patch indices)
        labelList patchIDs_;

        //- Slot of each mesh patch (-1: not selected)
        labelList patchSlot_;

        //- Size classes [m] (empty: one class, every parcel)
        scalarList diameters_;

        //- Bin edges [m/s] of V_n and V_t
        scalarList normalBins_;
        scalarList tangentialBins_;

        //- The weight of an impact
        weightType weight_;

        //- Sums of this run on this processor, slot after slot
        scalarList local_;

        //- Global sums stored by the run this one restarts from
        scalarList stored_;

        //- Global sums at the last step (stored_ + reduced local_)
        scalarList total_;

        //- Time-series file (master)
        std::shared_ptr<OFstream> seriesFile_;


    // Private Member Functions

        //- The number of classes (at least 1)
        label nClasses() const
        {
            return max(diameters_.size(), label(1));
        }

        //- The values per slot: the moments and, for each component, the
        //  impacts then the weight of the bins plus below and above
        label slotSize() const
        {
            return
                nMoments
              + 2*(normalBins_.size() + 1)
              + 2*(tangentialBins_.size() + 1);
        }

        //- Offset of the histogram of component (0 normal, 1 tangential)
        //  in a slot
        label histOffset(const label component) const
        {
            return
                component == 0
              ? label(nMoments)
              : label(nMoments) + 2*(normalBins_.size() + 1);
        }

        //- The class of diameter d, -1 for none
        label sizeClass(const scalar d) const;

        //- The slot name: patch name, with _d<i> if there are classes
        word slotName(const label slot) const;

        //- A text that identifies the layout (patches, classes, bins,
        //  weight), stored with the sums
        string layout() const;

        //- Add v with weight w to the histogram at offset of slot s:
        //  bin 0 below the first edge, the last bin at or above the last
        static void addToHistogram
        (
            scalar* s,
            const scalarList& edges,
            const scalar v,
            const scalar w
        );


protected:

    //- Store the sums and write the histograms (write times)
    virtual void write() override;

    //- Write the sub-model's settings (the base's; not hidden)
    virtual void write(Ostream& os) const override
    {
        CloudSubModelBase<CloudType>::write(os);
    }


public:

    //- Runtime type information
    TypeName("snowImpactStats");


    // Constructors

        //- Construct from dictionary
        SnowImpactStats
        (
            const dictionary& dict,
            CloudType& owner,
            const word& modelName
        );

        //- Construct copy
        SnowImpactStats(const SnowImpactStats<CloudType>& is);

        //- Construct and return a clone
        virtual autoPtr<CloudFunctionObject<CloudType>> clone() const
            override
        {
            return autoPtr<CloudFunctionObject<CloudType>>
            (
                new SnowImpactStats<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~SnowImpactStats() = default;


    // Member Functions

        //- The global sums at the last step (stored + this run), slot
        //  after slot (for tests and other objects)
        const scalarList& totals() const
        {
            return total_;
        }

        //- Post-patch hook: book the impact on a selected patch
        virtual SNOWFOAM_CFO_HOOK_RETURN postPatch
        (
            const typename CloudType::parcelType& p,
            const polyPatch& pp,
            SNOWFOAM_CFO_HOOK_KEEP_ARGS
        ) override;

        //- Post-evolve hook: reduce and write the time series
        virtual void postEvolve(SNOWFOAM_CFO_EVOLVE_ARGS) override;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "SnowImpactStats.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
