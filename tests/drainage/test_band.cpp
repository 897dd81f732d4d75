// The drain map's band (drainage/drain_map.hpp, docs/DRAIN_MAP.md "The band"): a straight
// vertical channel mapped at the two ends of a rule's band of widths. Narrower than where every
// packing clogs it stays at both ends; wider than where every one flows it drains at both;
// between, it stays at the wide end only, so all of it is a coin toss, and the expected value
// is the trapezoid rule over the three maps.
#include <gtest/gtest.h>

#include "common/error.hpp"
#include "drainage/drain_map.hpp"
#include "drainage/void_space.hpp"

namespace tpms::drainage {
namespace {

std::vector<VoxelClass> channel_map(int w, double critical_width) {
  const voxel::VoxelGrid g(surface::Box{Vec3::Zero(), Vec3(24, 24, 30)}, 1.0, "test");
  std::vector<std::uint8_t> is_void(g.count());
  for (std::size_t v = 0; v < g.count(); ++v) {
    const std::array<int, 3> c = g.cell(v);
    is_void[v] = c[0] >= 4 && c[0] < 4 + w && c[1] >= 4 && c[1] < 4 + w;
  }
  return ThroatMap(void_space(g, std::move(is_void)), critical_width).classify(Vec3::UnitZ(), 30.0);
}

TEST(DrainBand, AChannelInsideTheBandIsACoinTossAndOneOutsideItIsNot) {
  Rule rule;
  rule.clog_width_dp = 6.0, rule.critical_width_dp = 9.0, rule.flow_width_dp = 12.0;
  struct Case {
    int width;
    double at_clog, at_critical, at_flow, expected;
    std::size_t uncertain_per_voxel;  // 1: every void voxel, 0: none
  };
  for (const Case& c : {Case{4, 100, 100, 100, 100, 0}, Case{8, 0, 100, 100, 75, 1}, Case{10, 0, 0, 100, 25, 1},
                        Case{14, 0, 0, 0, 0, 0}}) {
    const std::vector<VoxelClass> mid = channel_map(c.width, rule.critical_width_dp);
    const Retained at_critical = count_classes(mid, Vec3::UnitZ(), "[001]");
    const Band b =
        band_of(rule, channel_map(c.width, rule.clog_width_dp), channel_map(c.width, rule.flow_width_dp), at_critical);
    const std::size_t hollow = at_critical.void_voxels();
    ASSERT_EQ(hollow, static_cast<std::size_t>(c.width * c.width * 30));
    EXPECT_DOUBLE_EQ(b.at_clog.retained_percent(), c.at_clog) << "width " << c.width;
    EXPECT_DOUBLE_EQ(at_critical.retained_percent(), c.at_critical) << "width " << c.width;
    EXPECT_DOUBLE_EQ(b.at_flow.retained_percent(), c.at_flow) << "width " << c.width;
    EXPECT_DOUBLE_EQ(b.expected_percent(at_critical), c.expected) << "width " << c.width;
    EXPECT_EQ(b.uncertain_voxels(), c.uncertain_per_voxel * hollow) << "width " << c.width;
    // "stays" counts the ends at which each voxel keeps its powder; the solid is 0.
    const int both = (c.at_clog == 100) + (c.at_flow == 100);
    for (std::size_t v = 0; v < mid.size(); ++v) {
      ASSERT_EQ(b.stays[v], mid[v] == VoxelClass::Solid ? 0 : both) << "width " << c.width << " voxel " << v;
    }
  }
  EXPECT_THROW(band_of(rule, channel_map(4, 6.0), std::vector<VoxelClass>(3), Retained{}), Error);
}

}  // namespace
}  // namespace tpms::drainage
