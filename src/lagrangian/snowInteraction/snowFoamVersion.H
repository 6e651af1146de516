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
    The one place where the API differences between ESI OpenFOAM releases
    (v1912 .. v2506) are handled.  Every guard is keyed on the OPENFOAM
    macro, the release's API number, which wmake defines for every
    compilation (-DOPENFOAM=1912 for v1912, =2506 for v2506; the value is
    the release's META-INFO/api-info) and for the cpp pass over Make/files
    and Make/options.  Each guard names the first release that has the
    change (the first ESI tag containing it).

    Patch-interaction model (PatchInteractionModel<CloudType>):
    - SNOWFOAM_PIM_INFO_ARGS: parameter list of info().
        v1912 .. v2206: info(Ostream& os); from v2212: info() (logging
        through the sub-model's log switch, Log_).
    - SNOWFOAM_PIM_INFO_BEGIN: first statement of an info() override.
        From v2212 it calls CloudSubModelBase<CloudType>::info(), which sets
        the sub-model's log switch from the cloud (its logFrequency);
        before v2212 it does nothing.
    - SNOWFOAM_PIM_INFO_STREAM: the stream the per-step report goes to
        (an Ostream&).  Before v2212 the stream the cloud passes (Info);
        from v2212 Info if the log switch is on, else a null stream.  Files,
        stored totals and warnings do not depend on it.

    Cloud function object (CloudFunctionObject<CloudType>); these macros
    need the class template parameter to be called CloudType:
    - SNOWFOAM_CFO_EVOLVE_ARGS / SNOWFOAM_CFO_EVOLVE_PASS: parameter list
        and argument list of preEvolve() and postEvolve().
        v1912: preEvolve(); from v2006:
        preEvolve(const typename parcelType::trackingData& td).
    - SNOWFOAM_CFO_HOOK_RETURN, SNOWFOAM_CFO_HOOK_KEEP_ARGS,
      SNOWFOAM_CFO_HOOK_KEEP_PASS, SNOWFOAM_CFO_HOOK_KEEP(keep):
        return type, last parameter, last argument and the way to return
        "keep the particle?" of postMove(), postPatch() and postFace().
        v1912 .. v2306: void ...(..., bool& keepParticle), the hook sets
        keepParticle = false to remove the particle; from v2312:
        bool ...(..., const typename parcelType::trackingData& td), the hook
        returns false to remove it.
    - SNOWFOAM_HAS_CFO_BOOL_HOOKS (1 from v2312), for #if.

    Not guarded here, because the project handles them without a macro:
    PatchInteractionModel::postEvolve() (v2012, called every step after
    info(); snowInteraction does its per-step work in cloud function
    objects instead) and the UrMax keyword (v2012; read and honoured by
    snowInteraction itself in every release).

    Output files:
    - SNOWFOAM_OFSTREAM_APPEND_ARGS(path): constructor arguments of an
        OFstream that appends to path.  v1912 .. v2206:
        OFstream(path, format, version, compression, bool append); from
        v2212: OFstream(path, IOstreamOption, IOstreamOption::appendType)
        (v2406 renamed APPEND to APPEND_APP and keeps APPEND as an alias).

    Not a difference: dictionary::getOrDefault exists in v1912 already and
    is used directly (lookupOrDefault is deprecated from v2312).

    Verified: v1912 is built and tested (./Alltest); v2006, v2012, v2212,
    v2312, v2412 and v2506 are compile-checked against their headers by
    tests/compileCheck.

Usage
    \verbatim
    // A patch-interaction model
    virtual void info(SNOWFOAM_PIM_INFO_ARGS) override;

    template<class CloudType>
    void Foam::MyModel<CloudType>::info(SNOWFOAM_PIM_INFO_ARGS)
    {
        SNOWFOAM_PIM_INFO_BEGIN;
        Ostream& os = SNOWFOAM_PIM_INFO_STREAM;
        os  << "    My model: ..." << nl;
    }

    // A cloud function object
    virtual void preEvolve(SNOWFOAM_CFO_EVOLVE_ARGS) override;
    virtual SNOWFOAM_CFO_HOOK_RETURN postPatch
    (
        const typename CloudType::parcelType& p,
        const polyPatch& pp,
        SNOWFOAM_CFO_HOOK_KEEP_ARGS
    ) override;
    ...
    {
        SNOWFOAM_CFO_HOOK_KEEP(true);    // or false: remove the particle
    }

    // A file appended to
    OFstream os(SNOWFOAM_OFSTREAM_APPEND_ARGS(fileName));
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef snowFoamVersion_H
#define snowFoamVersion_H

#ifndef OPENFOAM
    #error "OPENFOAM (the ESI OpenFOAM API number) is not defined: snowFoam needs ESI OpenFOAM (openfoam.com) v1912 or newer, built with its wmake; the OpenFOAM Foundation line is not supported (see README.md)"
#endif

#if (OPENFOAM < 1912)
    #error "snowFoam needs ESI OpenFOAM v1912 or newer (OPENFOAM >= 1912)"
#endif

#include "messageStream.H"
#include "OFstream.H"

// * * * * * * * * * * * * * Patch-interaction model * * * * * * * * * * * * //

#if (OPENFOAM >= 2212)
    //- v2212: info() takes no stream; output through the log switch
    #define SNOWFOAM_PIM_INFO_ARGS
    #define SNOWFOAM_PIM_INFO_BEGIN                                           \
        Foam::CloudSubModelBase<CloudType>::info()
    #define SNOWFOAM_PIM_INFO_STREAM                                          \
        (this->log ? Foam::Info() : Foam::Snull)
#else
    //- v1912 .. v2206: info(Ostream& os), the cloud passes Info
    #define SNOWFOAM_PIM_INFO_ARGS Foam::Ostream& os
    #define SNOWFOAM_PIM_INFO_BEGIN static_cast<void>(0)
    #define SNOWFOAM_PIM_INFO_STREAM os
#endif

// * * * * * * * * * * * * * * Cloud function object * * * * * * * * * * * * //

#if (OPENFOAM >= 2006)
    //- v2006: preEvolve/postEvolve(const trackingData& td)
    #define SNOWFOAM_CFO_EVOLVE_ARGS                                          \
        const typename CloudType::parcelType::trackingData& td
    #define SNOWFOAM_CFO_EVOLVE_PASS td
#else
    #define SNOWFOAM_CFO_EVOLVE_ARGS
    #define SNOWFOAM_CFO_EVOLVE_PASS
#endif

#if (OPENFOAM >= 2312)
    //- v2312: postMove/postPatch/postFace return keepParticle, take td
    #define SNOWFOAM_HAS_CFO_BOOL_HOOKS 1
    #define SNOWFOAM_CFO_HOOK_RETURN bool
    #define SNOWFOAM_CFO_HOOK_KEEP_ARGS                                       \
        const typename CloudType::parcelType::trackingData& td
    #define SNOWFOAM_CFO_HOOK_KEEP_PASS td
    #define SNOWFOAM_CFO_HOOK_KEEP(keep) return (keep)
#else
    //- v1912 .. v2306: void hooks with a bool& keepParticle argument
    #define SNOWFOAM_HAS_CFO_BOOL_HOOKS 0
    #define SNOWFOAM_CFO_HOOK_RETURN void
    #define SNOWFOAM_CFO_HOOK_KEEP_ARGS bool& keepParticle
    #define SNOWFOAM_CFO_HOOK_KEEP_PASS keepParticle
    #define SNOWFOAM_CFO_HOOK_KEEP(keep)                                      \
        do { if (!(keep)) { keepParticle = false; } return; } while (false)
#endif


// * * * * * * * * * * * * * * * * Output files  * * * * * * * * * * * * * * //

#if (OPENFOAM >= 2212)
    //- v2212: OFstream(path, IOstreamOption, IOstreamOption::appendType)
    #define SNOWFOAM_OFSTREAM_APPEND_ARGS(path)                               \
        (path), Foam::IOstreamOption(), Foam::IOstreamOption::APPEND
#else
    //- v1912 .. v2206: OFstream(path, format, version, compression, append)
    #define SNOWFOAM_OFSTREAM_APPEND_ARGS(path)                               \
        (path), Foam::IOstream::ASCII, Foam::IOstream::currentVersion,        \
        Foam::IOstream::UNCOMPRESSED, true
#endif


#endif

// ************************************************************************* //
