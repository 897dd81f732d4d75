#pragma once
// summary.json of a finished run (docs/DESIGN.md "One data path"): the scene's setting, the protocol as
// resolved, what the run gave and what it cost. Written the same way for a tpms_dem run and for
// a LIGGGHTS run read back by `tpms_dem import-run`, so downstream tools read either.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "config/scene_config.hpp"
#include "dem/simulation.hpp"
#include "evacuation/diagnostics.hpp"
#include "evacuation/retention.hpp"

namespace tpms::evacuation {

// What the engine that made the run knows about it.
struct RunFacts {
  std::string engine;  // "tpms_dem 0.1.0", or the LIGGGHTS version and who read it back
  std::string wall_description;
  std::int64_t trapped_initial = 0;
  std::size_t sdf_start_contacts = 0;
  std::size_t leaked_through_wall = 0;
  std::string kernel;
  int threads = 1;  // threads, or MPI processes
  double wall_seconds = 0.0;
  double particle_steps = 0.0;                     // Σ over the steps of the mobile spheres present
  int segments = 1;                                // runs the wall time was spent in (resumes, LIGGGHTS run commands)
  std::optional<dem::StepTimes> times;             // where the wall time went (tpms_dem)
  std::optional<std::int64_t> neighbour_rebuilds;  // absent where the engine's log does not say
  std::vector<PaperTimeRecord> paper;
  // The trapped spheres in each cell of the array (cell_retention.hpp's order) at t = 0 and at
  // the end.
  std::vector<std::int64_t> cells_initial, cells_final;
};

// Writes path atomically; last is the run's last retention row.
void write_summary(const std::filesystem::path& path, const config::SceneConfig& config, const RetentionRow& last,
                   const RunFacts& facts);

}  // namespace tpms::evacuation
