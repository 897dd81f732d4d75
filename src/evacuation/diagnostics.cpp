#include "evacuation/diagnostics.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "common/error.hpp"
#include "common/output_file.hpp"

namespace tpms::evacuation {

void Histogram::add(double value) {
  const std::size_t bins = counts.size() - 2;
  double u = logarithmic ? (value > 0.0 ? std::log10(value) : -INFINITY) : value;
  if (u < lo) ++counts.front();
  else if (u >= hi) ++counts.back();
  else ++counts[1 + std::min(bins - 1, static_cast<std::size_t>((u - lo) / (hi - lo) * bins))];
}

namespace {

std::filesystem::path slice_path(const std::filesystem::path& dir, int index) {
  return dir / ("slice_" + std::to_string(index) + ".csv");
}

void write_histogram(std::FILE* f, const char* name, const Histogram& h) {
  const std::size_t bins = h.counts.size() - 2;
  const auto edge = [&](std::size_t k) {
    const double u = h.lo + (h.hi - h.lo) * static_cast<double>(k) / static_cast<double>(bins);
    return h.logarithmic ? std::pow(10.0, u) : u;
  };
  std::fprintf(f, "%s,-inf,%.6g,%lld\n", name, edge(0), static_cast<long long>(h.counts.front()));
  for (std::size_t k = 0; k < bins; ++k)
    std::fprintf(f, "%s,%.6g,%.6g,%lld\n", name, edge(k), edge(k + 1), static_cast<long long>(h.counts[k + 1]));
  std::fprintf(f, "%s,%.6g,inf,%lld\n", name, edge(bins), static_cast<long long>(h.counts.back()));
}

}  // namespace

PaperTimeRecord observe_paper_time(const ObservedState& state, int index, const Scales& scales, double diameter,
                                   double density, const std::filesystem::path& dir) {
  PaperTimeRecord r{index, state.time / scales.time(), state.step, 0.0, 0, 0};
  const dem::Snapshot& s = state.particles;
  const double v_scale = scales.velocity();
  for (std::size_t i = 0; i < s.id.size(); ++i)
    if (!s.frozen[i]) r.peak_speed = std::max(r.peak_speed, s.v[i].norm() / v_scale);
  write_file_atomically(slice_path(dir, index), [&](std::FILE* f) {
    std::fprintf(f, "# step=%lld t_norm=%.6f peak_speed_norm=%.9g\n", static_cast<long long>(r.step), r.t_norm,
                 r.peak_speed);
    std::fprintf(f, "id,x_mm,z_mm,vx_norm,vz_norm\n");
    for (std::size_t i = 0; i < s.id.size(); ++i) {
      if (s.frozen[i] || std::abs(s.x[i].y()) >= s.radius[i]) continue;  // spheres cut by y = 0
      ++r.slice_count;
      std::fprintf(f, "%lld,%.6f,%.6f,%.6g,%.6g\n", static_cast<long long>(s.id[i]), s.x[i].x() * 1e3, s.x[i].z() * 1e3,
                   s.v[i].x() / v_scale, s.v[i].z() / v_scale);
    }
  });

  // δ/d_p linear in [0, 0.05), F/F_g logarithmic in [10⁻³, 10³).
  Histogram overlap{0.0, 0.05, false, std::vector<std::int64_t>(102, 0)};
  Histogram force{-3.0, 3.0, true, std::vector<std::int64_t>(122, 0)};
  const double weight = density * M_PI / 6.0 * diameter * diameter * diameter * scales.gravity;
  std::size_t with_wall = 0;  // a frozen wall particle or an SDF wall as the partner
  for (const dem::Contact& c : state.contacts) {
    ++r.contacts;
    with_wall += c.partner_frozen || c.id_j < 0;
    overlap.add(c.overlap / diameter);
    force.add(c.force.norm() / weight);
  }
  write_file_atomically(dir / ("histogram_" + std::to_string(index) + ".csv"), [&](std::FILE* f) {
    std::fprintf(f, "# step=%lld t_norm=%.6f contacts=%zu wall_contacts=%zu\n", static_cast<long long>(r.step),
                 r.t_norm, r.contacts, with_wall);
    std::fprintf(f, "quantity,bin_lo,bin_hi,count\n");
    write_histogram(f, "overlap_over_d", overlap);
    write_histogram(f, "force_over_weight", force);
  });
  return r;
}

PaperTimeRecord read_paper_time(const std::filesystem::path& dir, int index) {
  std::ifstream in(slice_path(dir, index));
  std::string header;
  long long step = 0;
  PaperTimeRecord r{index, 0.0, 0, 0.0, 0, 0};
  if (!std::getline(in, header) ||
      std::sscanf(header.c_str(), "# step=%lld t_norm=%lf peak_speed_norm=%lf", &step, &r.t_norm, &r.peak_speed) != 3)
    throw Error("cannot resume: '" + slice_path(dir, index).string() + "' is missing or damaged");
  r.step = step;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) r.slice_count += !line.empty();
  return r;
}

}  // namespace tpms::evacuation
