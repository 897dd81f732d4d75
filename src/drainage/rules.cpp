#include "drainage/rules.hpp"

#include <cstdio>
#include <cstdlib>

#include "common/csv_table.hpp"
#include "common/error.hpp"
#include "common/number_text.hpp"

namespace tpms::drainage {
namespace {

constexpr const char* kHeader =
    "kc_kJ_per_m3,clog_width_dp,critical_width_dp,flow_width_dp,repose_deg,width_source,repose_source";

std::string fmt(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", x);
  return b;
}

}  // namespace

RuleTable RuleTable::read(const std::filesystem::path& path) {
  const CsvTable csv = [&] {
    try {
      return CsvTable::read(path);
    } catch (const Error& e) {
      throw Error("drain rules " + std::string(e.what()));
    }
  }();
  std::string header;
  for (const std::string& c : csv.columns()) header += (header.empty() ? "" : ",") + c;
  if (header != kHeader) throw Error("drain rules " + path.string() + ": the header must be " + std::string(kHeader));
  RuleTable t;
  t.path_ = path;
  const std::string spread_key = "# size spread:";
  for (const std::string& line : csv.comments()) {
    if (line.rfind("# material:", 0) == 0) t.material_ = line.substr(std::string("# material:").size() + 1);
    if (line.rfind(spread_key, 0) == 0) {
      std::string value = line.substr(spread_key.size());
      value.erase(0, value.find_first_not_of(' '));
      char* end = nullptr;
      t.size_spread_ = std::strtod(value.c_str(), &end);
      if (end == value.c_str() || !(t.size_spread_ >= 0.0 && t.size_spread_ < 10.0))
        throw Error("drain rules " + path.string() + ": the size spread '" + value +
                    "' is not allowed (allowed: sigma of ln d, a number from 0; 0 is one size)");
    }
  }
  for (std::size_t row = 0; row < csv.rows(); ++row) {
    RuleRow r{csv.number(row, "kc_kJ_per_m3"),  csv.number(row, "clog_width_dp"), csv.number(row, "critical_width_dp"),
              csv.number(row, "flow_width_dp"), csv.number(row, "repose_deg"),    csv.text(row, "width_source"),
              csv.text(row, "repose_source")};
    const std::string where = csv.where(row);
    if (!t.rows_.empty() && !(r.kc > t.rows_.back().kc))
      throw Error(where + ": k_c " + fmt(r.kc) + " does not increase (allowed: rows in increasing k_c)");
    if (!(r.critical_width_dp > 0.0))
      throw Error(where + ": critical width " + fmt(r.critical_width_dp) + " d_p is not allowed (allowed: > 0)");
    if (!(r.clog_width_dp > 0.0 && r.clog_width_dp <= r.critical_width_dp))
      throw Error(where + ": clog width " + fmt(r.clog_width_dp) + " d_p is not allowed (allowed: > 0 and at most " +
                  "the critical width " + fmt(r.critical_width_dp) + ")");
    if (!(r.flow_width_dp >= r.critical_width_dp && r.flow_width_dp < 1e300))
      throw Error(where + ": flow width " + fmt(r.flow_width_dp) + " d_p is not allowed (allowed: finite and at " +
                  "least the critical width " + fmt(r.critical_width_dp) + ")");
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
    return "k_c " + fmt(r.kc) + ": w_c " + fmt(r.critical_width_dp) + " d_p, every packing clogs at " +
           fmt(r.clog_width_dp) + " and flows from " + fmt(r.flow_width_dp) + " (" + r.width_source + "), angle " +
           fmt(r.repose_deg) + " deg (" + r.repose_source + ")";
  };
  if (a.kc == kc || i + 1 == rows_.size())
    return {kc,
            a.clog_width_dp,
            a.critical_width_dp,
            a.flow_width_dp,
            a.repose_deg,
            "the row " + row_text(a) + " of " + path_.string()};
  const RuleRow& b = rows_[i + 1];
  const double f = (kc - a.kc) / (b.kc - a.kc);
  const auto lerp = [f](double x, double y) { return x + f * (y - x); };
  return {
      kc,
      lerp(a.clog_width_dp, b.clog_width_dp),
      lerp(a.critical_width_dp, b.critical_width_dp),
      lerp(a.flow_width_dp, b.flow_width_dp),
      lerp(a.repose_deg, b.repose_deg),
      "interpolated linearly in k_c between the rows " + row_text(a) + " and " + row_text(b) + " of " + path_.string()};
}

}  // namespace tpms::drainage
