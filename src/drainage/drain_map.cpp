#include "drainage/drain_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include <nlohmann/json.hpp>

#include "common/error.hpp"
#include "common/output_file.hpp"
#include "surface/tpms_type.hpp"

namespace tpms::drainage {

Retained count_classes(const std::vector<VoxelClass>& classes, const Vec3& up, const std::string& label) {
  Retained r{up, label, {}};
  for (const VoxelClass c : classes) ++r.voxels[static_cast<int>(c)];
  return r;
}

std::size_t Band::uncertain_voxels() const {
  return static_cast<std::size_t>(std::count(stays.begin(), stays.end(), std::uint8_t{1}));
}

Band band_of(const Rule& rule, const std::vector<VoxelClass>& at_clog, const std::vector<VoxelClass>& at_flow,
             const Retained& direction) {
  if (at_clog.size() != at_flow.size()) throw Error("the band's two maps are not of one grid");
  Band b{rule.clog_width_dp, rule.flow_width_dp, count_classes(at_clog, direction.up, direction.label),
         count_classes(at_flow, direction.up, direction.label), std::vector<std::uint8_t>(at_clog.size())};
  const auto stays = [](VoxelClass c) { return c != VoxelClass::Solid && c != VoxelClass::Drains; };
  for (std::size_t v = 0; v < at_clog.size(); ++v)
    b.stays[v] = static_cast<std::uint8_t>(stays(at_clog[v]) + stays(at_flow[v]));
  return b;
}

double powder_mass(const config::SceneConfig& config, double volume) {
  if (config.poured_packing)
    throw Error("bed.packing_fraction = \"poured\" is measured before the powder's mass (PHYSICS.md §10)");
  return config.packing_fraction * config.material.density * volume;
}

std::vector<Vec3> sphere_directions(int n) {
  std::vector<Vec3> out;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = n == 1 ? 1.0 : 1.0 - 2.0 * i / (n - 1.0);
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    out.push_back(Vec3(r * std::cos(golden * i), r * std::sin(golden * i), z));
  }
  return out;
}

namespace {

nlohmann::ordered_json vec(const Vec3& x) { return nlohmann::ordered_json::array({x[0], x[1], x[2]}); }

}  // namespace

void write_summary(const std::filesystem::path& path, const config::SceneConfig& config, const Rule& rule,
                   const voxel::VoxelGrid& grid, const Retained& map, const std::vector<Region>& regions,
                   const std::vector<Retained>& ranking, const Band* band, double seconds) {
  const double cell = std::pow(grid.voxel(), 3);
  nlohmann::ordered_json j;
  j["type"] = config.shell.part ? std::string("part") : std::string(surface::type_name(config.shell.type));
  if (config.shell.part) j["part_stl"] = config.shell.part->source.string();
  else j["cells"] = surface::cells_text(config.shell.cells);
  j["cell_size_m"] = config.shell.cell_size;
  j["d_p_m"] = config.diameter;
  j["kc_kJ_per_m3"] = rule.kc;
  j["critical_width_dp"] = rule.critical_width_dp;
  j["clog_width_dp"] = rule.clog_width_dp;
  j["flow_width_dp"] = rule.flow_width_dp;
  j["repose_deg"] = rule.repose_deg;
  j["rule"] = rule.explanation;
  j["voxel_m"] = grid.voxel();
  j["voxel_dp"] = grid.voxel() / config.diameter;
  j["grid"] = nlohmann::ordered_json::array({grid.n()[0], grid.n()[1], grid.n()[2]});
  j["up"] = vec(map.up);
  j["void_volume_m3"] = map.void_voxels() * cell;
  j["packing_fraction"] = config.packing_fraction;  // of the powder's masses (a number, or the poured φ)
  j["powder_mass_kg"] = powder_mass(config, map.void_voxels() * cell);
  j["retained_percent"] = map.retained_percent();
  j["retained_volume_m3"] = map.retained_voxels() * cell;
  j["retained_mass_kg"] = powder_mass(config, map.retained_voxels() * cell);
  nlohmann::ordered_json by_class;
  for (int c = 1; c < kClasses; ++c) {
    const double v = map.voxels[c] * cell;
    by_class[class_name(static_cast<VoxelClass>(c))] = {
        {"volume_m3", v},
        {"mass_kg", powder_mass(config, v)},
        {"percent_of_void", map.void_voxels() ? 100.0 * map.voxels[c] / map.void_voxels() : 0.0}};
  }
  j["classes"] = by_class;
  nlohmann::ordered_json largest = nlohmann::ordered_json::array();
  for (const Region& r : regions)
    largest.push_back({{"class", class_name(r.kind)},
                       {"volume_m3", r.voxels * cell},
                       {"mass_kg", powder_mass(config, r.voxels * cell)},
                       {"centroid_m", vec(r.centroid)},
                       {"box_lo_m", vec(r.lo)},
                       {"box_hi_m", vec(r.hi)}});
  j["largest_regions"] = largest;
  if (ranking.size() > 1) {
    j["orientations"] = ranking.size();
    j["best_up"] = vec(ranking.front().up);
    j["best_label"] = ranking.front().label;
    j["best_retained_percent"] = ranking.front().retained_percent();
  }
  if (band) {
    const double n = static_cast<double>(std::max<std::size_t>(1, map.void_voxels()));
    j["band"] = {{"up", vec(map.up)},
                 {"clog_width_dp", band->clog_width_dp},
                 {"flow_width_dp", band->flow_width_dp},
                 {"retained_percent_at_clog_width", band->at_clog.retained_percent()},
                 {"retained_percent_at_flow_width", band->at_flow.retained_percent()},
                 {"expected_retained_percent", band->expected_percent(map)},
                 {"uncertain_percent_of_void", 100.0 * static_cast<double>(band->uncertain_voxels()) / n}};
  }
  j["wall_time_s"] = seconds;
  write_text_atomically(path, j.dump(2) + "\n");
}

void write_ranking(const std::filesystem::path& path, const config::SceneConfig& config, double voxel_volume,
                   const std::vector<Retained>& ranking) {
  write_file_atomically(path, [&](std::FILE* f) {
    std::fprintf(f,
                 "rank,direction,up_x,up_y,up_z,retained_percent,retained_mass_kg,pocket_percent,throat_percent,"
                 "enclosed_percent\n");
    for (std::size_t i = 0; i < ranking.size(); ++i) {
      const Retained& r = ranking[i];
      const double n = static_cast<double>(std::max<std::size_t>(1, r.void_voxels()));
      std::fprintf(f, "%zu,%s,%.6f,%.6f,%.6f,%.4f,%.6g,%.4f,%.4f,%.4f\n", i + 1, r.label.c_str(), r.up[0], r.up[1],
                   r.up[2], r.retained_percent(), powder_mass(config, r.retained_voxels() * voxel_volume),
                   100.0 * r.voxels[2] / n, 100.0 * r.voxels[3] / n, 100.0 * r.voxels[4] / n);
    }
  });
}

void write_vti(const std::filesystem::path& path, const voxel::VoxelGrid& grid, const std::vector<VoxelClass>& classes,
               const Band* band) {
  if (band && band->stays.size() != classes.size()) throw Error("the band's map is not of the map's grid");
  write_file_atomically(path, [&](std::FILE* f) {
    const std::array<int, 3>& n = grid.n();
    const Vec3& o = grid.lo();
    const double h = grid.voxel();
    const std::uint64_t bytes = classes.size();
    std::fprintf(f,
                 "<?xml version=\"1.0\"?>\n"
                 "<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
                 "<ImageData WholeExtent=\"0 %d 0 %d 0 %d\" Origin=\"%.9g %.9g %.9g\" Spacing=\"%.9g %.9g %.9g\">\n"
                 "<Piece Extent=\"0 %d 0 %d 0 %d\">\n<CellData Scalars=\"class\">\n"
                 "<DataArray type=\"UInt8\" Name=\"class\" format=\"appended\" offset=\"0\"/>\n",
                 n[0], n[1], n[2], o[0], o[1], o[2], h, h, h, n[0], n[1], n[2]);
    if (band)
      std::fprintf(f, "<DataArray type=\"UInt8\" Name=\"stays\" format=\"appended\" offset=\"%llu\"/>\n",
                   static_cast<unsigned long long>(sizeof bytes + bytes));
    std::fprintf(f, "</CellData>\n</Piece>\n</ImageData>\n<AppendedData encoding=\"raw\">\n_");
    static_assert(sizeof(VoxelClass) == 1);
    std::fwrite(&bytes, sizeof bytes, 1, f);
    std::fwrite(classes.data(), 1, classes.size(), f);
    if (band) {
      std::fwrite(&bytes, sizeof bytes, 1, f);
      std::fwrite(band->stays.data(), 1, band->stays.size(), f);
    }
    std::fprintf(f, "\n</AppendedData>\n</VTKFile>\n");
  });
}

}  // namespace tpms::drainage
