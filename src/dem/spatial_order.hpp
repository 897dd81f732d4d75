#pragma once
// The storage order that keeps neighbours in space near each other in memory: particles
// cell by cell, the cells along a Morton (Z-order) curve, mobile particles before frozen
// ones. Along the curve a run of consecutive particles fills a compact box of cells rather
// than a slab, so a particle's neighbours in all three directions lie close by in memory
// (what the pair loop's gathers want) and a block of the force kernel has few pairs reaching
// into other blocks (what its completion wants).
//
// The mobile particles come in two sides and a separator (what a domain decomposition
// would give two processes): one layer of cells across the bed, the separator, first; the
// cells on its lower side next; those on its upper side last. A layer of cells is at least
// as thick as the longest pair of the neighbour list (2 R_max + skin), so at the build
// right after this order no pair joins the two sides, and the force kernel gives each side
// to one thread (block_pipeline.hpp): what one thread writes, the other then reads only
// where a side meets the separator, instead of anywhere in the bed (two threads sharing all
// their data ran 10–15 % slower than two sharing a boundary, docs/archive/BENCHMARKS_HISTORY.md,
// "Two sides"). The layer
// is cut across the longest extent of the mobile particles among the two axes most
// perpendicular to gravity (a falling sphere then stays on its side until the next re-sort), at
// the layer that leaves both sides nearest in count, never across a periodic axis (whose two
// faces touch, so the sides would): where both axes across gravity are periodic (a column of a
// lattice), across gravity's axis if it is open. Fewer than three layers, or no such axis: one
// side.
#include <cstddef>
#include <vector>

#include "common/vec3.hpp"
#include "dem/cell_grid.hpp"
#include "dem/particles.hpp"

namespace tpms::dem {

struct SpatialOrder {
  std::vector<int> order;      // order[k]: the index of the particle to store at k (Particles::permute)
  std::size_t side_split = 0;  // the second side's first place (Particles::side_split); 0: one side
};

// grid: the cells of p.x[0 .. p.size()); gravity: the body acceleration (zero: any axis).
SpatialOrder spatial_order(const Particles& p, const CellGrid& grid, const Vec3& gravity);

}  // namespace tpms::dem
