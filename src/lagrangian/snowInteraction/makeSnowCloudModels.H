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

Description
    makeSnowCloudModels(CloudType): registers, for a kinematic cloud type,
    the cloud sub-models of snowFoam other than the wall model:
    - the injection models snowInjection (SnowInjection) and
      snowConeInjection (SnowConeInjection: coneInjection with defensive
      size importance);
    - the near-wall dispersion model snowCRW (SnowDispersionCRW) and the
      type name of the function object it adds to the cloud
      (SnowCRWTracking);
    - the cloud function objects a case selects in cloudFunctions:
      snowDispersionStats, snowParcelWork, snowImpactStats and
      snowWeightWindows (SnowWeightWindows: splitting and roulette by
      region).
    Used once per cloud type, each in a translation unit of its own (the
    make*Type macros declare a file-scope typedef).

\*---------------------------------------------------------------------------*/

#ifndef makeSnowCloudModels_H
#define makeSnowCloudModels_H

#include "SnowInjection.H"
#include "SnowConeInjection.H"
#include "SnowDispersionCRW.H"
#include "SnowCRWTracking.H"
#include "SnowDispersionStats.H"
#include "SnowParcelWork.H"
#include "SnowWeightWindows.H"
#include "SnowImpactStats.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#define makeSnowCloudModels(CloudType)                                         \
                                                                               \
    makeInjectionModelType(SnowInjection, CloudType);                          \
    makeInjectionModelType(SnowConeInjection, CloudType);                      \
    makeDispersionModelType(SnowDispersionCRW, CloudType);                     \
    makeCloudFunctionObjectType(SnowDispersionStats, CloudType);               \
    makeCloudFunctionObjectType(SnowParcelWork, CloudType);                    \
    makeCloudFunctionObjectType(SnowWeightWindows, CloudType);                 \
    makeCloudFunctionObjectType(SnowImpactStats, CloudType);                   \
    defineNamedTemplateTypeNameAndDebug                                        \
    (                                                                          \
        Foam::SnowCRWTracking<kinematicCloudType>, 0                           \
    );

#endif

// ************************************************************************* //
