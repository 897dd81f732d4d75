// retention_band.hpp: the quantiles are numpy's default (linear between order statistics), the
// band holds an at-rest realization at its last output, and curves off one schedule are refused.
#include <gtest/gtest.h>

#include "common/error.hpp"
#include "evacuation/retention_band.hpp"

namespace tpms::evacuation {
namespace {

std::vector<RetentionRow> curve(const std::vector<double>& percents) {
  std::vector<RetentionRow> rows;
  for (std::size_t k = 0; k < percents.size(); ++k)
    rows.push_back({static_cast<std::int64_t>(100 * k), 1e-3 * static_cast<double>(k), 0.1 * static_cast<double>(k), 0,
                    percents[k], 0.0});
  return rows;
}

TEST(RetentionBand, QuantilesAreLinearBetweenOrderStatistics) {
  // numpy.quantile([1, 2, 4, 8], [0, .25, .5, .75, 1]) = 1, 1.75, 3, 5, 8
  const std::vector<double> v = {1, 2, 4, 8};
  EXPECT_DOUBLE_EQ(quantile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile(v, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(quantile(v, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(quantile(v, 0.75), 5.0);
  EXPECT_DOUBLE_EQ(quantile(v, 1.0), 8.0);
  EXPECT_DOUBLE_EQ(quantile({7}, 0.5), 7.0);
  EXPECT_THROW(quantile({}, 0.5), Error);
}

TEST(RetentionBand, IsTheOrderStatisticsWithAnAtRestRealizationHeld) {
  // The third realization ended at rest after two outputs: it holds 60 at the third.
  const std::vector<BandRow> band = retention_band({curve({100, 50, 30}), curve({100, 70, 10}), curve({100, 60})});
  ASSERT_EQ(band.size(), 3u);
  EXPECT_EQ(band[2].step, 200);
  EXPECT_DOUBLE_EQ(band[2].t_norm, 0.2);
  EXPECT_DOUBLE_EQ(band[1].median, 60.0);
  EXPECT_DOUBLE_EQ(band[1].q1, 55.0);
  EXPECT_DOUBLE_EQ(band[1].q3, 65.0);
  EXPECT_DOUBLE_EQ(band[2].min, 10.0);
  EXPECT_DOUBLE_EQ(band[2].median, 30.0);
  EXPECT_DOUBLE_EQ(band[2].max, 60.0);
  EXPECT_DOUBLE_EQ(band[0].min, 100.0);
}

TEST(RetentionBand, RefusesCurvesOffOneScheduleAndNoCurves) {
  std::vector<RetentionRow> odd = curve({100, 50});
  odd[1].step = 150;
  EXPECT_THROW(retention_band({curve({100, 50}), odd}), Error);
  EXPECT_THROW(retention_band({}), Error);
}

}  // namespace
}  // namespace tpms::evacuation
