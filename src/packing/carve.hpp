#pragma once
// Carving a bed with a shell (PHYSICS.md §5.2) or a part's solid (§5.8): spheres whose centres
// lie in the band become the frozen wall, those on the kept side are the trapped powder, those
// on the other side are deleted. Wall spheres deeper in the band than any trapped sphere can reach are dropped too
// (only what the scene needs): they would never touch a mobile sphere.
#include <cstdint>
#include <vector>

#include "common/vec3.hpp"
#include "surface/regions.hpp"

namespace tpms::packing {

enum class Role : std::uint8_t { Trapped = 0, Wall = 1 };

struct CarveCounts {
  std::size_t trapped = 0;
  std::size_t wall = 0;          // kept wall spheres
  std::size_t wall_dropped = 0;  // wall spheres no trapped sphere can reach
  std::size_t deleted = 0;       // on the other side
};

struct CarvedBed {
  std::vector<Vec3> centres;  // trapped spheres first, then wall spheres
  std::vector<Role> roles;
  std::vector<std::int64_t> ids;  // 1 + the sphere's index in the uncarved bed (LIGGGHTS ids start at 1)
  CarveCounts counts;
};

// A trapped sphere's centre stays on its side or enters the band by less than one diameter
// (the wall spheres leave no wider gap), and it touches a wall sphere only within one more
// diameter: wall spheres deeper than `reach` = 2 d below the kept side's face are dropped, d
// the largest diameter of the bed (d_p for a bed of one size).
inline double wall_reach(double largest_diameter) { return 2.0 * largest_diameter; }

// keep_unreachable_wall keeps those too (the cost study of docs/ACCURACY.md).
// regions: the scene's TPMS shell or part solid.
CarvedBed carve(const std::vector<Vec3>& centres, double largest_diameter, const surface::Regions& regions,
                surface::Region kept_side, bool keep_unreachable_wall = false);

}  // namespace tpms::packing
