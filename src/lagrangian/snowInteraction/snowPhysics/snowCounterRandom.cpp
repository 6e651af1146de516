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

//- 2^-53: the top 53 bits of a 64-bit number as a fraction
constexpr double twoM53 = 1.0/9007199254740992.0;

//- Layers of the ziggurat (Marsaglia & Tsang 2000; a power of 2)
constexpr int zigLayers = 128;

//- Its base layer's start r and the area v of every layer (base layer:
//  the rectangle up to r and the tail beyond) for 128 layers of the
//  unnormalised density exp(-x^2/2) (Marsaglia & Tsang 2000, Table 1)
constexpr double zigR = 3.442619855899;
constexpr double zigV = 9.91256303526217e-3;

//- The layer tables: x_[i] the right end of layer i (x_[0] = v/f(r) the
//  base layer's equivalent width, x_[1] = r, x_[128] = 0), ratio_[i] =
//  x_[i+1]/x_[i] (below it a point of layer i is inside the density)
struct ZigguratTables
{
    double x_[zigLayers + 1];
    double ratio_[zigLayers];

    ZigguratTables()
    {
        double f = std::exp(-0.5*zigR*zigR);
        x_[0] = zigV/f;
        x_[1] = zigR;
        x_[zigLayers] = 0;
        for (int i = 2; i < zigLayers; ++i)
        {
            // layer i - 1 (width x_{i-1}, from height f(x_{i-1}) up to
            // f(x_i)) has the area v: f(x_i) = v/x_{i-1} + f(x_{i-1})
            x_[i] = std::sqrt(-2.0*std::log(zigV/x_[i - 1] + f));
            f = std::exp(-0.5*x_[i]*x_[i]);
        }
        for (int i = 0; i < zigLayers; ++i)
        {
            ratio_[i] = x_[i + 1]/x_[i];
        }
    }
};

//- Built once, when the library is loaded
const ZigguratTables zig;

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
    n_(0)
{
    key_ = finalise((key_ ^ std::uint64_t(a)) + golden);
    key_ = finalise((key_ ^ std::uint64_t(b)) + golden);
    key_ = finalise((key_ ^ std::uint64_t(c)) + golden);
    key_ = finalise((key_ ^ std::uint64_t(d)) + golden);
}


// * * * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * //

std::uint64_t CounterRandom::next64()
{
    ++n_;
    return finalise(key_ + n_*golden);
}


double CounterRandom::normalTail(double r, bool negative)
{
    // Marsaglia 1964: x = -ln(u1)/r, y = -ln(u2), accepted when 2y > x^2;
    // then r + x has the normal's density beyond r
    double x, y;
    do
    {
        x = -std::log(uniform01())/r;
        y = -std::log(uniform01());
    } while (2*y <= x*x);
    return negative ? -(r + x) : r + x;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

double CounterRandom::uniform01()
{
    // top 53 bits, shifted by half a unit: in (0, 1), never 0 or 1
    return (double(next64() >> 11) + 0.5)*twoM53;
}


double CounterRandom::gaussNormal()
{
    // Ziggurat (Marsaglia & Tsang 2000; Doornik 2005): a uniform point of
    // layer i, accepted at once when inside the density's rectangle
    for (;;)
    {
        const std::uint64_t bits = next64();
        const int i = int(bits & (zigLayers - 1));
        // signed abscissa in (-1, 1) from the top 53 bits
        const double u = 2*((double(bits >> 11) + 0.5)*twoM53) - 1;

        if (std::abs(u) < zig.ratio_[i])
        {
            return u*zig.x_[i];
        }
        if (i == 0)
        {
            return normalTail(zigR, u < 0);
        }

        // the wedge between the rectangles of layers i and i + 1: accept
        // below the density, f(x)/f(x_i) from the two layers' heights
        const double x = u*zig.x_[i];
        const double f0 = std::exp(-0.5*(zig.x_[i]*zig.x_[i] - x*x));
        const double f1 =
            std::exp(-0.5*(zig.x_[i + 1]*zig.x_[i + 1] - x*x));
        if (f1 + uniform01()*(f0 - f1) < 1.0)
        {
            return x;
        }
    }
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace sampling
} // End namespace snowPhysics

// ************************************************************************* //
