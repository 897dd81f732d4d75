// The drain map's rule table (data/drain_rules.csv): rows read, interpolated linearly in k_c,
// refused outside them and when malformed; the bundled table reads.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "common/error.hpp"
#include "drainage/rules.hpp"

namespace tpms::drainage {
namespace {

namespace fs = std::filesystem;
const char* kHeader =
    "kc_kJ_per_m3,clog_width_dp,critical_width_dp,flow_width_dp,repose_deg,width_source,repose_source\n";

fs::path table(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("tpms_rules_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}
std::string refusal(const fs::path& p) {
  try {
    RuleTable::read(p);
  } catch (const Error& e) {
    return e.what();
  }
  return "accepted";
}

TEST(DrainRules, RowsAreInterpolatedLinearlyInKcAndRefusedOutsideThem) {
  const fs::path p = table("ok.csv", std::string("# material: test powder\n") + kHeader +
                                         "0,3,4,5,26,hoppers A,heaps A\n20,8,10,12,34,hoppers B,heaps B\n");
  const RuleTable t = RuleTable::read(p);
  EXPECT_EQ(t.material(), "test powder");
  EXPECT_EQ(t.size_spread(), 0.0);  // no "# size spread:" line: one size
  const RuleTable spread = RuleTable::read(table("spread.csv", std::string("# size spread: 0.31\n") + kHeader +
                                                                   "0,3,4,5,26,hoppers A,heaps A\n"));
  EXPECT_EQ(spread.size_spread(), 0.31);
  for (const char* name : {"drain_rules.csv", "drain_rules_spread_15_45.csv"})  // the bundled tables read
    EXPECT_NO_THROW(RuleTable::read(fs::path(TPMS_SOURCE_DIR) / "data" / name)) << name;
  EXPECT_EQ(RuleTable::read(fs::path(TPMS_SOURCE_DIR) / "data/drain_rules_spread_15_45.csv").size_spread(), 0.31);
  const Rule at0 = t.at(0.0);
  EXPECT_EQ(at0.critical_width_dp, 4.0);
  EXPECT_NE(at0.explanation.find("hoppers A"), std::string::npos);
  const Rule mid = t.at(5.0);
  EXPECT_DOUBLE_EQ(mid.critical_width_dp, 5.5);
  EXPECT_DOUBLE_EQ(mid.clog_width_dp, 4.25);
  EXPECT_DOUBLE_EQ(mid.flow_width_dp, 6.75);
  EXPECT_DOUBLE_EQ(mid.repose_deg, 28.0);
  EXPECT_NE(mid.explanation.find("interpolated"), std::string::npos);
  EXPECT_EQ(t.at(20.0).repose_deg, 34.0);
  try {
    t.at(25.0);
    FAIL() << "k_c 25 accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("k_c = 25 kJ/m^3 is outside the drain rules"), std::string::npos) << e.what();
  }
}

TEST(DrainRules, AMalformedTableIsRefusedNamingItsLine) {
  EXPECT_NE(refusal(table("h.csv", "kc,w\n0,1\n")).find("the header must be"), std::string::npos);
  EXPECT_NE(refusal(table("n.csv", std::string(kHeader) + "0,3,four,5,26,a,b\n"))
                .find("line 2: critical_width_dp 'four' is not a number"),
            std::string::npos);
  EXPECT_NE(
      refusal(table("o.csv", std::string(kHeader) + "10,3,4,5,26,a,b\n5,3,4,5,26,a,b\n")).find("does not increase"),
      std::string::npos);
  EXPECT_NE(refusal(table("w.csv", std::string(kHeader) + "0,0,0,5,26,a,b\n")).find("critical width 0 d_p"),
            std::string::npos);
  EXPECT_NE(refusal(table("c.csv", std::string(kHeader) + "0,5,4,6,26,a,b\n"))
                .find("clog width 5 d_p is not allowed (allowed: > 0 and at most the critical width 4)"),
            std::string::npos);
  EXPECT_NE(refusal(table("l.csv", std::string(kHeader) + "0,3,4,3.5,26,a,b\n"))
                .find("flow width 3.5 d_p is not allowed (allowed: finite and at least the critical width 4)"),
            std::string::npos);
  EXPECT_NE(
      refusal(table("i.csv", std::string(kHeader) + "0,3,4,inf,26,a,b\n")).find("flow_width_dp 'inf' is not a number"),
      std::string::npos);
  EXPECT_NE(refusal(table("a.csv", std::string(kHeader) + "0,3,4,5,95,a,b\n")).find("angle of repose 95"),
            std::string::npos);
  EXPECT_NE(refusal(table("f.csv", std::string(kHeader) + "0,3,4,5,26,a,b,c\n")).find("8 fields"), std::string::npos);
  EXPECT_NE(refusal(table("e.csv", kHeader)).find("no rows"), std::string::npos);
  EXPECT_NE(refusal(table("s.csv", std::string("# size spread: wide\n") + kHeader + "0,3,4,5,26,a,b\n"))
                .find("the size spread 'wide' is not allowed (allowed: sigma of ln d, a number from 0; 0 is one size)"),
            std::string::npos);
  EXPECT_NE(refusal("/nonexistent/rules.csv").find("cannot be read"), std::string::npos);
}

TEST(DrainRules, TheBundledTableReads) {
  const RuleTable t = RuleTable::read(fs::path(TPMS_SOURCE_DIR) / "data/drain_rules.csv");
  EXPECT_EQ(t.rows().front().kc, 0.0);
  for (const RuleRow& r : t.rows()) EXPECT_LT(r.clog_width_dp, r.flow_width_dp) << "k_c " << r.kc;
  EXPECT_FALSE(t.material().empty());
}

}  // namespace
}  // namespace tpms::drainage
