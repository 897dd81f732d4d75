#include "drainage/drain_classes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "common/distance_transform.hpp"
#include "common/error.hpp"
#include "common/number_text.hpp"
#include "surface/shell_spec.hpp"
#include "voxel/widest_path.hpp"

namespace tpms::drainage {
namespace {

// Clearances and heights are kept in steps of voxel / kSteps (16 bits).
constexpr int kSteps = 16;
constexpr std::uint16_t kMaxLevel = std::numeric_limits<std::uint16_t>::max();
// kOpen: within w_c/2 of a voxel of clearance w_c/2 or more (the space that balls w_c wide
// sweep, the floor of a wide passage included); kNook: void with a wide way out that is not.
enum Reach : std::uint8_t { kSolid = 0, kOpen = 1, kNook = 2, kThroat = 3, kEnclosed = 4 };

// The clearance of each void voxel: the distance from its centre to the solid's surface, as
// the least |x − c_s| − depth_s over the boundary voxels s nearest to the voxel and to its 26
// neighbours (an exact Euclidean feature transform of the boundary voxels): finer than a voxel
// where the nearest boundary voxel lies along the surface's normal. At least one step;
// kMaxLevel without any solid; 0 in the solid.
std::vector<std::uint16_t> clearance(const VoidSpace& space) {
  const voxel::VoxelGrid& grid = space.grid;
  std::vector<int> seed(grid.count(), -1);
  for (std::size_t k = 0; k < space.boundary.size(); ++k) seed[space.boundary[k]] = static_cast<int>(k);
  const std::vector<int> nearest = nearest_seed(grid.n(), std::move(seed));
  std::vector<std::uint16_t> level(grid.count());
  const double step = grid.voxel() / kSteps;
#pragma omp parallel for schedule(static)
  for (std::int64_t v = 0; v < static_cast<std::int64_t>(grid.count()); ++v) {
    if (!space.is_void[v]) continue;
    const Vec3 x = grid.centre(v);
    double g = std::numeric_limits<double>::infinity();
    grid.for_block(v, [&](std::size_t u, int, int, int) {
      const int s = nearest[u];
      if (s >= 0) g = std::min(g, (x - grid.centre(space.boundary[s])).norm() - space.depth[s]);
    });
    level[v] = static_cast<std::uint16_t>(std::clamp(std::floor(g / step), 1.0, static_cast<double>(kMaxLevel)));
  }
  return level;
}

// An exit is a patch of open voxels on the box's faces (connected through face voxels): a ball
// w_c wide leaves through it only if its centre can reach the face there, that is if the patch
// holds a wide voxel. The open voxels of a patch without one (an orifice narrower than w_c that
// balls above it touch, as a hopper's) become nooks: what lies in them falls out, the open
// space behind them does not.
void narrow_exits_closed(const voxel::VoxelGrid& grid, const std::vector<std::uint8_t>& wide,
                         std::vector<std::uint8_t>& reach) {
  constexpr std::uint8_t kSeen = 0xff, kExit = 0xfe;  // in a patch being walked; in a wide one
  std::vector<std::size_t> patch, stack;
  grid.for_each_on_faces([&](int i, int j, int k) {
    const std::size_t start = grid.index(i, j, k);
    if (reach[start] != kOpen) return;
    patch.clear();
    stack.assign(1, start);
    reach[start] = kSeen;
    bool has_wide = false;
    while (!stack.empty()) {
      const std::size_t v = stack.back();
      stack.pop_back();
      patch.push_back(v);
      has_wide = has_wide || wide[v];
      grid.for_block(v, [&](std::size_t u, int, int, int) {
        if (reach[u] == kOpen && grid.on_face(u)) reach[u] = kSeen, stack.push_back(u);
      });
    }
    for (const std::size_t v : patch) reach[v] = has_wide ? kExit : std::uint8_t{kNook};
  });
  grid.for_each_on_faces([&](int i, int j, int k) {
    if (reach[grid.index(i, j, k)] == kExit) reach[grid.index(i, j, k)] = kOpen;
  });
}

}  // namespace

const char* class_name(VoxelClass c) {
  switch (c) {
    case VoxelClass::Solid: return "solid";
    case VoxelClass::Drains: return "drains";
    case VoxelClass::Pocket: return "pocket";
    case VoxelClass::Throat: return "throat";
    case VoxelClass::Enclosed: return "enclosed";
  }
  return "?";
}

ThroatMap::ThroatMap(VoidSpace space, double critical_width, const Progress& progress)
    : grid_(space.grid), bricks_(space.grid.n()) {
  if (!(critical_width > 0.0))
    throw Error("the critical width " + exact(critical_width) + " m is not allowed (allowed: > 0)");
  if (*std::max_element(grid_.n().begin(), grid_.n().end()) >= 1 << 21)  // the floods' queues hold 21 bits an axis
    throw Error("the drain-map grid of " + surface::cells_text(grid_.n()) +
                " voxels is too long (allowed: under 2^21 voxels along each axis)");
  const voxel::VoxelGrid& grid = grid_;
  const double step = grid.voxel() / kSteps;
  const auto wide_level =
      static_cast<std::uint16_t>(std::clamp(std::ceil(0.5 * critical_width / step), 1.0, double(kMaxLevel)));
  if (progress) progress("clearances");
  std::vector<std::uint16_t> level = clearance(space);
  std::vector<std::uint8_t> reach = std::move(space.is_void);
  {  // the widest ways and the cores freed before the open space's transform (the peak memory)
    // The widest ways (one flood) and the pocket cores (one ascent from each void voxel) need
    // only the clearances: the two run side by side where there are two threads.
    if (progress) progress("widest ways out and pocket cores");
    std::vector<std::uint16_t> best;
    voxel::PocketCores cores(grid, level);
#pragma omp parallel sections
    {
#pragma omp section
      best = voxel::widest_exit(grid, level);
#pragma omp section
      for (std::size_t v = 0; v < grid.count(); ++v)
        if (reach[v]) cores.of(v);
    }
    if (progress) progress("pockets and throats");
    for (std::size_t v = 0; v < grid.count(); ++v) {
      if (!reach[v]) continue;
      if (best[v] == 0) {
        reach[v] = kEnclosed;
        continue;
      }
      reach[v] = best[cores.of(v)] < wide_level ? kThroat : kNook;
    }
  }
  // The open space: the wide voxels (each reaches a face through wide voxels: it climbs to its
  // core through wider ones, and its core's way out is wide) and what lies within w_c/2 of them.
  {
    std::vector<std::uint8_t> wide(grid.count());
    for (std::size_t v = 0; v < grid.count(); ++v) wide[v] = reach[v] == kNook && level[v] >= wide_level;
    std::vector<std::uint16_t>().swap(level);
    const std::vector<float> d2 = squared_distance_to_seeds(grid.n(), wide);
    const double reach_voxels = 0.5 * critical_width / grid.voxel();
    for (std::size_t v = 0; v < grid.count(); ++v)
      if (reach[v] == kNook && d2[v] <= reach_voxels * reach_voxels) reach[v] = kOpen;
    narrow_exits_closed(grid, wide, reach);
  }
  // Kept in the floods' brick order, solid in the padding.
  reach_.assign(bricks_.count(), kSolid);
  const std::array<int, 3>& n = grid.n();
#pragma omp parallel for schedule(static)
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) reach_[bricks_.index(i, j, k)] = reach[grid.index(i, j, k)];
}

std::vector<VoxelClass> ThroatMap::classify(const Vec3& up_in, double repose_deg) const {
  if (!(repose_deg >= 0.0 && repose_deg <= 90.0))
    throw Error("the angle of repose " + exact(repose_deg) + " deg is not allowed (allowed: 0 to 90)");
  const Vec3 up = up_in.normalized();
  const double h = grid_.voxel();
  const std::array<int, 3>& n = grid_.n();
  // 16 steps to a voxel, or coarser where the grid's diagonal would take more than 15 bits.
  const double zstep = std::max(h / kSteps, h * Vec3(n[0], n[1], n[2]).norm() / 30000.0);
  const double tan_repose = repose_deg >= 90.0 ? 1e3 : std::min(1e3, std::tan(repose_deg * M_PI / 180.0));
  // The cost of each of the 26 steps: the rise a surface at the angle of repose gains over the
  // step's horizontal length.
  std::array<std::int32_t, 27> rise{};
  for (int dk = -1; dk <= 1; ++dk)
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        const Vec3 s = h * Vec3(di, dj, dk);
        const double horizontal = (s - s.dot(up) * up).norm();
        rise[(dk + 1) * 9 + (dj + 1) * 3 + (di + 1)] =
            static_cast<std::int32_t>(std::lround(tan_repose * horizontal / zstep));
      }
  // Heights in integer steps of zstep above the lowest voxel centre, from a fixed-point height
  // (1/1024 of a step) linear in the cell indices, so a neighbour's is its voxel's plus a
  // constant of the step (off by under half a step across 2^19 voxels).
  constexpr int kFine = 10;
  std::array<std::int64_t, 3> per_axis{};
  for (int a = 0; a < 3; ++a) per_axis[a] = std::llround(h * up[a] / zstep * (1 << kFine));
  std::int64_t lowest = 0;
  for (int a = 0; a < 3; ++a) lowest += std::min<std::int64_t>(0, per_axis[a] * (n[a] - 1));
  const auto fine_height = [&](const std::array<int, 3>& c) {
    return c[0] * per_axis[0] + c[1] * per_axis[1] + c[2] * per_axis[2] - lowest;
  };
  const auto height_of = [&](std::int64_t fine) { return static_cast<std::int32_t>(fine >> kFine); };
  // A spill level above every voxel holds them all alike: levels are kept at most that high.
  const std::int32_t top = static_cast<std::int32_t>(std::lround(h * Vec3(n[0], n[1], n[2]).norm() / zstep)) + 1;
  // The spill level of each voxel with a way out: a flood from the face voxels upwards in
  // level (a bucket queue; levels only grow along a path), through the open space and from it
  // into the nooks beside it, never back. Every voxel ends at its least level over all paths,
  // whatever the order a level's voxels are taken in. One 16-bit word a voxel, in brick order,
  // is all the flood reads: the level in 15 bits (kUnreached until reached; 0 where no powder
  // passes, which no level undercuts) and kOpenBit for the open space.
  constexpr std::uint16_t kOpenBit = 1u << 15, kLevel = kOpenBit - 1, kUnreached = kLevel;
  std::vector<std::uint16_t> spill(bricks_.count());
  for (std::size_t b = 0; b < spill.size(); ++b)
    spill[b] = reach_[b] == kOpen ? kOpenBit | kUnreached : reach_[b] == kNook ? kUnreached : 0;
  // Each level's voxels as their cell indices, 21 bits each (no division to find a voxel's
  // neighbours in brick order).
  std::vector<std::vector<std::uint64_t>> bucket;
  const auto push = [&](const std::array<int, 3>& c, std::size_t b, std::int32_t s) {
    if (static_cast<std::size_t>(s) >= bucket.size()) bucket.resize(static_cast<std::size_t>(s) + 1);
    spill[b] = static_cast<std::uint16_t>((spill[b] & kOpenBit) | s);
    bucket[s].push_back(static_cast<std::uint64_t>(c[0]) | static_cast<std::uint64_t>(c[1]) << 21 |
                        static_cast<std::uint64_t>(c[2]) << 42);
  };
  grid_.for_each_on_faces([&](int i, int j, int k) {
    const std::size_t b = bricks_.index(i, j, k);
    if (reach_[b] == kOpen || reach_[b] == kNook) push({i, j, k}, b, height_of(fine_height({i, j, k})));
  });
  constexpr std::uint64_t kMask = (1u << 21) - 1;
  for (std::size_t s = 0; s < bucket.size(); ++s) {
    while (!bucket[s].empty()) {  // a step that rises nothing pushes onto this same level
      const std::uint64_t packed = bucket[s].back();
      bucket[s].pop_back();
      const std::array<int, 3> c{static_cast<int>(packed & kMask), static_cast<int>(packed >> 21 & kMask),
                                 static_cast<int>(packed >> 42)};
      std::array<std::array<std::size_t, 3>, 3> along;  // [axis][step + 1]
      for (int a = 0; a < 3; ++a)
        for (int d = -1; d <= 1; ++d) along[a][d + 1] = bricks_.along(a, c[a] + d);
      const std::size_t b = along[0][1] + along[1][1] + along[2][1];
      if ((spill[b] & kLevel) != s) continue;  // reached again, lower
      const bool from_open = spill[b] & kOpenBit;
      const std::int64_t fb = fine_height(c);
      for (int dk = std::max(-1, -c[2]); dk <= std::min(1, n[2] - 1 - c[2]); ++dk)
        for (int dj = std::max(-1, -c[1]); dj <= std::min(1, n[1] - 1 - c[1]); ++dj)
          for (int di = std::max(-1, -c[0]); di <= std::min(1, n[0] - 1 - c[0]); ++di) {
            const std::size_t u = along[2][dk + 1] + along[1][dj + 1] + along[0][di + 1];
            const std::uint16_t at = spill[u];
            if (!from_open && (at & kOpenBit)) continue;
            const std::int32_t hu = height_of(fb + di * per_axis[0] + dj * per_axis[1] + dk * per_axis[2]);
            const std::int32_t through =
                std::min(top, std::max(hu, static_cast<std::int32_t>(s) + rise[(dk + 1) * 9 + (dj + 1) * 3 + di + 1]));
            if (through < (at & kLevel)) push({c[0] + di, c[1] + dj, c[2] + dk}, u, through);
          }
    }
    std::vector<std::uint64_t>().swap(bucket[s]);
  }
  std::vector<VoxelClass> out(grid_.count(), VoxelClass::Solid);
#pragma omp parallel for schedule(static)
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const std::size_t b = bricks_.index(i, j, k);
        VoxelClass& o = out[grid_.index(i, j, k)];
        switch (reach_[b]) {
          case kSolid: break;
          case kEnclosed: o = VoxelClass::Enclosed; break;
          case kThroat: o = VoxelClass::Throat; break;
          default:
            o = (spill[b] & kLevel) > height_of(fine_height({i, j, k})) ? VoxelClass::Pocket : VoxelClass::Drains;
        }
      }
  return out;
}

}  // namespace tpms::drainage
