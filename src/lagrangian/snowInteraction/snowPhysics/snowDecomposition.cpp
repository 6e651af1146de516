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

#include "snowDecomposition.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

std::vector<int> snowPhysics::decomposition::cyclicSlabs
(
    const std::vector<double>& coordinate,
    const std::vector<double>& work,
    const int nProcs,
    const int nSlabs
)
{
    if (coordinate.size() != work.size())
    {
        throw std::invalid_argument
        (
            "cyclicSlabs: coordinate and work differ in size"
        );
    }
    if (nProcs < 1 || nSlabs < 1)
    {
        throw std::invalid_argument
        (
            "cyclicSlabs: nProcs and nSlabs must be at least 1"
        );
    }

    const std::size_t n = work.size();
    double total = 0;
    for (const double w : work)
    {
        if (!(w >= 0))
        {
            throw std::invalid_argument
            (
                "cyclicSlabs: a work is negative or not a number"
            );
        }
        total += w;
    }
    const bool uniform = !(total > 0);
    if (uniform)
    {
        total = double(n);
    }

    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::stable_sort
    (
        order.begin(), order.end(),
        [&coordinate](const std::size_t a, const std::size_t b)
        {
            return coordinate[a] < coordinate[b];
        }
    );

    const long nTotal = long(nProcs)*long(nSlabs);
    std::vector<int> proc(n, 0);
    double before = 0;
    for (const std::size_t c : order)
    {
        const double w = uniform ? 1.0 : work[c];
        const long slab =
            std::min(long((before + 0.5*w)/total*double(nTotal)), nTotal - 1);
        proc[c] = int(slab % nProcs);
        before += w;
    }
    return proc;
}


std::vector<double> snowPhysics::decomposition::processorWork
(
    const std::vector<int>& procOfCell,
    const std::vector<double>& work,
    const int nProcs
)
{
    if (procOfCell.size() != work.size() || nProcs < 1)
    {
        throw std::invalid_argument
        (
            "processorWork: sizes differ or nProcs < 1"
        );
    }
    std::vector<double> sums(std::size_t(nProcs), 0.0);
    for (std::size_t c = 0; c < work.size(); ++c)
    {
        if (procOfCell[c] < 0 || procOfCell[c] >= nProcs)
        {
            throw std::invalid_argument
            (
                "processorWork: a processor is out of range"
            );
        }
        sums[std::size_t(procOfCell[c])] += work[c];
    }
    return sums;
}


double snowPhysics::decomposition::windowEfficiency
(
    const std::vector<int>& procOfCell,
    const std::vector<std::vector<double>>& windows,
    const int nProcs
)
{
    double total = 0, critical = 0;
    for (const std::vector<double>& w : windows)
    {
        const std::vector<double> s = processorWork(procOfCell, w, nProcs);
        for (const double x : s)
        {
            total += x;
        }
        critical += *std::max_element(s.begin(), s.end());
    }
    return critical > 0 ? total/(double(nProcs)*critical) : 1.0;
}


double snowPhysics::decomposition::transfers
(
    const std::vector<int>& procOfCell,
    const FaceCrossings& faces
)
{
    const std::size_t nFaces = faces.crossings.size();
    if (faces.owner.size() != nFaces || faces.neighbour.size() != nFaces)
    {
        throw std::invalid_argument("transfers: face lists differ in size");
    }
    const long nCells = long(procOfCell.size());
    double t = 0;
    for (std::size_t f = 0; f < nFaces; ++f)
    {
        const long o = faces.owner[f], n = faces.neighbour[f];
        if (o < 0 || o >= nCells || n < 0 || n >= nCells)
        {
            throw std::invalid_argument("transfers: a cell is out of range");
        }
        if (procOfCell[std::size_t(o)] != procOfCell[std::size_t(n)])
        {
            t += faces.crossings[f];
        }
    }
    return t;
}


std::vector<snowPhysics::decomposition::SlabChoice>
snowPhysics::decomposition::bestCyclicSlabs
(
    const std::vector<std::vector<double>>& coordinates,
    const std::vector<std::vector<double>>& windows,
    const int nProcs,
    const int minSlabs,
    const int maxSlabs,
    const FaceCrossings* faces,
    const double transferCost
)
{
    if (!(transferCost >= 0))
    {
        throw std::invalid_argument("bestCyclicSlabs: transferCost < 0");
    }
    if (windows.empty() || minSlabs < 1 || maxSlabs < minSlabs)
    {
        throw std::invalid_argument
        (
            "bestCyclicSlabs: no window, minSlabs < 1 or maxSlabs < minSlabs"
        );
    }
    const std::size_t n = windows[0].size();
    std::vector<double> total(n, 0.0);
    for (const std::vector<double>& w : windows)
    {
        if (w.size() != n)
        {
            throw std::invalid_argument
            (
                "bestCyclicSlabs: windows differ in size"
            );
        }
        for (std::size_t c = 0; c < n; ++c)
        {
            total[c] += w[c];
        }
    }
    double work = 0;
    for (const double w : total)
    {
        work += w;
    }

    std::vector<SlabChoice> choices;
    for (std::size_t d = 0; d < coordinates.size(); ++d)
    {
        if (coordinates[d].empty())
        {
            continue;
        }
        for (int k = minSlabs; k <= maxSlabs; ++k)
        {
            const std::vector<int> p =
                cyclicSlabs(coordinates[d], total, nProcs, k);
            const double e = windowEfficiency(p, windows, nProcs);
            const double t = faces ? transfers(p, *faces) : 0.0;
            // C = W/(nProcs e); rating = W/(nProcs (C + cost T))
            const double C = work > 0 ? work/(double(nProcs)*e) : 0.0;
            const double denominator = C + transferCost*t;
            const double rating =
                denominator > 0 ? work/(double(nProcs)*denominator) : 1.0;
            choices.push_back(SlabChoice{int(d), k, e, t, rating});
        }
    }
    if (choices.empty())
    {
        throw std::invalid_argument
        (
            "bestCyclicSlabs: no direction given"
        );
    }
    std::stable_sort
    (
        choices.begin(), choices.end(),
        [](const SlabChoice& a, const SlabChoice& b)
        {
            return a.rating > b.rating;
        }
    );
    return choices;
}
