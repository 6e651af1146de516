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
    Foam::snowImportanceSampling

Group
    grpLagrangianIntermediateInjectionSubModels

Description
    The size distribution and the importance sampling of snowInjection in
    grain size and in position: reads the dictionaries, builds the core's
    samplers (snowPhysics/snowSampling.hpp) and gives each parcel its
    diameter and its weight.

    - Size: d from a MASS distribution p(d) (fixedValue, uniform or
      RosinRammler, OpenFOAM's sizeDistribution syntax).  With
      sizeImportance, d is drawn from q ~ p w, w = (d/dRef)^beta or a
      table, mixed with p by the defensive fraction epsilon; the weight is
      p(d)/q(d) (SizeSampler).
    - Position: with positionImportance, a point is drawn from the focus
      (snowInjectionSource) with probability fraction, otherwise from the
      whole area; the weight is 1/(fraction A/A_F [in focus]
      + 1 - fraction) (FocusMixture).

    The weights have mean 1: the parcel mass is the nominal mass times
    their product.  Every entry is checked (FatalIOError naming it and the
    valid range or choices).

SourceFiles
    snowImportanceSampling.C

\*---------------------------------------------------------------------------*/

#ifndef snowImportanceSampling_H
#define snowImportanceSampling_H

#include "dictionary.H"
#include "snowSampling.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class snowInjectionSource;

/*---------------------------------------------------------------------------*\
                   Class snowImportanceSampling Declaration
\*---------------------------------------------------------------------------*/

class snowImportanceSampling
{
    // Private Data

        //- Position importance is on
        bool focusActive_;

        //- Focus area [m2]
        scalar focusArea_;

        //- The position mixture weights
        snowPhysics::sampling::FocusMixture focus_;

        //- The size sampler (plain or importance sampled)
        snowPhysics::sampling::SizeSampler sizeSampler_;


    // Private Member Functions

        //- Read the size distribution (OpenFOAM's dictionary syntax)
        static snowPhysics::sampling::SizeDistribution readSizeDistribution
        (
            const dictionary& dict
        );



public:

    // Static Member Functions

        //- Build the size sampler from sizeDistribution and sizeImportance
        //  (also used by snowConeInjection)
        static snowPhysics::sampling::SizeSampler readSizeSampler
        (
            const dictionary& dict
        );


    // Constructors

        //- Construct from the injection model's coefficients and its
        //  source (the areas of the position mixture)
        snowImportanceSampling
        (
            const dictionary& dict,
            const snowInjectionSource& source
        );


    // Member Functions

        //- Draw from the focus for the uniform number u in [0, 1)
        bool fromFocus(const scalar u) const
        {
            return focusActive_ && u < focus_.fraction();
        }

        //- Position weight of a point in or outside the focus (1 without
        //  position importance)
        scalar positionWeight(const bool inFocus) const
        {
            return focusActive_ ? focus_.weight(inFocus) : scalar(1);
        }

        //- The largest weight a parcel can carry: the larger position
        //  weight times the largest size weight
        scalar maxWeight() const
        {
            return
                max(positionWeight(true), positionWeight(false))
               *sizeSampler_.maxWeight();
        }

        //- Diameter [m] and size weight for the uniform number u in [0, 1)
        snowPhysics::sampling::SizeSampler::Sample size(const scalar u) const
        {
            return sizeSampler_.sample(u);
        }

        //- Write the importance sampling set-up (if any) to the log
        void writeInfo(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
