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
    snowPhysics::decomposition

Description
    Cyclic slabs: a decomposition of the cells for a load that moves in
    time (issue 22).  A snow spray starts near its injectors and fills the
    wake later, so a split that balances the work summed over a run can
    put all of the first steps' work on one processor (measured on the
    tutorial: 1.85x the mean in the first 0.05 s, 1.25x in the next, with
    the run's total balanced to 1 %).  The cells are ordered along one
    direction and cut into nProcs*nSlabs slabs of equal measured work (the
    weighted quantiles of the coordinate); slab s goes to processor
    s mod nProcs.  Every processor then owns nSlabs slabs spread along the
    direction, so a plume that covers a few slabs at any one time is
    shared; nSlabs = 1 is the plain weighted split along the direction.
    More slabs: better balance at every time, more processor faces (parcel
    transfers and halo exchanges).

    Pure functions, no OpenFOAM types.

\*---------------------------------------------------------------------------*/

#ifndef snowDecomposition_hpp
#define snowDecomposition_hpp

#include <vector>

namespace snowPhysics
{
namespace decomposition
{

//- The processor of every cell: coordinate [m] of the cells along the
//  direction, work [any unit, >= 0] per cell; nProcs >= 1, nSlabs >= 1.
//  A cell goes to slab floor(W_before/W nProcs nSlabs) of the cells
//  ordered by coordinate (ties by index), W_before the work of the cells
//  before it plus half its own, W the total (all zero: the cells count
//  equally).  Throws std::invalid_argument for a size mismatch, a
//  negative work or a count below 1.
std::vector<int> cyclicSlabs
(
    const std::vector<double>& coordinate,
    const std::vector<double>& work,
    int nProcs,
    int nSlabs
);

//- The work of each processor of a decomposition (procOfCell from
//  cyclicSlabs or any other)
std::vector<double> processorWork
(
    const std::vector<int>& procOfCell,
    const std::vector<double>& work,
    int nProcs
);

//- How well a decomposition balances a load that moves: the work of
//  every time window (windows[w][cell]) summed over the windows, divided
//  by nProcs times the sum over the windows of the largest processor's
//  work.  1: every window split evenly; the speed-up on nProcs
//  processors is at most nProcs times this if the processors wait for
//  each other in every window (as a cloud's do every time step).  No
//  work at all: 1.  Throws std::invalid_argument for a window of another
//  size than procOfCell or a processor out of range.
double windowEfficiency
(
    const std::vector<int>& procOfCell,
    const std::vector<std::vector<double>>& windows,
    int nProcs
);

//- The parcels' crossings of the internal faces (owner and neighbour
//  cell of each face, crossings counted in a run): what a decomposition
//  would make processor transfers
struct FaceCrossings
{
    std::vector<int> owner;
    std::vector<int> neighbour;
    std::vector<double> crossings;
};

//- The parcel transfers of a decomposition: the crossings of the faces
//  whose owner and neighbour are on different processors.  Throws
//  std::invalid_argument for sizes that differ or a cell out of range.
double transfers
(
    const std::vector<int>& procOfCell,
    const FaceCrossings& faces
);

//- A candidate of bestCyclicSlabs: direction (0, 1, 2), slabs per
//  processor, its windowEfficiency, its transfers and its rating
struct SlabChoice
{
    int direction;
    int slabs;
    double efficiency;
    double transfers;
    double rating;
};

//- cyclicSlabs of the total work (the sum of the windows) for every
//  direction d with coordinates[d] not empty and every slab count
//  minSlabs..maxSlabs, rated by
//      rating = W/(nProcs (C + transferCost T))
//  W the total work, C the sum over the windows of the busiest
//  processor's work (windowEfficiency = W/(nProcs C)), T the transfers
//  (with faces; 0 without) and transferCost the cost of one transfer in
//  units of the work (a parcel step).  A transfer costs far more than a
//  parcel step: every crossing of a processor face is another pass of
//  the cloud's move loop with its exchange, on both processors (measured
//  on the bench, bench/RESULTS.md: about 20 parcel steps).  Returns all
//  candidates, the best rating first (ties: the lower direction, then
//  fewer slabs).
std::vector<SlabChoice> bestCyclicSlabs
(
    const std::vector<std::vector<double>>& coordinates,
    const std::vector<std::vector<double>>& windows,
    int nProcs,
    int minSlabs,
    int maxSlabs,
    const FaceCrossings* faces = nullptr,
    double transferCost = 0
);

} // End namespace decomposition
} // End namespace snowPhysics

#endif
