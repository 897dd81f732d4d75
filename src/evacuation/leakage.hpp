#pragma once
// Leakage: a trapped particle whose centre reaches the far side of the
// shell (the region carving deleted; for a part, the solid deeper than its wall thickness) went through the wall, which is too thin or too porous
// for the impacts, or around its end: a sphere whose centre stays just inside an open face of
// the cell can slide along the face over the wall's cut end (docs/ACCURACY.md: cohesive
// spheres on SDF walls do). Looked for at every output; each such particle is counted once,
// listed in the run directory and reported, never silent.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <set>

#include "config/scene_config.hpp"
#include "dem/simulation.hpp"
#include "surface/regions.hpp"

namespace tpms::evacuation {

class LeakWatch {
 public:
  // regions: the scene's shell or part solid (packing::stored_regions); kept_side: the side the
  // trapped spheres are on.
  LeakWatch(std::shared_ptr<const surface::Regions> regions, surface::Region kept_side);
  // Adds the mobile particles of s (those present) now on the far side; returns how many are new.
  std::size_t look(const dem::Snapshot& s);
  const std::set<std::int64_t>& ids() const { return ids_; }
  // leaked_ids.txt of a run directory: one id per line (absent: none leaked).
  void save(const std::filesystem::path& run_dir) const;
  void load(const std::filesystem::path& run_dir);

 private:
  std::shared_ptr<const surface::Regions> regions_;
  surface::Region far_side_;
  std::set<std::int64_t> ids_;
};

}  // namespace tpms::evacuation
