#pragma once
// What a Simulation is built with: the material, the time step, gravity and the part's
// vibration and rotation, the neighbour skin, the removal box, the periodic axes, the guards, the pair kernel's
// precision and the cost-study switches.
#include <optional>

#include "common/vec3.hpp"
#include "dem/material.hpp"
#include "dem/periodic.hpp"
#include "dem/precision.hpp"
#include "dem/removal_box.hpp"
#include "dem/rotation.hpp"
#include "dem/vibration.hpp"

namespace tpms::dem {

inline constexpr double kGravity = 9.81;          // g (m/s²), PHYSICS.md §1
inline constexpr double kDefaultTimeStep = 1e-6;  // Δt (s), PHYSICS.md §1
inline constexpr double kDefaultSkin = 5e-6;      // neighbour-list skin (m), PHYSICS.md §1
inline constexpr int kDefaultReorderEvery = 50;   // neighbour rebuilds between spatial re-sorts

struct KernelSwitches {
  bool cohesion = false;      // the SJKR kernel even when k_c = 0
  bool rolling = false;       // the CDT kernel even when μ_r = 0
  bool frozen_pairs = false;  // list and evaluate frozen–frozen pairs, forces discarded (LIGGGHTS' fix freeze)
};

struct SimulationConfig {
  Material material = paper_material();
  double time_step = kDefaultTimeStep;
  Vec3 gravity = Vec3(0.0, 0.0, -kGravity);  // (m/s²), PHYSICS.md §1, in the part's frame at t = 0
  Vibration vibration;                       // of the part (PHYSICS.md §7); inactive by default
  Rotation rotation;                         // of the part (PHYSICS.md §7); inactive by default
  double skin = kDefaultSkin;
  std::optional<RemovalBox> removal_box;  // none: particles are never removed; along a periodic axis never
  PeriodicBox periodic;                   // none by default (periodic.hpp)
  // An overlap beyond this fraction of the smaller radius stops the run with an Error. The
  // paper's flows stay below 0.06 (3 % of d_p) and even a 1 m/s impact on a frozen sphere
  // peaks at 0.27 (scaled-down E), so 0.5 only catches a contact that has blown up.
  double max_overlap_fraction = 0.5;
  int threads = 0;                           // 0: OpenMP's default
  int reorder_every = kDefaultReorderEvery;  // neighbour rebuilds between spatial re-sorts of the storage; 0: never
  // Work the scene does not need, done anyway, as a general code does (the cost study of
  // docs/ACCURACY.md); none of it changes a result.
  KernelSwitches switches;
  Precision precision = Precision::Double;  // of the pair kernel (precision.hpp)
};

}  // namespace tpms::dem
