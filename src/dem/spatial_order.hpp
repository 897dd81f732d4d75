#pragma once
// The storage order that keeps neighbours in space near each other in memory: particles
// cell by cell, the cells along a Morton (Z-order) curve, mobile particles before frozen
// ones. Along the curve a run of consecutive particles fills a compact box of cells rather
// than a slab, so a particle's neighbours in all three directions lie close by in memory
// (what the pair loop's gathers want) and a block of the force kernel has few pairs reaching
// into other blocks (what its completion wants).
#include <vector>

#include "dem/cell_grid.hpp"
#include "dem/particles.hpp"

namespace tpms::dem {

// order[k]: the index of the particle to store at k (Particles::permute); grid: the cells of
// p.x[0 .. p.size()).
std::vector<int> spatial_order(const Particles& p, const CellGrid& grid);

}  // namespace tpms::dem
