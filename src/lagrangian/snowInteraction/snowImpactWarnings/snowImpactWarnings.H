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
    Foam::snowImpactWarnings

Group
    grpLagrangianIntermediatePatchInteractionSubModels

Description
    Warnings the snowInteraction model gives once per patch and kind:
    - an impact outside the range the regime map was derived for
      (snowPhysics::insideValidRange; docs/physics.md, "Validity range");
    - an agglomerate impact on a wall whose stick-energy ratio lambda is
      outside the range of the DEM study
      (snowPhysics::agglomerateLawExtrapolated).
    The tests are the core's; this class only remembers what was said.
    Indexed by the report index of snowPatchSettingsList.

SourceFiles
    snowImpactWarnings.C

\*---------------------------------------------------------------------------*/

#ifndef snowImpactWarnings_H
#define snowImpactWarnings_H

#include "wordList.H"
#include "boolList.H"
#include "snowPhysics.hpp"
#include "snowAgglomerate.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class snowImpactWarnings Declaration
\*---------------------------------------------------------------------------*/

class snowImpactWarnings
{
public:

    //- The kinds of warning
    enum kind : label { range, agglomerate, nKinds };


private:

    // Private Data

        //- Patch names, by report index
        wordList names_;

        //- [kind*nPatches + ri]: the warning was given
        boolList warned_;


    // Private Member Functions

        //- Give warning k for report index ri (the message's middle part)
        void warn(const kind k, const label ri, const string& what);


public:

    // Constructors

        //- Construct for the patches of the given names (report order)
        explicit snowImpactWarnings(const wordList& names = wordList());


    // Member Functions

        //- Check an impact of diameter d [m] at normal speed Vn [m/s]
        void checkImpact(const label ri, const scalar d, const scalar Vn)
        {
            if (!snowPhysics::insideValidRange(d, Vn) && !warned_[ri])
            {
                warnRange(ri, d, Vn);
            }
        }

        //- Check the stick-energy ratio lambda of an agglomerate impact
        void checkAgglomerate(const label ri, const scalar lambda)
        {
            if
            (
                !warned_[names_.size() + ri]
             && snowPhysics::agglomerateLawExtrapolated(lambda)
            )
            {
                warnAgglomerate(ri, lambda);
            }
        }

        //- The warnings (out of line)
        void warnRange(const label ri, const scalar d, const scalar Vn);
        void warnAgglomerate(const label ri, const scalar lambda);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
