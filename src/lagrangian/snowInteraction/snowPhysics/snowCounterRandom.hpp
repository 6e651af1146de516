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

Namespace
    snowPhysics::sampling

Description
    A counter-based random stream for common random numbers (issue 23):
    the numbers of one stream are a pure function of its key (a seed and
    up to four integers, e.g. the parcel's origProc, origId and its step
    count), not of how many numbers other parcels drew before.  Two runs
    that differ only in the wall model then give a parcel the same
    turbulent kicks at its n-th step, whatever happened to the other
    parcels, so that the difference of their deposits has a much smaller
    variance than that of independent runs (the paired comparison of
    bin/snowRiskMap).

    The key is mixed by the splitmix64 finaliser (Steele, Lea & Flood
    2014, "Fast splittable pseudorandom number generators", OOPSLA); the
    i-th uniform of a stream is the finaliser of key + i times the golden
    gamma (the splitmix64 sequence started at the key), its top 53 bits
    mapped into (0, 1).  Normals by the ziggurat method (Marsaglia &
    Tsang 2000, "The ziggurat method for generating random variables",
    J. Stat. Softw. 5(8)) with 128 layers, in the form of Doornik 2005
    ("An improved ziggurat method to generate normal random samples"):
    the layer from the low 7 bits of one 64-bit number, the signed
    abscissa from its top 53 bits (disjoint bits, so that the layer and
    the value are independent, Doornik's correction), the base layer's
    tail by Marsaglia's 1964 method.  About 99 % of the normals cost one
    64-bit hash and a multiplication (no log, sqrt or sin/cos: the
    Box-Muller transform used before took about 13 % of a snowCRW run
    on the vehicle, perf, docs/validation.md); the layer tables are built
    once, at the library's load.  No state beyond the key and a counter,
    no allocation: cheap to construct per parcel step.

SourceFiles
    snowCounterRandom.cpp

\*---------------------------------------------------------------------------*/

#ifndef snowCounterRandom_hpp
#define snowCounterRandom_hpp

#include <cstdint>

namespace snowPhysics
{
namespace sampling
{

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- The random stream of one key (counter-based: a pure function of the key)
class CounterRandom
{
    //- The mixed key: the start of the stream's splitmix64 sequence
    std::uint64_t key_;

    //- 64-bit numbers drawn so far
    std::uint64_t n_;

    //- The next 64-bit number of the stream
    std::uint64_t next64();

    //- The tail beyond r of the ziggurat's base layer (Marsaglia 1964),
    //  negative if negative
    double normalTail(double r, bool negative);

public:

    //- The stream of key (seed, a, b, c, d)
    CounterRandom
    (
        long long seed,
        long long a = 0,
        long long b = 0,
        long long c = 0,
        long long d = 0
    );

    //- The next uniform number in the open interval (0, 1)
    double uniform01();

    //- The next standard normal number (mean 0, variance 1; ziggurat)
    double gaussNormal();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace sampling
} // End namespace snowPhysics

#endif

// ************************************************************************* //
