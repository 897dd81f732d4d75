#pragma once
// The drain map's two rules, measured with this project's DEM and kept as a table
// (data/drain_rules.csv, docs/DRAIN_MAP.md): per cohesion k_c, the critical width w_c below
// which an opening holds the powder (hopper drains, tools/orifice_study.sh: the width at which
// half the packings flow), with the band around it that the packings measured (the widest
// opening at which every packing clogged, the narrowest at which every one flowed), and the
// angle of repose a powder surface keeps (the fixed-base heap, tpms_dem calibrate). Between two
// rows all are interpolated linearly in k_c; outside the rows the table has no answer.
#include <filesystem>
#include <string>
#include <vector>

namespace tpms::drainage {

struct RuleRow {
  double kc = 0.0;                          // kJ/m³
  double clog_width_dp = 0.0;               // every packing clogged at this opening (d_p)
  double critical_width_dp = 0.0;           // w_c in d_p: half the packings flow
  double flow_width_dp = 0.0;               // every packing flowed from this opening (d_p)
  double repose_deg = 0.0;                  // 90: a column of it stands
  std::string width_source, repose_source;  // how each was measured: the command and its output
};

struct Rule {
  double kc = 0.0, clog_width_dp = 0.0, critical_width_dp = 0.0, flow_width_dp = 0.0, repose_deg = 0.0;
  std::string explanation;  // which rows, how interpolated, and where they come from
};

class RuleTable {
 public:
  // Throws Error naming the file and line: unreadable, a bad header or number (the size spread's
  // too), k_c not increasing, widths not 0 < clog <= w_c <= flow, an angle outside 0..90, no rows.
  static RuleTable read(const std::filesystem::path& path);
  // Throws Error naming k_c and the range the table covers.
  Rule at(double kc) const;
  const std::vector<RuleRow>& rows() const { return rows_; }
  const std::string& material() const { return material_; }  // the "# material:" line
  // The spread of sizes the rules were measured with, σ of ln d of a log-normal by volume (the
  // "# size spread:" line; 0, or no such line: one size).
  double size_spread() const { return size_spread_; }

 private:
  std::filesystem::path path_;
  std::string material_;
  double size_spread_ = 0.0;
  std::vector<RuleRow> rows_;
};

}  // namespace tpms::drainage
