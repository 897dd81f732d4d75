#include "evacuation/retention.hpp"

#include <cstdio>
#include <fstream>
#include <string>

#include "common/error.hpp"
#include "common/output_file.hpp"

namespace tpms::evacuation {

namespace {
constexpr const char* kHeader = "step,t_s,t_norm,count,retention_percent,kinetic_energy_J";
}

void write_retention(const std::filesystem::path& path, const std::vector<RetentionRow>& rows) {
  write_file_atomically(path, [&](std::FILE* f) {
    std::fprintf(f, "%s\n", kHeader);
    for (const RetentionRow& r : rows)
      std::fprintf(f, "%lld,%.9g,%.6f,%lld,%.6f,%.17g\n", static_cast<long long>(r.step), r.time, r.t_norm,
                   static_cast<long long>(r.count), r.percent, r.kinetic_energy);
  });
}

std::vector<RetentionRow> read_retention(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line) || line != kHeader)
    throw Error("'" + path.string() + "' is not a retention.csv (missing or damaged)");
  std::vector<RetentionRow> rows;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    RetentionRow r{};
    long long step = 0, count = 0;
    if (std::sscanf(line.c_str(), "%lld,%lf,%lf,%lld,%lf,%lf", &step, &r.time, &r.t_norm, &count, &r.percent,
                    &r.kinetic_energy) != 6)
      throw Error("'" + path.string() + "':" + std::to_string(number) + ": damaged row");
    r.step = step;
    r.count = count;
    rows.push_back(r);
  }
  return rows;
}

}  // namespace tpms::evacuation
