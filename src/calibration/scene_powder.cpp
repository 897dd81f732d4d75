#include "calibration/scene_powder.hpp"

#include "common/error.hpp"

namespace tpms::calibration {

packing::Bed scene_bed(const config::SceneConfig& c, const surface::Box& box, std::uint64_t seed,
                       std::optional<double> packing_fraction) {
  if (c.poured_packing && !packing_fraction)
    throw Error("bed.packing_fraction = \"poured\" is measured before a test's bed is packed (PHYSICS.md §10)");
  packing::BedOptions o;
  o.box = box;
  o.diameter = c.diameter;
  o.sizes = c.sizes;
  o.packing_fraction = packing_fraction.value_or(c.packing_fraction);
  o.max_overlap = c.max_overlap;
  o.seed = seed;
  return packing::pack_random_bed(o);
}

dem::SimulationConfig scene_engine(const config::SceneConfig& c, double kc, int threads) {
  dem::SimulationConfig config;
  config.material = c.material;
  config.material.cohesion_energy_density = kc;
  config.time_step = c.run.time_step;
  config.skin = c.run.skin;
  config.threads = threads;
  return config;
}

}  // namespace tpms::calibration
