// The rest rule on made-up rows: at rest once, for t* 0.5, no sphere has left and the kinetic
// energy stayed below 1e-4 of its peak; a loss or a stir starts the stretch again.
#include <gtest/gtest.h>

#include "evacuation/rest_watch.hpp"

namespace tpms::evacuation {
namespace {

// Rows every 0.1 of t*: count and energy per row.
std::vector<RetentionRow> rows(const std::vector<std::pair<std::int64_t, double>>& count_energy) {
  std::vector<RetentionRow> out;
  for (std::size_t k = 0; k < count_energy.size(); ++k)
    out.push_back({static_cast<std::int64_t>(k) * 100, 1e-4 * k, 0.1 * k, count_energy[k].first,
                   100.0 * count_energy[k].first / count_energy[0].first, count_energy[k].second});
  return out;
}

TEST(RestWatch, AtRestAfterHalfAUnitOfQuiet) {
  // Peak 1 at t* 0.1, quiet (no loss, energy 1e-5) from t* 0.3: at rest at t* 0.8.
  const auto r = rows({{100, 0}, {90, 1}, {80, 0.5}, {80, 1e-5}, {80, 1e-5}, {80, 1e-5}, {80, 1e-5}, {80, 1e-5},
                       {80, 1e-5}, {80, 1e-5}});
  EXPECT_EQ(first_rest_row(r), 7u);
}

TEST(RestWatch, ALossOrAStirStartsTheStretchAgain) {
  // A sphere leaves at t* 0.5, and at t* 0.9 the energy rises to 1e-3 of the peak.
  const auto lost = rows({{100, 0}, {90, 1}, {90, 1e-6}, {90, 1e-6}, {90, 1e-6}, {89, 1e-6}, {89, 1e-6}, {89, 1e-6},
                          {89, 1e-6}, {89, 1e-6}, {89, 1e-6}, {89, 1e-6}});
  EXPECT_EQ(first_rest_row(lost), 10u);
  const auto stirred = rows({{100, 0}, {90, 1}, {90, 1e-6}, {90, 1e-6}, {90, 1e-6}, {90, 1e-6}, {90, 1e-3},
                             {90, 1e-6}, {90, 1e-6}, {90, 1e-6}, {90, 1e-6}, {90, 1e-6}, {90, 1e-6}});
  EXPECT_EQ(first_rest_row(stirred), 11u);
}

TEST(RestWatch, NeverAtRestWhileDrainingOrWithoutMotion) {
  EXPECT_EQ(first_rest_row(rows({{100, 0}, {90, 1}, {80, 1e-6}, {70, 1e-6}, {60, 1e-6}, {50, 1e-6}, {40, 1e-6},
                                 {30, 1e-6}})),
            8u);
  // A scene in which nothing ever moves (no peak) is not called at rest: nothing to compare with.
  EXPECT_EQ(first_rest_row(rows({{100, 0}, {100, 0}, {100, 0}, {100, 0}, {100, 0}, {100, 0}, {100, 0}})), 7u);
}

}  // namespace
}  // namespace tpms::evacuation
