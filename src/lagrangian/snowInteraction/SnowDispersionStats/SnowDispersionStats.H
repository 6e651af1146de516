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
    Foam::SnowDispersionStats

Group
    grpLagrangianIntermediateFunctionObjects

Description
    Deposition-rate and well-mixedness statistics of a cloud by parcel size
    class, for the turbulent-deposition benchmark (tests/cases/
    channelDeposition) and any dispersion model:
    - every step, per class, the number of airborne (active) parcels and of
      all parcels of the class in the cloud (airborne + stuck; removed
      parcels are not counted): airborne.dat;
    - at write times, per class, the number of airborne parcels in each
      band of y+ = y u_tau/nu (y: distance to the nearest wall, u_tau: its
      friction velocity, snowNearWall): yPlusBands.dat.
    A parcel belongs to the class whose diameter is within 1 % of its own;
    others are not counted.  Files in postProcessing/lagrangian/<cloud>/
    <name>/<startTime>/.

Usage
    \verbatim
    cloudFunctions
    {
        depositionStats
        {
            type        snowDispersionStats;
            diameters   (7.4e-6 23.3e-6);     // classes [m], > 0
            yPlusBands  (0 5 15 40 100 210);  // increasing band edges, >= 0
        }
    }
    \endverbatim

SourceFiles
    SnowDispersionStats.C

\*---------------------------------------------------------------------------*/

#ifndef SnowDispersionStats_H
#define SnowDispersionStats_H

#include "CloudFunctionObject.H"
#include "OFstream.H"
#include "snowNearWall.H"
#include "snowFoamVersion.H"
#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class SnowDispersionStats Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class SnowDispersionStats
:
    public CloudFunctionObject<CloudType>
{
    // Private Data

        //- Class diameters [m]
        scalarList diameters_;

        //- y+ band edges
        scalarList bands_;

        //- Wall distance and friction velocity (shared by clones)
        std::shared_ptr<snowNearWall> wall_;

        //- Output files (master)
        std::shared_ptr<OFstream> airborneFile_;
        std::shared_ptr<OFstream> bandsFile_;


    // Private Member Functions

        //- The class of diameter d, -1 for none
        label sizeClass(const scalar d) const;


protected:

    //- The y+ band counts (write times)
    virtual void write() override;

    //- Write the sub-model's settings (the base's; not hidden)
    virtual void write(Ostream& os) const override
    {
        CloudSubModelBase<CloudType>::write(os);
    }


public:

    //- Runtime type information
    TypeName("snowDispersionStats");


    // Constructors

        //- Construct from dictionary
        SnowDispersionStats
        (
            const dictionary& dict,
            CloudType& owner,
            const word& modelName
        );

        //- Construct copy
        SnowDispersionStats(const SnowDispersionStats<CloudType>& ds);

        //- Construct and return a clone
        virtual autoPtr<CloudFunctionObject<CloudType>> clone() const
            override
        {
            return autoPtr<CloudFunctionObject<CloudType>>
            (
                new SnowDispersionStats<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~SnowDispersionStats() = default;


    // Member Functions

        //- Post-evolve hook: the airborne counts of the step
        virtual void postEvolve(SNOWFOAM_CFO_EVOLVE_ARGS) override;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "SnowDispersionStats.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
