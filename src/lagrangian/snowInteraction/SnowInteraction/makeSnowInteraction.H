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
    makeSnowInteraction(CloudType): registers the snowInteraction
    patch-interaction model for a kinematic cloud type, and the type names
    of the cloud function objects it adds to the cloud (SnowMassBalance,
    SnowResuspension, SnowMultiShot).  Used once per cloud type, each in a
    translation unit of its own (makePatchInteractionModelType declares a
    file-scope typedef).

\*---------------------------------------------------------------------------*/

#ifndef makeSnowInteraction_H
#define makeSnowInteraction_H

#include "SnowInteraction.H"
#include "SnowMassBalance.H"
#include "SnowResuspension.H"
#include "SnowMultiShot.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#define makeSnowInteraction(CloudType)                                         \
                                                                               \
    makePatchInteractionModelType(SnowInteraction, CloudType);                 \
    defineNamedTemplateTypeNameAndDebug                                        \
    (                                                                          \
        Foam::SnowMassBalance<kinematicCloudType>, 0                           \
    );                                                                         \
    defineNamedTemplateTypeNameAndDebug                                        \
    (                                                                          \
        Foam::SnowResuspension<kinematicCloudType>, 0                          \
    );                                                                         \
    defineNamedTemplateTypeNameAndDebug                                        \
    (                                                                          \
        Foam::SnowMultiShot<kinematicCloudType>, 0                             \
    );

#endif

// ************************************************************************* //
