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

\*---------------------------------------------------------------------------*/

#include "snowCounterRandom.hpp"
#include <cmath>

namespace snowPhysics
{
namespace sampling
{

namespace
{

//- The splitmix64 golden gamma (Steele, Lea & Flood 2014)
constexpr std::uint64_t golden = 0x9e3779b97f4a7c15ULL;

//- splitmix64 finaliser (Steele, Lea & Flood 2014)
std::uint64_t finalise(std::uint64_t z)
{
    z = (z ^ (z >> 30))*0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27))*0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

CounterRandom::CounterRandom
(
    long long seed,
    long long a,
    long long b,
    long long c,
    long long d
)
:
    key_(finalise(std::uint64_t(seed) + golden)),
    n_(0),
    spare_(0),
    haveSpare_(false)
{
    key_ = finalise((key_ ^ std::uint64_t(a)) + golden);
    key_ = finalise((key_ ^ std::uint64_t(b)) + golden);
    key_ = finalise((key_ ^ std::uint64_t(c)) + golden);
    key_ = finalise((key_ ^ std::uint64_t(d)) + golden);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

double CounterRandom::uniform01()
{
    ++n_;
    const std::uint64_t x = finalise(key_ + n_*golden);
    // top 53 bits, shifted by half a unit: in (0, 1), never 0 or 1
    return (double(x >> 11) + 0.5)*(1.0/9007199254740992.0);
}


double CounterRandom::gaussNormal()
{
    if (haveSpare_)
    {
        haveSpare_ = false;
        return spare_;
    }
    const double u1 = uniform01();
    const double u2 = uniform01();
    const double r = std::sqrt(-2.0*std::log(u1));
    const double theta = 6.283185307179586476925*u2;
    spare_ = r*std::sin(theta);
    haveSpare_ = true;
    return r*std::cos(theta);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace sampling
} // End namespace snowPhysics

// ************************************************************************* //
