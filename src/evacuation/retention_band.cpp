#include "evacuation/retention_band.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/error.hpp"
#include "common/output_file.hpp"

namespace tpms::evacuation {

double quantile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) throw Error("a quantile of no values");
  const double h = static_cast<double>(sorted.size() - 1) * p;
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[lo + 1] - sorted[lo]);
}

std::vector<BandRow> retention_band(const std::vector<std::vector<RetentionRow>>& curves) {
  if (curves.empty()) throw Error("a retention band of no realizations");
  const std::vector<RetentionRow>* longest = &curves.front();
  for (const std::vector<RetentionRow>& c : curves) {
    if (c.empty()) throw Error("a retention band of a realization without rows");
    if (c.size() > longest->size()) longest = &c;
  }
  std::vector<BandRow> band;
  std::vector<double> values(curves.size());
  for (std::size_t k = 0; k < longest->size(); ++k) {
    const std::int64_t step = (*longest)[k].step;
    for (std::size_t r = 0; r < curves.size(); ++r) {
      const std::vector<RetentionRow>& c = curves[r];
      const RetentionRow& row = c[std::min(k, c.size() - 1)];  // held at its last output past its end
      if (k < c.size() && row.step != step)
        throw Error("realization " + std::to_string(r + 1) + " has an output at step " + std::to_string(row.step) +
                    " where another has step " + std::to_string(step) + " (not one output schedule)");
      values[r] = row.percent;
    }
    const std::vector<RetentionRow>& first = curves.front();
    const double t_norm =
        k < first.size() ? first[k].t_norm : (*longest)[k].t_norm;  // past the first's end: the longest's
    std::sort(values.begin(), values.end());
    band.push_back({step, t_norm, quantile(values, 0.5), quantile(values, 0.25), quantile(values, 0.75), values.front(),
                    values.back()});
  }
  return band;
}

void write_retention_band(const std::filesystem::path& path, const std::vector<BandRow>& rows) {
  write_file_atomically(path, [&](std::FILE* f) {
    std::fprintf(f, "step,t_norm,median_percent,q1_percent,q3_percent,min_percent,max_percent\n");
    for (const BandRow& r : rows)
      std::fprintf(f, "%lld,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n", static_cast<long long>(r.step), r.t_norm, r.median, r.q1,
                   r.q3, r.min, r.max);
  });
}

}  // namespace tpms::evacuation
