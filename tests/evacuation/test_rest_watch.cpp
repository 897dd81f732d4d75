// The rest rule on made-up rows: at rest once, for t* 0.5, no sphere has left and the kinetic
// energy stayed below 1e-4 of its peak or below that of spheres at 0.01 sqrt(g d_p); a loss or
// a stir starts the stretch again.
#include <gtest/gtest.h>

#include <cmath>

#include "config/scene_config.hpp"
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

// The tables of rows read best as written.
// clang-format off
TEST(RestWatch, AtRestAfterHalfAUnitOfQuiet) {
  // Peak 1 at t* 0.1, quiet (no loss, energy 1e-5) from t* 0.3: at rest at t* 0.8.
  const auto r = rows({{100, 0}, {90, 1}, {80, 0.5}, {80, 1e-5}, {80, 1e-5}, {80, 1e-5}, {80, 1e-5}, {80, 1e-5},
                       {80, 1e-5}, {80, 1e-5}});
  EXPECT_EQ(first_rest_row(r, RestWatch(0.0)), 7u);
}

TEST(RestWatch, ALossOrAStirStartsTheStretchAgain) {
  // A sphere leaves at t* 0.5, and at t* 0.9 the energy rises to 1e-3 of the peak.
  const auto lost = rows({{100, 0}, {90, 1}, {90, 1e-6}, {90, 1e-6}, {90, 1e-6}, {89, 1e-6}, {89, 1e-6}, {89, 1e-6},
                          {89, 1e-6}, {89, 1e-6}, {89, 1e-6}, {89, 1e-6}});
  EXPECT_EQ(first_rest_row(lost, RestWatch(0.0)), 10u);
  const auto stirred = rows({{100, 0}, {90, 1}, {90, 1e-6}, {90, 1e-6}, {90, 1e-6}, {90, 1e-6}, {90, 1e-3},
                             {90, 1e-6}, {90, 1e-6}, {90, 1e-6}, {90, 1e-6}, {90, 1e-6}, {90, 1e-6}});
  EXPECT_EQ(first_rest_row(stirred, RestWatch(0.0)), 11u);
}

TEST(RestWatch, NeverAtRestWhileDrainingOrWithoutMotion) {
  EXPECT_EQ(first_rest_row(rows({{100, 0}, {90, 1}, {80, 1e-6}, {70, 1e-6}, {60, 1e-6}, {50, 1e-6}, {40, 1e-6},
                                 {30, 1e-6}}),
                           RestWatch(1.0)),
            8u);
  // Compared with the peak alone, a scene in which nothing ever moves is not called at rest.
  EXPECT_EQ(first_rest_row(rows({{100, 0}, {100, 0}, {100, 0}, {100, 0}, {100, 0}, {100, 0}, {100, 0}}), RestWatch(0.0)), 7u);
}

TEST(RestWatch, ABedThatJammedAtOnceIsStillWithoutMuchOfAPeak) {
  // The energy falls to 1e-2 of its peak and stays there: never 1e-4 of it, but from t* 0.3
  // (the last loss at 0.2) below 0.02 per sphere, so at rest at t* 0.7 when that is the bound.
  const auto r = rows({{100, 0}, {99, 100}, {98, 60}, {98, 1}, {98, 1}, {98, 1}, {98, 1}, {98, 1}, {98, 1},
                       {98, 1}});
  EXPECT_EQ(first_rest_row(r, RestWatch(0.0)), r.size());
  EXPECT_EQ(first_rest_row(r, RestWatch(0.02)), 7u);  // 0.02 * 98 = 1.96 > 1
  EXPECT_EQ(first_rest_row(r, RestWatch(0.01)), r.size());  // 0.98 < 1: still moving
}

TEST(RestWatch, TheStillEnergyIsThatOfASphereAtAHundredthOfSqrtGd) {
  // 316L at 45 um: m = 3.807e-10 kg; 0.5 m (0.01)^2 g d = 8.40e-18 J.
  const double m = 7980.0 * 3.14159265358979 / 6.0 * 45e-6 * 45e-6 * 45e-6;
  EXPECT_NEAR(dem::still_energy_per_sphere(m, 45e-6, 9.81), 0.5 * m * 1e-4 * 9.81 * 45e-6, 1e-24);
  EXPECT_NEAR(dem::still_energy_per_sphere(m, 45e-6, 9.81), 8.40e-18, 0.01e-18);
  config::SceneConfig c;
  c.diameter = 45e-6;
  EXPECT_NEAR(c.mean_sphere_mass(), m, 1e-12 * m);
  // A powder's mean sphere is the number mean: 30 and 45 µm in equal volume are 3.375 spheres
  // of 30 µm for each of 45 µm, so m̄ = (3.375 m30 + m45) / 4.375.
  c.sizes = config::SizeDistribution::table({30e-6, 45e-6}, {0.5, 0.5});
  EXPECT_NEAR(c.mean_sphere_mass(), 2.0 * m / 4.375, 1e-9 * m);
}

TEST(RestWatch, WhileThePartVibratesThePowderCountsAsMoving) {
  // Jammed and still from the start: at rest at t* 0.5 alone, at t* 0.5 after the end of a
  // vibration that ran to t* 0.3, and the watch of a config takes its vibration's end.
  const auto r = rows({{100, 0}, {100, 0}, {100, 0}, {100, 0}, {100, 0}, {100, 0}, {100, 0}, {100, 0}, {100, 0},
                       {100, 0}, {100, 0}});
  EXPECT_EQ(first_rest_row(r, RestWatch(1.0)), 5u);
  EXPECT_EQ(first_rest_row(r, RestWatch(1.0, 0.3)), 8u);
  config::SceneConfig c;
  c.shell.cell_size = 1.35e-3;  // √(2L/g) = 16.6 ms
  c.protocol.frequency = 100.0;
  c.protocol.amplitude = 1e-6;
  c.protocol.stop = 0.02;  // the end of its cycle: 0.02 s, t* 1.21
  const double end = c.protocol.vibration(1.0).end() / std::sqrt(2.0 * c.shell.cell_size / 9.81);
  const auto many = rows(std::vector<std::pair<std::int64_t, double>>(40, {100, 0.0}));
  const std::size_t k = first_rest_row(many, rest_watch_for(c));
  EXPECT_GE(many[k].t_norm, end + kRestStretch - 1e-12);
  EXPECT_LT(many[k - 1].t_norm, end + kRestStretch - 1e-12);
}

TEST(RestWatch, ARotatingPartIsNotAtRestBeforeItsLastTiltNorEverWhileItSpins) {
  config::SceneConfig c;
  c.shell.cell_size = 1.35e-3;
  c.protocol.tilt = {{0.01, 90.0}, {0.03, 90.0}};  // the last key at 0.03 s, t* 1.81
  const auto many = rows(std::vector<std::pair<std::int64_t, double>>(40, {100, 0.0}));
  const double end = 0.03 / std::sqrt(2.0 * c.shell.cell_size / 9.81);
  const std::size_t k = first_rest_row(many, rest_watch_for(c));
  EXPECT_GE(many[k].t_norm, end + kRestStretch - 1e-12);
  EXPECT_LT(many[k - 1].t_norm, end + kRestStretch - 1e-12);
  c.protocol.rotation_rate = 10.0;
  EXPECT_EQ(first_rest_row(many, rest_watch_for(c)), many.size());
}

// clang-format on

}  // namespace
}  // namespace tpms::evacuation
