#include "evacuation/summary.hpp"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "common/output_file.hpp"
#include "common/units.hpp"
#include "evacuation/cell_retention.hpp"
#include "evacuation/scales.hpp"

namespace tpms::evacuation {

void write_summary(const std::filesystem::path& path, const config::SceneConfig& config, const RetentionRow& last,
                   const RunFacts& facts) {
  nlohmann::ordered_json j;
  j["type"] = config.shell.part ? std::string("part") : std::string(surface::type_name(config.shell.type));
  if (config.shell.part) j["part_stl"] = config.shell.part->source.string();
  j["cell_size_m"] = config.shell.cell_size;
  j["d_p_m"] = config.diameter;  // a size distribution's reference diameter, its volume median
  j["shell"] = config.shell.part ? std::string("part") : std::string(surface::shell_kind_name(config.shell.kind));
  j["kept_side"] = config::side_name(config.kept_side);
  j["wall"] = config::wall_kind_name(config.run.wall);
  j["wall_description"] = facts.wall_description;
  j["cohesion_kJ_per_m3"] = kilojoules_per_m3(config.material.cohesion_energy_density);
  j["coulomb_cap"] = dem::coulomb_cap_name(config.material.coulomb_cap);
  const config::Protocol& p = config.protocol;
  nlohmann::ordered_json protocol;
  protocol["up"] = {p.up.x(), p.up.y(), p.up.z()};
  if (p.vibrates()) {
    const dem::Vibration v = config::resolved_vibration(config);
    protocol["vibration"] = {{"direction", {v.direction.x(), v.direction.y(), v.direction.z()}},
                             {"frequency_hz", v.frequency},
                             {"sweep_to_hz", v.sweep_to},
                             {"amplitude_m", v.amplitude},
                             {"peak_acceleration_g", v.peak_acceleration() / dem::kGravity},
                             {"start_s", v.start},
                             {"stop_s", v.stop},
                             {"end_s", v.end()}};
  } else {
    protocol["vibration"] = nullptr;
  }
  if (p.rotates()) {
    const dem::Rotation r = config::resolved_rotation(config);
    nlohmann::ordered_json keys = nlohmann::ordered_json::array();
    for (const config::TiltAngle& k : p.tilt) keys.push_back({k.time, k.degrees});
    protocol["rotation"] = {{"centre_m", {r.centre.x(), r.centre.y(), r.centre.z()}},
                            {"rate_rpm", p.rotation_rate},
                            {"axis", {r.spin_axis.x(), r.spin_axis.y(), r.spin_axis.z()}},
                            {"tilt_axis", {r.tilt_axis.x(), r.tilt_axis.y(), r.tilt_axis.z()}},
                            {"tilt_s_deg", keys},
                            {"peak_rate_rad_s", r.max_rate()}};
  } else {
    protocol["rotation"] = nullptr;
  }
  j["protocol"] = protocol;
  const Scales scales{config.shell.cell_size, dem::kGravity};
  j["time_step_s"] = config.run.time_step;
  j["steps"] = config.run.steps;
  j["t_norm_end"] = last.t_norm;
  j["t_norm_requested_end"] = static_cast<double>(config.run.steps) * config.run.time_step / scales.time();
  j["stopped_at_rest"] = last.step < config.run.steps;
  j["trapped_initial"] = facts.trapped_initial;
  j["trapped_final"] = last.count;
  j["final_retention_percent"] = last.percent;
  const std::array<int, 3>& n = config.shell.cells;
  j["cells"] = surface::cells_text(n);
  if (any_periodic(config.shell.periodic)) j["periodic"] = periodic_text(config.shell.periodic);
  const ArrayCells cells(config.shell.cell_size, n);
  nlohmann::ordered_json per_cell = nlohmann::ordered_json::array();
  for (std::size_t c = 0; c < facts.cells_initial.size(); ++c) {
    const std::int64_t start = facts.cells_initial[c], end = facts.cells_final[c];
    const std::array<int, 3> i = cells.index(static_cast<int>(c));
    per_cell.push_back(
        {{"cell", {i[0], i[1], i[2]}},
         {"trapped_initial", start},
         {"trapped_final", end},
         {"final_retention_percent", start > 0 ? 100.0 * static_cast<double>(end) / static_cast<double>(start) : 0.0}});
  }
  j["cell_retention"] = per_cell;
  j["sdf_start_contacts"] = facts.sdf_start_contacts;
  j["leaked_through_wall"] = facts.leaked_through_wall;
  j["kernel"] = facts.kernel;
  j["threads"] = facts.threads;
  j["wall_time_s"] = facts.wall_seconds;
  j["particle_steps_per_s"] = facts.particle_steps / std::max(1e-9, facts.wall_seconds);
  j["segments"] = facts.segments;
  if (facts.times)
    j["seconds_in"] = {{"integration", facts.times->integration},
                       {"neighbour_rebuilds", facts.times->rebuilds},
                       {"forces", facts.times->forces}};
  if (facts.neighbour_rebuilds) j["neighbour_rebuilds"] = *facts.neighbour_rebuilds;
  nlohmann::ordered_json times = nlohmann::json::array(), peaks = nlohmann::json::array();
  for (const PaperTimeRecord& r : facts.paper) {
    times.push_back(r.t_norm);
    peaks.push_back(r.peak_speed);
  }
  j["paper_times_t_norm"] = times;
  j["peak_speed_norm"] = peaks;
  j["version"] = facts.engine;
  write_text_atomically(path, j.dump(2) + "\n");
}

}  // namespace tpms::evacuation
