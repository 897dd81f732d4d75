#pragma once
// retention.csv (PHYSICS.md §5.5): one row per output, retention = trapped spheres still in the
// cube / trapped spheres at t = 0, in percent, against t/√(2L/g), and the kinetic energy of
// the trapped spheres still there (translation and rotation), which tells a run at rest.
#include <cstdint>
#include <filesystem>
#include <vector>

namespace tpms::evacuation {

struct RetentionRow {
  std::int64_t step;
  double time;         // s
  double t_norm;       // t/√(2L/g)
  std::int64_t count;  // trapped spheres present
  double percent;
  double kinetic_energy;  // J
};

// Rewrites the whole file atomically: it is always complete.
void write_retention(const std::filesystem::path& path, const std::vector<RetentionRow>& rows);
// Throws Error if the file is missing or damaged.
std::vector<RetentionRow> read_retention(const std::filesystem::path& path);

}  // namespace tpms::evacuation
