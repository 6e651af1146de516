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
    Tests of snowCounterRandom (the per-parcel streams of snowCRW, common
    random numbers): a stream is a pure function of its key (the same key
    repeats it, whatever was drawn from other streams in between), keys
    that differ in any component give unrelated streams, and the normals
    have mean 0 and variance 1, the uniforms mean 1/2 and variance 1/12,
    within 5 standard errors of N draws (the CLT bound; the variance of
    a sample variance of normals is 2/N).  The shape of the normals (the
    ziggurat's layers, wedges and tail): a chi-square test of 82 bins
    against the normal CDF (erfc), the counts beyond the base layer's r
    and beyond 4, and the fourth moment 3 (variance of z^4: 105 - 9 = 96).

\*---------------------------------------------------------------------------*/

#include "snowCounterRandom.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using snowPhysics::sampling::CounterRandom;

TEST(CounterRandom, SameKeySameStream)
{
    CounterRandom a(7, 1, 3, 12345, 9);
    std::vector<double> first;
    for (int i = 0; i < 10; ++i) first.push_back(a.gaussNormal());

    // Other streams drawn in between change nothing
    CounterRandom other(7, 1, 3, 12346, 9);
    for (int i = 0; i < 1000; ++i) other.gaussNormal();

    CounterRandom b(7, 1, 3, 12345, 9);
    for (int i = 0; i < 10; ++i) EXPECT_EQ(first[i], b.gaussNormal());
}


TEST(CounterRandom, KeysGiveUnrelatedStreams)
{
    // The first normal of streams differing in one key component: their
    // correlation with the base stream is within 5/sqrt(N) of 0
    const int N = 20000;
    for (int component = 0; component < 5; ++component)
    {
        double sxy = 0, sxx = 0, syy = 0;
        for (int i = 0; i < N; ++i)
        {
            long long k[5] = {3, 1, 0, i, 17};
            CounterRandom x(k[0], k[1], k[2], k[3], k[4]);
            k[component] += 1;
            CounterRandom y(k[0], k[1], k[2], k[3], k[4]);
            const double gx = x.gaussNormal(), gy = y.gaussNormal();
            sxy += gx*gy; sxx += gx*gx; syy += gy*gy;
        }
        EXPECT_LT(std::abs(sxy/std::sqrt(sxx*syy)), 5/std::sqrt(double(N)))
            << "key component " << component;
    }
}


TEST(CounterRandom, Moments)
{
    // Normals over many keys (the per-step use: few numbers per key)
    const int N = 200000;
    double s = 0, s2 = 0, u = 0, u2 = 0;
    double umin = 1, umax = 0;
    for (int i = 0; i < N/2; ++i)
    {
        CounterRandom r(1, 1, 0, i/3, i%3);
        const double g1 = r.gaussNormal(), g2 = r.gaussNormal();
        s += g1 + g2; s2 += g1*g1 + g2*g2;
        CounterRandom q(2, 0, i, 0, 0);
        for (int j = 0; j < 2; ++j)
        {
            const double v = q.uniform01();
            u += v; u2 += v*v;
            umin = std::min(umin, v); umax = std::max(umax, v);
        }
    }
    const double mean = s/N, var = s2/N - mean*mean;
    EXPECT_LT(std::abs(mean), 5/std::sqrt(double(N)));
    EXPECT_LT(std::abs(var - 1), 5*std::sqrt(2.0/N));
    const double um = u/N, uv = u2/N - um*um;
    EXPECT_LT(std::abs(um - 0.5), 5*std::sqrt(1.0/12/N));
    // variance of a sample variance of U(0,1): (1/80 - 1/144)/N
    EXPECT_LT(std::abs(uv - 1.0/12), 5*std::sqrt((1.0/80 - 1.0/144)/N));
    EXPECT_GT(umin, 0.0);
    EXPECT_LT(umax, 1.0);
}


TEST(CounterRandom, NormalShape)
{
    // 2e6 normals, three per key (the per-sub-step use of snowCRW)
    const int N = 2000000;
    const double lo = -4, hi = 4, width = 0.1;
    const int nInner = int((hi - lo)/width + 0.5);
    std::vector<double> count(nInner + 2, 0.0);    // + the two tails
    double beyondR = 0, beyond4 = 0, s4 = 0;
    const double zigR = 3.442619855899;     // Marsaglia & Tsang 2000
    for (int i = 0; i < N/3; ++i)
    {
        CounterRandom r(11, 0, i, 5, 2);
        for (int j = 0; j < 3; ++j)
        {
            const double g = r.gaussNormal();
            s4 += g*g*g*g;
            if (std::abs(g) > zigR) ++beyondR;
            if (std::abs(g) > 4) ++beyond4;
            int b = g < lo ? 0 : g >= hi ? nInner + 1
              : 1 + std::min(nInner - 1, int((g - lo)/width));
            ++count[b];
        }
    }
    const double n = 3*(N/3);
    const auto Phi = [](double z) { return 0.5*std::erfc(-z/std::sqrt(2.0)); };

    double chi2 = 0;
    for (int b = 0; b < nInner + 2; ++b)
    {
        const double a = b == 0 ? -INFINITY : lo + (b - 1)*width;
        const double c = b == nInner + 1 ? INFINITY : lo + b*width;
        const double p = (b == 0 ? Phi(lo) : b == nInner + 1 ? 1 - Phi(hi)
          : Phi(c) - Phi(a));
        const double e = n*p;
        chi2 += (count[b] - e)*(count[b] - e)/e;
    }
    // 99.99 % point of chi-square with k = 81 degrees of freedom
    // (Wilson & Hilferty 1931: k (1 - 2/(9k) + z sqrt(2/(9k)))^3, z 3.719)
    const double k = nInner + 1;
    const double crit =
        k*std::pow(1 - 2/(9*k) + 3.719*std::sqrt(2/(9*k)), 3);
    EXPECT_LT(chi2, crit) << "chi-square of " << nInner + 2 << " bins";

    // the tail of the base layer (Marsaglia 1964) and beyond 4: Poisson
    const double eR = n*std::erfc(zigR/std::sqrt(2.0));
    const double e4 = n*std::erfc(4/std::sqrt(2.0));
    EXPECT_LT(std::abs(beyondR - eR), 5*std::sqrt(eR)) << "beyond r";
    EXPECT_LT(std::abs(beyond4 - e4), 5*std::sqrt(e4)) << "beyond 4";
    EXPECT_LT(std::abs(s4/n - 3), 5*std::sqrt(96/n)) << "fourth moment";
}

// ************************************************************************* //
