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
    Tests of snowDecomposition (cyclic slabs, issue 22): one slab per
    processor is the weighted median split; slabs alternate between the
    processors along the direction; every processor's work is within
    nSlabs times the largest cell's work of the mean (each slab boundary
    falls inside one cell), also with random weights and a rare heavy
    cell; a load that moves along the direction (a plume) is shared at
    every time by the slabs and not by the plain split; the result does
    not depend on the order of the cells; bad input throws.

\*---------------------------------------------------------------------------*/

#include "snowDecomposition.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

using snowPhysics::decomposition::cyclicSlabs;
using snowPhysics::decomposition::processorWork;

TEST(CyclicSlabs, OneSlabIsTheWeightedMedianSplit)
{
    const std::vector<double> x{0.9, 0.1, 0.5, 0.3, 0.7, 0.2};
    const std::vector<double> w{1, 1, 1, 1, 1, 1};
    const std::vector<int> p = cyclicSlabs(x, w, 2, 1);
    // The three lowest coordinates (0.1, 0.2, 0.3) on processor 0
    EXPECT_EQ(p, (std::vector<int>{1, 0, 1, 0, 1, 0}));

    // A heavy cell moves the split: work 4 at x = 0.1 of 9 in all; the
    // next cell, at 4.5 of 9, starts the second half
    const std::vector<double> wh{1, 4, 1, 1, 1, 1};
    const std::vector<int> q = cyclicSlabs(x, wh, 2, 1);
    EXPECT_EQ(q, (std::vector<int>{1, 0, 1, 1, 1, 1}));
}

TEST(CyclicSlabs, SlabsAlternate)
{
    std::vector<double> x, w;
    for (int i = 0; i < 24; ++i)
    {
        x.push_back(i);
        w.push_back(1);
    }
    const std::vector<int> p = cyclicSlabs(x, w, 3, 2);
    // 6 slabs of 4 cells: processors 0 1 2 0 1 2
    for (int i = 0; i < 24; ++i)
    {
        EXPECT_EQ(p[i], (i/4) % 3) << "cell " << i;
    }
    const std::vector<double> s = processorWork(p, w, 3);
    EXPECT_EQ(s, (std::vector<double>{8, 8, 8}));
}

TEST(CyclicSlabs, BalanceBoundWithRandomAndHeavyCells)
{
    std::mt19937_64 gen(20261220);
    std::uniform_real_distribution<double> u(0, 1);
    for (int repeat = 0; repeat < 50; ++repeat)
    {
        const int nCells = 200 + 37*repeat;
        const int nProcs = 1 + repeat % 5;
        const int nSlabs = 1 + repeat % 7;
        std::vector<double> x(nCells), w(nCells);
        for (int c = 0; c < nCells; ++c)
        {
            x[c] = u(gen);
            // Exponential weights, one cell in 100 a thousand times heavier
            w[c] = -std::log(1 - u(gen))*(u(gen) < 0.01 ? 1000 : 1);
        }
        const std::vector<int> p = cyclicSlabs(x, w, nProcs, nSlabs);
        const std::vector<double> s = processorWork(p, w, nProcs);
        double total = 0;
        for (const double wi : w) total += wi;
        const double wMax = *std::max_element(w.begin(), w.end());
        for (int q = 0; q < nProcs; ++q)
        {
            EXPECT_LE(std::abs(s[q] - total/nProcs), nSlabs*wMax*(1 + 1e-12))
                << "repeat " << repeat << " processor " << q;
        }
    }
}

TEST(CyclicSlabs, AMovingPlumeIsSharedAtEveryTime)
{
    // 1000 cells on [0, 1); in window j the load is on [j/10, j/10 + 0.1):
    // over the run it is uniform.  20 slabs of width 0.05: every plume
    // covers two, one of each processor (balance 1); the plain split puts
    // every plume on one processor (balance 2).
    const int n = 1000;
    std::vector<double> x(n), total(n, 0);
    for (int c = 0; c < n; ++c) x[c] = (c + 0.5)/n;
    std::vector<std::vector<double>> windows(10, std::vector<double>(n, 0));
    for (int j = 0; j < 10; ++j)
    {
        for (int c = 0; c < n; ++c)
        {
            if (x[c] >= j/10.0 && x[c] < j/10.0 + 0.1)
            {
                windows[j][c] = 1;
                total[c] += 1;
            }
        }
    }
    const std::vector<int> slabs = cyclicSlabs(x, total, 2, 10);
    const std::vector<int> plain = cyclicSlabs(x, total, 2, 1);
    for (int j = 0; j < 10; ++j)
    {
        const std::vector<double> s = processorWork(slabs, windows[j], 2);
        const std::vector<double> t = processorWork(plain, windows[j], 2);
        EXPECT_DOUBLE_EQ(s[0], s[1]) << "window " << j;
        EXPECT_DOUBLE_EQ(std::max(t[0], t[1]), t[0] + t[1]) << "window " << j;
    }
}

TEST(CyclicSlabs, IndependentOfTheCellOrder)
{
    std::mt19937_64 gen(7);
    std::uniform_real_distribution<double> u(0, 1);
    const int n = 500;
    std::vector<double> x(n), w(n);
    for (int c = 0; c < n; ++c)
    {
        x[c] = u(gen);
        w[c] = u(gen);
    }
    const std::vector<int> p = cyclicSlabs(x, w, 2, 4);
    std::vector<int> perm(n);
    for (int c = 0; c < n; ++c) perm[c] = c;
    std::shuffle(perm.begin(), perm.end(), gen);
    std::vector<double> xs(n), ws(n);
    for (int c = 0; c < n; ++c)
    {
        xs[c] = x[perm[c]];
        ws[c] = w[perm[c]];
    }
    const std::vector<int> q = cyclicSlabs(xs, ws, 2, 4);
    for (int c = 0; c < n; ++c)
    {
        EXPECT_EQ(q[c], p[perm[c]]) << "cell " << perm[c];
    }
}

TEST(CyclicSlabs, NoWorkSplitsTheCellsEqually)
{
    const std::vector<double> x{3, 1, 2, 0};
    const std::vector<double> w{0, 0, 0, 0};
    EXPECT_EQ(cyclicSlabs(x, w, 2, 1), (std::vector<int>{1, 0, 1, 0}));
}

TEST(CyclicSlabs, BadInputThrows)
{
    const std::vector<double> x{0, 1};
    EXPECT_THROW(cyclicSlabs(x, {1}, 2, 1), std::invalid_argument);
    EXPECT_THROW(cyclicSlabs(x, {1, -1}, 2, 1), std::invalid_argument);
    EXPECT_THROW(cyclicSlabs(x, {1, 1}, 0, 1), std::invalid_argument);
    EXPECT_THROW(cyclicSlabs(x, {1, 1}, 2, 0), std::invalid_argument);
    EXPECT_THROW(processorWork({0, 2}, {1, 1}, 2), std::invalid_argument);
}

namespace
{

// The moving plume of AMovingPlumeIsSharedAtEveryTime: 1000 cells on
// [0, 1), window j loaded on [j/10, j/10 + 0.1)
void plume(std::vector<double>& x, std::vector<std::vector<double>>& windows)
{
    const int n = 1000;
    x.assign(n, 0);
    windows.assign(10, std::vector<double>(n, 0));
    for (int c = 0; c < n; ++c)
    {
        x[c] = (c + 0.5)/n;
        windows[int(x[c]*10)][c] = 1;
    }
}

}

TEST(CyclicSlabs, WindowEfficiency)
{
    std::vector<double> x;
    std::vector<std::vector<double>> windows;
    plume(x, windows);
    const std::vector<double> total(x.size(), 1);
    using snowPhysics::decomposition::windowEfficiency;
    // Plain split: every window on one processor, efficiency 1/2
    EXPECT_DOUBLE_EQ(windowEfficiency(cyclicSlabs(x, total, 2, 1), windows, 2),
                     0.5);
    // 10 slabs per processor: every window halved
    EXPECT_DOUBLE_EQ(windowEfficiency(cyclicSlabs(x, total, 2, 10), windows, 2),
                     1.0);
    // 5 slabs of width 0.1 per processor: each window in one slab again
    EXPECT_DOUBLE_EQ(windowEfficiency(cyclicSlabs(x, total, 2, 5), windows, 2),
                     0.5);
}

TEST(CyclicSlabs, BestChoiceFindsTheSharingSlabs)
{
    std::vector<double> x;
    std::vector<std::vector<double>> windows;
    plume(x, windows);
    std::mt19937_64 gen(3);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<double> y(x.size());
    for (double& v : y) v = u(gen);
    const std::vector<snowPhysics::decomposition::SlabChoice> c =
        snowPhysics::decomposition::bestCyclicSlabs({x, y, {}}, windows, 2, 1, 12);
    ASSERT_EQ(c.size(), 24u);
    EXPECT_EQ(c[0].direction, 0);
    EXPECT_EQ(c[0].slabs, 10);
    EXPECT_DOUBLE_EQ(c[0].efficiency, 1.0);
    for (std::size_t i = 1; i < c.size(); ++i)
    {
        EXPECT_GE(c[i - 1].efficiency, c[i].efficiency);
    }
    EXPECT_THROW
    (
        snowPhysics::decomposition::bestCyclicSlabs({x}, {}, 2, 1, 4),
        std::invalid_argument
    );
}

TEST(CyclicSlabs, TransfersAndTheirCost)
{
    std::vector<double> x;
    std::vector<std::vector<double>> windows;
    plume(x, windows);
    // A chain of cells along x, each face crossed once (a parcel that
    // travels the domain)
    snowPhysics::decomposition::FaceCrossings faces;
    for (int c = 0; c + 1 < int(x.size()); ++c)
    {
        faces.owner.push_back(c);
        faces.neighbour.push_back(c + 1);
        faces.crossings.push_back(1);
    }
    const std::vector<double> total(x.size(), 1);
    using snowPhysics::decomposition::transfers;
    // 2 k slabs: 2 k - 1 processor faces on the chain
    EXPECT_DOUBLE_EQ(transfers(cyclicSlabs(x, total, 2, 1), faces), 1);
    EXPECT_DOUBLE_EQ(transfers(cyclicSlabs(x, total, 2, 10), faces), 19);

    using snowPhysics::decomposition::bestCyclicSlabs;
    // Free transfers: the 10 slabs that share every window
    EXPECT_EQ(bestCyclicSlabs({x}, windows, 2, 1, 12, &faces, 0)[0].slabs, 10);
    // Dear transfers (1000 parcel steps each): the single split, rating
    // W/(2 (C + 1000 T)) = 1000/(2 (1000 + 1000)) = 1/4
    const auto c = bestCyclicSlabs({x}, windows, 2, 1, 12, &faces, 1000);
    EXPECT_EQ(c[0].slabs, 1);
    EXPECT_DOUBLE_EQ(c[0].rating, 0.25);
    EXPECT_DOUBLE_EQ(c[0].transfers, 1);
    EXPECT_THROW(bestCyclicSlabs({x}, windows, 2, 1, 4, &faces, -1),
                 std::invalid_argument);
    faces.owner[0] = 5000;
    EXPECT_THROW(transfers(cyclicSlabs(x, total, 2, 1), faces),
                 std::invalid_argument);
}
