#include "drainage/rules.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "common/error.hpp"
#include "common/number_text.hpp"

namespace tpms::drainage {
namespace {

constexpr const char* kHeader = "kc_kJ_per_m3,critical_width_dp,repose_deg,width_source,repose_source";

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) f.push_back(field);
  return f;
}

double number(const std::string& text, const std::string& where) {
  std::size_t used = 0;
  double x = 0.0;
  try {
    x = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(x)) throw Error(where + ": '" + text + "' is not a number");
  return x;
}

std::string fmt(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", x);
  return b;
}

}  // namespace

RuleTable RuleTable::read(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw Error("drain rules " + path.string() + ": cannot be read");
  RuleTable t;
  t.path_ = path;
  std::string line;
  bool header = false;
  for (int number_of_line = 1; std::getline(in, line); ++number_of_line) {
    const std::string where = path.string() + " line " + std::to_string(number_of_line);
    if (line.empty()) continue;
    if (line[0] == '#') {
      if (line.rfind("# material:", 0) == 0) t.material_ = line.substr(std::string("# material:").size() + 1);
      continue;
    }
    if (!header) {
      if (line != kHeader) throw Error(where + ": the header must be " + std::string(kHeader));
      header = true;
      continue;
    }
    const std::vector<std::string> f = split(line);
    if (f.size() != 5)
      throw Error(where + ": " + std::to_string(f.size()) + " fields (allowed: 5, no commas in a source)");
    RuleRow r{number(f[0], where), number(f[1], where), number(f[2], where), f[3], f[4]};
    if (!t.rows_.empty() && !(r.kc > t.rows_.back().kc))
      throw Error(where + ": k_c " + fmt(r.kc) + " does not increase (allowed: rows in increasing k_c)");
    if (!(r.critical_width_dp > 0.0))
      throw Error(where + ": critical width " + fmt(r.critical_width_dp) + " d_p is not allowed (allowed: > 0)");
    if (!(r.repose_deg >= 0.0 && r.repose_deg <= 90.0))
      throw Error(where + ": angle of repose " + fmt(r.repose_deg) + " deg is not allowed (allowed: 0 to 90)");
    t.rows_.push_back(r);
  }
  if (t.rows_.empty()) throw Error("drain rules " + path.string() + ": no rows");
  return t;
}

Rule RuleTable::at(double kc) const {
  const RuleRow& first = rows_.front();
  const RuleRow& last = rows_.back();
  if (!(kc >= first.kc && kc <= last.kc))
    throw Error("k_c = " + fmt(kc) + " kJ/m^3 is outside the drain rules of " + path_.string() +
                " (allowed: " + fmt(first.kc) + " to " + fmt(last.kc) + " kJ/m^3, where they were measured)");
  std::size_t i = 0;
  while (i + 1 < rows_.size() && rows_[i + 1].kc <= kc) ++i;
  const RuleRow& a = rows_[i];
  const auto row_text = [](const RuleRow& r) {
    return "k_c " + fmt(r.kc) + ": w_c " + fmt(r.critical_width_dp) + " d_p (" + r.width_source + "), angle " +
           fmt(r.repose_deg) + " deg (" + r.repose_source + ")";
  };
  if (a.kc == kc || i + 1 == rows_.size())
    return {kc, a.critical_width_dp, a.repose_deg, "the row " + row_text(a) + " of " + path_.string()};
  const RuleRow& b = rows_[i + 1];
  const double f = (kc - a.kc) / (b.kc - a.kc);
  return {
      kc, a.critical_width_dp + f * (b.critical_width_dp - a.critical_width_dp),
      a.repose_deg + f * (b.repose_deg - a.repose_deg),
      "interpolated linearly in k_c between the rows " + row_text(a) + " and " + row_text(b) + " of " + path_.string()};
}

}  // namespace tpms::drainage
