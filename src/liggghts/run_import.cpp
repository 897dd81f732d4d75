#include "liggghts/run_import.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include "common/error.hpp"
#include "common/output_file.hpp"
#include "config/scene_config.hpp"
#include "dem/periodic.hpp"
#include "dem/removal_box.hpp"
#include "dem/simulation_config.hpp"
#include "evacuation/cell_retention.hpp"
#include "evacuation/diagnostics.hpp"
#include "evacuation/evacuation_run.hpp"
#include "evacuation/leakage.hpp"
#include "evacuation/realizations.hpp"
#include "evacuation/retention.hpp"
#include "evacuation/scales.hpp"
#include "evacuation/snapshots.hpp"
#include "evacuation/summary.hpp"
#include "liggghts/data_file.hpp"
#include "liggghts/export.hpp"
#include "packing/scene.hpp"

namespace tpms::liggghts {
namespace fs = std::filesystem;
namespace {

const std::vector<std::string> kAtomColumns = {"id", "x",      "y",      "z",      "vx",    "vy",
                                               "vz", "omegax", "omegay", "omegaz", "radius"};
std::vector<std::string> numbered(const std::string& compute, int n) {
  std::vector<std::string> names;
  for (int k = 1; k <= n; ++k) names.push_back("c_" + compute + "[" + std::to_string(k) + "]");
  return names;
}
const std::vector<std::string> kPairColumns = numbered("pairs", 7);
const std::vector<std::string> kWallPairColumns = numbered("wall_pairs", 13);

// One frame of a LAMMPS text dump: ITEM: TIMESTEP, ITEM: NUMBER OF <what>, ITEM: BOX BOUNDS and
// its three lines, ITEM: <what> and the column names, then the rows.
struct DumpFrame {
  std::int64_t step = 0;
  std::size_t rows = 0, columns = 0;
  std::vector<double> values;  // row-major
  double at(std::size_t row, std::size_t column) const { return values[row * columns + column]; }
};

class LineReader {
 public:
  explicit LineReader(const fs::path& path) : path_(path), in_(path) {
    if (!in_) throw Error("cannot read '" + path.string() + "'");
  }
  std::string where() const { return "'" + path_.string() + "' line " + std::to_string(number_); }
  bool next(std::string& line) {
    if (!std::getline(in_, line)) return false;
    ++number_;
    return true;
  }
  std::string expect(const std::string& prefix) {
    std::string line;
    if (!next(line)) throw Error("'" + path_.string() + "' ends early (expected '" + prefix + "')");
    if (line.rfind(prefix, 0) != 0) throw Error(where() + ": expected '" + prefix + "', found '" + line + "'");
    return line.substr(prefix.size());
  }
  std::int64_t integer() {
    std::string line;
    if (!next(line)) throw Error("'" + path_.string() + "' ends early (expected a count)");
    char* end = nullptr;
    const long long v = std::strtoll(line.c_str(), &end, 10);
    if (end == line.c_str() || *end != '\0' || v < 0)
      throw Error(where() + ": '" + line + "' is not a count (an integer >= 0)");
    return v;
  }

 private:
  fs::path path_;
  std::ifstream in_;
  std::size_t number_ = 0;
};

std::string joined(const std::vector<std::string>& words) {
  std::string s;
  for (const std::string& w : words) s += (s.empty() ? "" : " ") + w;
  return s;
}

DumpFrame read_dump(const fs::path& path, const std::string& what, const std::vector<std::string>& columns) {
  LineReader in(path);
  DumpFrame f;
  in.expect("ITEM: TIMESTEP");
  f.step = in.integer();
  in.expect("ITEM: NUMBER OF " + what);
  f.rows = static_cast<std::size_t>(in.integer());
  in.expect("ITEM: BOX BOUNDS");
  std::string line;
  for (int k = 0; k < 3; ++k)
    if (!in.next(line)) throw Error("'" + path.string() + "' ends early (in ITEM: BOX BOUNDS)");
  std::istringstream names(in.expect("ITEM: " + what));
  std::vector<std::string> found;
  for (std::string w; names >> w;) found.push_back(w);
  if (found != columns)
    throw Error(in.where() + ": columns '" + joined(found) + "', expected '" + joined(columns) +
                "' (the dumps export --liggghts writes)");
  f.columns = columns.size();
  f.values.reserve(f.rows * f.columns);
  for (std::size_t r = 0; r < f.rows; ++r) {
    if (!in.next(line))
      throw Error("'" + path.string() + "' ends after " + std::to_string(r) + " of its " + std::to_string(f.rows) +
                  " rows (a dump cut short)");
    const char* p = line.c_str();
    for (std::size_t c = 0; c < f.columns; ++c) {
      char* end = nullptr;
      const double v = std::strtod(p, &end);
      if (end == p || !std::isfinite(v))
        throw Error(in.where() + ": expected " + std::to_string(f.columns) + " finite numbers, found '" + line + "'");
      f.values.push_back(v);
      p = end;
    }
    while (*p == ' ' || *p == '\t') ++p;
    if (*p != '\0') throw Error(in.where() + ": more than " + std::to_string(f.columns) + " numbers in '" + line + "'");
  }
  while (in.next(line))
    if (line.find_first_not_of(" \t") != std::string::npos)
      throw Error(in.where() + ": more rows than the header's " + std::to_string(f.rows));
  return f;
}

// The dumps of one kind in post/, by step: "<stem>.<step>.txt".
std::map<std::int64_t, fs::path> dumps(const fs::path& dir, const std::string& pattern) {
  const std::string stem = fs::path(pattern).filename().string();
  const std::string head = stem.substr(0, stem.find('*')), tail = stem.substr(stem.find('*') + 1);
  std::map<std::int64_t, fs::path> out;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir / fs::path(pattern).parent_path(), ec)) {
    const std::string name = e.path().filename().string();
    if (name.size() <= head.size() + tail.size() || name.rfind(head, 0) != 0 ||
        name.compare(name.size() - tail.size(), tail.size(), tail) != 0)
      continue;
    const std::string digits = name.substr(head.size(), name.size() - head.size() - tail.size());
    if (digits.find_first_not_of("0123456789") != std::string::npos) continue;
    out[std::stoll(digits)] = e.path();
  }
  return out;
}

// What the LIGGGHTS log says about the run: its version line, the loop times (one per run
// command), the MPI processes and, where every run printed it, the neighbour-list builds.
struct LogFacts {
  std::string version;
  double seconds = 0.0;
  int runs = 0, processes = 0;
  std::optional<std::int64_t> neighbour_builds;
};

LogFacts read_log(const fs::path& case_dir) {
  fs::path path = case_dir / "log.liggghts";
  if (!fs::exists(path)) path = case_dir / "log.lammps";
  if (!fs::exists(path))
    throw Error("'" + case_dir.string() + "' has no log.liggghts or log.lammps (run.sh writes log.liggghts)");
  LineReader in(path);
  LogFacts log;
  std::int64_t builds = 0;
  int build_lines = 0;
  std::string line;
  while (in.next(line)) {
    double t = 0.0;
    int procs = 0;
    long long n = 0;
    if (log.version.empty() && line.rfind("LIGGGHTS (", 0) == 0) {
      log.version = line.substr(10, line.find_first_of(",)") - 10);
    } else if (std::sscanf(line.c_str(), "Loop time of %lf on %d procs", &t, &procs) == 2) {
      log.seconds += t;
      log.processes = procs;
      ++log.runs;
    } else if (std::sscanf(line.c_str(), "Neighbor list builds = %lld", &n) == 1) {
      builds += n;
      ++build_lines;
    }
  }
  if (log.runs == 0)
    throw Error("'" + path.string() + "' has no 'Loop time of' line: the LIGGGHTS run did not finish a run command");
  if (build_lines == log.runs) log.neighbour_builds = builds;
  return log;
}

// The case's own files: the level-set levels and the wall's description (case_info.txt).
struct CaseInfo {
  double c2 = 0.0, c3 = 0.0;
  std::string wall;
};

CaseInfo read_case_info(const fs::path& case_dir) {
  const fs::path path = case_dir / kCaseInfo;
  std::ifstream in(path);
  CaseInfo info;
  std::string key, wall_key;
  in >> key >> info.c2 >> info.c3 >> wall_key;
  std::getline(in >> std::ws, info.wall);
  if (!in || key != "levels" || wall_key != "wall")
    throw Error("'" + path.string() + "' is missing or damaged (export --liggghts writes it)");
  return info;
}

// A dump of the powder in the part's frame, with the spheres present (centre in the cube).
struct PowderState {
  dem::Snapshot present;
  std::int64_t step = 0;
  double time = 0.0;
  double kinetic_energy = 0.0;                          // J, of the present spheres, in the part's frame
  std::unordered_map<std::int64_t, std::size_t> index;  // id → position in present
};

PowderState powder_state(const DumpFrame& f, const config::SceneConfig& c, const dem::Vibration& vibration,
                         const dem::RemovalBox& cube, const dem::PeriodicBox& periodic) {
  PowderState s;
  s.step = f.step;
  s.time = static_cast<double>(f.step) * c.run.time_step;
  const Vec3 u = vibration.displacement(s.time), du = vibration.velocity(s.time);
  for (std::size_t r = 0; r < f.rows; ++r) {
    const Vec3 x = periodic.wrapped(Vec3(f.at(r, 1), f.at(r, 2), f.at(r, 3)) - u);
    if (!cube.contains(x)) continue;
    const Vec3 v = Vec3(f.at(r, 4), f.at(r, 5), f.at(r, 6)) - du;
    const Vec3 omega(f.at(r, 7), f.at(r, 8), f.at(r, 9));
    const double radius = f.at(r, 10);
    const double m = c.material.density * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
    s.kinetic_energy += 0.5 * m * v.squaredNorm() + 0.5 * (0.4 * m * radius * radius) * omega.squaredNorm();
    s.present.id.push_back(static_cast<std::int64_t>(f.at(r, 0)));
    s.present.x.push_back(x);
    s.present.v.push_back(v);
    s.present.omega.push_back(omega);
    s.present.radius.push_back(radius);
    s.present.frozen.push_back(0);
    s.index[s.present.id.back()] = s.present.id.size() - 1;
  }
  return s;
}

// The touching pairs of a contact dump that involve a present powder sphere, each with the
// powder sphere first (the force on it), as dem::Simulation::contacts gives them.
std::vector<dem::Contact> powder_contacts(const DumpFrame& f, const PowderState& powder,
                                          const std::unordered_map<std::int64_t, Vec3>& wall,
                                          const dem::MinimumImage& image) {
  const std::unordered_map<std::int64_t, std::size_t>& index = powder.index;
  const auto position = [&](std::int64_t id) -> std::optional<Vec3> {
    if (const auto it = index.find(id); it != index.end()) return powder.present.x[it->second];
    if (const auto it = wall.find(id); it != wall.end()) return it->second;
    return std::nullopt;  // a powder sphere no longer present
  };
  std::vector<dem::Contact> out;
  for (std::size_t r = 0; r < f.rows; ++r) {
    std::int64_t a = static_cast<std::int64_t>(f.at(r, 0)), b = static_cast<std::int64_t>(f.at(r, 1));
    Vec3 force(f.at(r, 3), f.at(r, 4), f.at(r, 5));
    const double overlap = f.at(r, 6);
    if (!(overlap > 0.0)) continue;
    if (!index.count(a)) std::swap(a, b), force = -force;
    if (!index.count(a)) continue;  // two wall spheres, or no powder sphere present
    const std::optional<Vec3> xb = position(b);
    if (!xb) continue;
    const Vec3 n = image(Vec3(powder.present.x[index.at(a)] - *xb)).normalized();
    out.push_back({a, b, wall.count(b) > 0, overlap, n, force, force.dot(n)});
  }
  return out;
}

// The touching mesh-wall contacts of a present powder sphere (compute wall/gran/local pos id
// force delta: contact point, centre, mesh, triangle, atom id, force, overlap); the wall is
// −1 − mesh, as dem::Simulation::contacts names its walls.
void add_mesh_contacts(const DumpFrame& f, const PowderState& powder, std::vector<dem::Contact>& out) {
  for (std::size_t r = 0; r < f.rows; ++r) {
    const auto id = static_cast<std::int64_t>(f.at(r, 8));
    const double overlap = f.at(r, 12);
    if (!(overlap > 0.0) || !powder.index.count(id)) continue;
    const Vec3 n = (Vec3(f.at(r, 3), f.at(r, 4), f.at(r, 5)) - Vec3(f.at(r, 0), f.at(r, 1), f.at(r, 2))).normalized();
    const Vec3 force(f.at(r, 9), f.at(r, 10), f.at(r, 11));
    out.push_back({id, -1 - static_cast<std::int64_t>(f.at(r, 6)), false, overlap, n, force, force.dot(n)});
  }
}

void import_into(const fs::path& case_dir, const fs::path& run_dir, RunImport& result) {
  const config::SceneConfig c = config::read_scene_config(case_dir / "config.toml");
  const CaseInfo info = read_case_info(case_dir);
  LammpsReadOptions types;
  types.frozen_types = {kStudyTypes.frozen};
  types.mobile_types = {kStudyTypes.mobile};
  const LammpsData data = read_lammps_data(case_dir / "data.liggghts", types);
  const std::map<std::int64_t, fs::path> outputs = dumps(case_dir, kPowderDump);
  if (outputs.empty() || outputs.begin()->first != 0)
    throw Error("'" + (case_dir / "post").string() +
                "' has no powder.0.txt: the LIGGGHTS run of this case has not "
                "started (run it with ./run.sh [NP] in '" +
                case_dir.string() + "')");
  const LogFacts log = read_log(case_dir);

  const dem::Vibration vibration = config::resolved_vibration(c);
  const surface::Box box = surface::clip_box(c.shell);
  const dem::PeriodicBox periodic{c.shell.periodic, box.lo, box.hi};
  dem::RemovalBox cube{box.lo, box.hi};  // open along a periodic axis, where a sphere never leaves
  for (int d = 0; d < 3; ++d)
    if (periodic.axis[d]) cube.lo[d] = -std::numeric_limits<double>::infinity(), cube.hi[d] = -cube.lo[d];
  const evacuation::Scales scales{c.shell.cell_size, dem::kGravity};
  evacuation::LeakWatch leaks(packing::stored_regions(c, info.c2, info.c3), c.kept_side);

  write_text_atomically(run_dir / "config.toml",
                        "# LIGGGHTS run: " + fs::absolute(case_dir).string() + "\n" + config::to_toml(c));
  dem::Snapshot wall_spheres;
  std::unordered_map<std::int64_t, Vec3> wall;
  for (const dem::ParticleInit& p : data.particles) {
    if (!p.frozen) continue;
    wall[p.id] = p.x;
    wall_spheres.id.push_back(p.id);
    wall_spheres.x.push_back(p.x);
    wall_spheres.v.push_back(Vec3::Zero());
    wall_spheres.omega.push_back(Vec3::Zero());
    wall_spheres.radius.push_back(p.radius);
    wall_spheres.frozen.push_back(1);
  }
  evacuation::write_wall(run_dir, wall_spheres);

  std::vector<evacuation::RetentionRow> rows;
  const evacuation::ArrayCells cells(c.shell.cell_size, c.shell.cells);
  std::vector<evacuation::CellCountRow> cell_rows;
  std::vector<evacuation::SnapshotEntry> snapshots;
  double particle_steps = 0.0;
  std::int64_t initial = 0;
  for (const auto& [step, path] : outputs) {
    const DumpFrame frame = read_dump(path, "ATOMS", kAtomColumns);
    if (frame.step != step) throw Error("'" + path.string() + "' holds step " + std::to_string(frame.step));
    const PowderState s = powder_state(frame, c, vibration, cube, periodic);
    const auto count = static_cast<std::int64_t>(s.present.id.size());
    if (rows.empty()) initial = count;
    else particle_steps += static_cast<double>(rows.back().count) * static_cast<double>(step - rows.back().step);
    rows.push_back({step, s.time, s.time / scales.time(), count,
                    initial > 0 ? 100.0 * static_cast<double>(count) / static_cast<double>(initial) : 0.0,
                    s.kinetic_energy});
    cell_rows.push_back({step, rows.back().t_norm, cells.count(s.present)});
    leaks.look(s.present);
    snapshots.push_back(evacuation::write_snapshot(run_dir, s.present, s.step, s.time));
  }
  evacuation::write_retention(run_dir / "retention.csv", rows);
  evacuation::write_cell_retention(run_dir / "retention_cells.csv", cells, cell_rows);
  evacuation::write_snapshot_index(run_dir, snapshots);
  leaks.save(run_dir);

  fs::create_directories(run_dir / "paper_times");
  std::vector<evacuation::PaperTimeRecord> paper;
  const std::map<std::int64_t, fs::path> paper_dumps = dumps(case_dir, kPaperDump);
  const std::map<std::int64_t, fs::path> contact_dumps = dumps(case_dir, kContactDump);
  const bool mesh_wall = c.run.wall == config::WallKind::Sdf;
  const std::map<std::int64_t, fs::path> wall_dumps = dumps(case_dir, kWallContactDump);
  const std::int64_t last = rows.back().step;
  for (int k = 0; k < static_cast<int>(evacuation::kPaperTimes.size()); ++k) {
    const std::int64_t step = std::llround(evacuation::kPaperTimes[k] * scales.time() / c.run.time_step);
    if (step > last || step > c.run.steps) break;
    const auto p = paper_dumps.find(step), q = contact_dumps.find(step);
    if (p == paper_dumps.end() || q == contact_dumps.end())
      throw Error("'" + (case_dir / "post").string() + "' lacks paper." + std::to_string(step) + ".txt or contacts." +
                  std::to_string(step) + ".txt (the paper time t* = " + std::to_string(evacuation::kPaperTimes[k]) +
                  " the run passed)");
    const PowderState s = powder_state(read_dump(p->second, "ATOMS", kAtomColumns), c, vibration, cube, periodic);
    std::vector<dem::Contact> contacts = powder_contacts(read_dump(q->second, "ENTRIES", kPairColumns), s, wall, dem::MinimumImage(periodic));
    if (mesh_wall) {
      const auto w = wall_dumps.find(step);
      if (w == wall_dumps.end())
        throw Error("'" + (case_dir / "post").string() + "' lacks wall_contacts." + std::to_string(step) +
                    ".txt (the mesh wall's contacts at the paper time t* = " +
                    std::to_string(evacuation::kPaperTimes[k]) + ")");
      add_mesh_contacts(read_dump(w->second, "ENTRIES", kWallPairColumns), s, contacts);
    }
    paper.push_back(evacuation::observe_paper_time({s.present, contacts, s.step, s.time}, k + 1, scales, c.diameter,
                                                   c.material.density, run_dir / "paper_times"));
  }

  result.outputs = rows.size();
  result.last_step = last;
  result.final_retention = rows.back().percent;
  result.processes = log.processes;
  result.complete = last >= c.run.steps;
  if (!result.complete) return;
  evacuation::RunFacts f;
  f.engine = (log.version.empty() ? std::string("LIGGGHTS") : log.version) + ", read back by tpms_dem import-run";
  f.wall_description = info.wall;
  f.trapped_initial = initial;
  f.leaked_through_wall = leaks.ids().size();
  std::ifstream script(case_dir / "in.evacuate");
  for (std::string line; std::getline(script, line);)
    if (line.rfind("pair_style ", 0) == 0) f.kernel = "LIGGGHTS " + line.substr(11);
  f.threads = log.processes;
  f.wall_seconds = log.seconds;
  f.particle_steps = particle_steps;
  f.segments = log.runs;
  f.neighbour_rebuilds = log.neighbour_builds;
  f.paper = paper;
  f.cells_initial = cell_rows.front().count;
  f.cells_final = cell_rows.back().count;
  evacuation::write_summary(run_dir / "summary.json", c, rows.back(), f);
}

// The realizations of an exported ensemble, each imported into its realization_<i>/.
void import_ensemble(const fs::path& case_dir, const fs::path& run_dir, const config::SceneConfig& c,
                     RunImport& result) {
  result.realizations = static_cast<int>(c.run.realizations);
  result.complete = true;
  for (int i = 1; i <= result.realizations; ++i) {
    RunImport r;
    const fs::path to = evacuation::realization_dir(run_dir, i);
    evacuation::prepare_run_dir(to, "choose another --out");
    import_into(evacuation::realization_dir(case_dir, i), to, r);
    result.complete = result.complete && r.complete;
    if (i == 1) result.outputs = r.outputs, result.processes = r.processes;
    result.last_step = i == 1 ? r.last_step : std::min(result.last_step, r.last_step);
  }
  const CaseInfo info = read_case_info(evacuation::realization_dir(case_dir, 1));
  evacuation::write_ensemble_files(run_dir, "# LIGGGHTS runs: " + fs::absolute(case_dir).string(), c, info.c2, info.c3,
                                   evacuation::Engine::Liggghts);
  if (result.complete)
    result.final_retention = evacuation::finish_realizations(run_dir, c, result.processes).final_retention;
}

}  // namespace

RunImport import_liggghts_run(const fs::path& case_dir, const fs::path& run_dir) {
  if (!fs::is_directory(case_dir))
    throw Error("'" + case_dir.string() + "' is not a directory (a case written by tpms_dem export --liggghts)");
  const bool ensemble = fs::exists(evacuation::realization_dir(case_dir, 1) / "in.evacuate");
  if (!fs::exists(case_dir / "config.toml") || !(ensemble || fs::exists(case_dir / "in.evacuate")))
    throw Error("'" + case_dir.string() +
                "' is not a case written by tpms_dem export --liggghts (no config.toml "
                "or in.evacuate in it)");
  evacuation::prepare_run_dir(run_dir, "choose another --out");
  RunImport result;
  try {
    const config::SceneConfig c = config::read_scene_config(case_dir / "config.toml");
    if (ensemble && c.run.realizations > 1) import_ensemble(case_dir, run_dir, c, result);
    else import_into(case_dir, run_dir, result);
  } catch (...) {
    std::error_code ec;
    fs::remove_all(run_dir, ec);
    throw;
  }
  return result;
}

}  // namespace tpms::liggghts
