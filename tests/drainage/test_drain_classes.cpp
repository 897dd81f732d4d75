// The drain map's classifier on shapes whose answer is known by hand (docs/DRAIN_MAP.md): a
// closed hollow ball, a U-tube, straight channels wider and narrower than w_c, a hopper whose
// orifice is narrower than w_c, a cup tilted
// past its rim angle, a horizontal channel against the angle of repose, the same part turned
// by 90 degrees, and 1 against 2 threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <functional>

#include "drainage/drain_classes.hpp"
#include "drainage/void_space.hpp"

namespace tpms::drainage {
namespace {

// A block of n³ voxels of 1 m; void where `hollow` says so (voxel indices).
voxel::VoxelGrid block(int nx, int ny, int nz) {
  return voxel::VoxelGrid(surface::Box{Vec3::Zero(), Vec3(nx, ny, nz)}, 1.0, "test");
}
VoidSpace carve(const voxel::VoxelGrid& g, const std::function<bool(int, int, int)>& hollow) {
  std::vector<std::uint8_t> is_void(g.count());
  for (std::size_t v = 0; v < g.count(); ++v) {
    const std::array<int, 3> c = g.cell(v);
    is_void[v] = hollow(c[0], c[1], c[2]);
  }
  return void_space(g, std::move(is_void));
}
std::array<std::size_t, kClasses> count(const std::vector<VoxelClass>& classes) {
  std::array<std::size_t, kClasses> n{};
  for (const VoxelClass c : classes) ++n[static_cast<int>(c)];
  return n;
}
VoxelClass at(const voxel::VoxelGrid& g, const std::vector<VoxelClass>& m, int i, int j, int k) {
  return m[g.index(i, j, k)];
}
const Vec3 kUp = Vec3::UnitZ();

TEST(DrainClasses, AClosedHollowBallIsEnclosed) {
  const voxel::VoxelGrid g = block(24, 24, 24);
  const VoidSpace s = carve(g, [](int i, int j, int k) { return std::hypot(i - 11.5, j - 11.5, k - 11.5) < 8.0; });
  const std::size_t hollow = std::count(s.is_void.begin(), s.is_void.end(), 1);
  const std::vector<VoxelClass> m = ThroatMap(s, 3.0).classify(kUp, 30.0);
  EXPECT_EQ(count(m)[static_cast<int>(VoxelClass::Enclosed)], hollow);
  EXPECT_EQ(count(m)[static_cast<int>(VoxelClass::Solid)], g.count() - hollow);
}

// A U-tube 6 voxels wide in a 40 × 8 × 40 block: its left arm rises to the top face, its right
// arm to z = 20, where a channel turns right to the side face. Without a repose angle (water)
// the powder below the side channel's floor stays and the rest drains.
TEST(DrainClasses, AUTubeKeepsWhatLiesBelowItsSpillLevel) {
  const voxel::VoxelGrid g = block(40, 8, 40);
  const auto tube = [](int i, int j, int k) {
    if (j < 1 || j > 6) return false;
    const bool bottom = k >= 4 && k < 10 && i >= 4 && i < 30;
    const bool left = i >= 4 && i < 10 && k >= 4;
    const bool right = i >= 24 && i < 30 && k >= 4 && k < 26;
    const bool out = i >= 24 && k >= 20 && k < 26;
    return bottom || left || right || out;
  };
  const std::vector<VoxelClass> m = ThroatMap(carve(g, tube), 3.0).classify(kUp, 0.0);
  for (int k = 4; k < 40; ++k)
    for (const int i : {6, 27}) {
      if (!tube(i, 3, k)) continue;
      const VoxelClass want = k < 20 ? VoxelClass::Pocket : VoxelClass::Drains;
      EXPECT_EQ(at(g, m, i, 3, k), want) << "i " << i << " k " << k;
    }
  EXPECT_EQ(count(m)[static_cast<int>(VoxelClass::Throat)], 0u);
  EXPECT_EQ(count(m)[static_cast<int>(VoxelClass::Enclosed)], 0u);
}

// A straight vertical channel through a block, a square of w voxels: wider than w_c it drains
// whole; narrower, its powder is behind a throat (the channel is the throat).
TEST(DrainClasses, AVerticalChannelDrainsWhenWiderThanTheCriticalWidthAndHoldsWhenNarrower) {
  for (const int w : {4, 10}) {
    const voxel::VoxelGrid g = block(20, 20, 30);
    const VoidSpace s = carve(g, [&](int i, int j, int) { return i >= 5 && i < 5 + w && j >= 5 && j < 5 + w; });
    const std::size_t hollow = std::count(s.is_void.begin(), s.is_void.end(), 1);
    const std::vector<VoxelClass> m = ThroatMap(s, 6.0).classify(kUp, 30.0);
    const VoxelClass want = w > 6 ? VoxelClass::Drains : VoxelClass::Throat;
    EXPECT_EQ(count(m)[static_cast<int>(want)], hollow) << "w " << w;
  }
}

// A chamber that opens below only through a neck narrower than w_c, and above through a wide
// chimney: the neck cannot carry it out, so under gravity it is a pocket (its only wide way out
// rises), and with the chimney closed it is behind a throat.
TEST(DrainClasses, ANarrowNeckBelowDoesNotLetAChamberOut) {
  const voxel::VoxelGrid g = block(30, 30, 40);
  for (const bool chimney : {true, false}) {
    const VoidSpace s = carve(g, [&](int i, int j, int k) {
      const bool chamber = i >= 5 && i < 25 && j >= 5 && j < 25 && k >= 10 && k < 30;
      const bool neck = i >= 14 && i < 16 && j >= 14 && j < 16 && k < 10;
      const bool up = chimney && i >= 10 && i < 20 && j >= 10 && j < 20 && k >= 30;
      return chamber || neck || up;
    });
    const std::vector<VoxelClass> m = ThroatMap(s, 5.0).classify(kUp, 30.0);
    EXPECT_EQ(at(g, m, 15, 15, 15), chimney ? VoxelClass::Pocket : VoxelClass::Throat) << chimney;
    EXPECT_EQ(at(g, m, 15, 15, 3), VoxelClass::Throat) << chimney;  // the neck itself
  }
}

// A hopper: a funnel open at the top face that narrows to an orifice 7 wide in the bottom face
// (its voxels' clearance about 2.3). Balls w_c = 10 wide, centred 2 above the orifice, reach
// into it but cannot leave through it: the funnel keeps its powder (a pocket: its only wide way
// out rises); with w_c = 4 the orifice passes them and it drains.
TEST(DrainClasses, AnOrificeNarrowerThanTheCriticalWidthHoldsTheHopperAboveIt) {
  const voxel::VoxelGrid g = block(30, 30, 30);
  const VoidSpace s =
      carve(g, [](int i, int j, int k) { return std::hypot(i - 14.5, j - 14.5) < std::min(3.5 + 1.5 * k, 12.0); });
  EXPECT_EQ(at(g, ThroatMap(s, 10.0).classify(kUp, 30.0), 14, 14, 12), VoxelClass::Pocket);
  EXPECT_EQ(at(g, ThroatMap(s, 4.0).classify(kUp, 30.0), 14, 14, 12), VoxelClass::Drains);
}

// A cup 20 wide and 10 deep, open at the top face. Upright it keeps all but the layer at the
// face; tilted about y its low side wall slopes down and out once the tilt passes 90 degrees,
// and the powder slides off it once that slope passes the angle of repose (30): at 110 degrees
// (a 20-degree wall) it keeps the wedge between the wall and a 30-degree surface from the rim,
// about 10 × 10 (tan 30° − tan 20°) / 2 ≈ 11 voxels of section over the cup's 20, and at 125
// degrees none.
TEST(DrainClasses, ACupTiltedPastItsRimAngleDrains) {
  const voxel::VoxelGrid g = block(30, 30, 20);
  const VoidSpace s = carve(g, [](int i, int j, int k) { return i >= 5 && i < 25 && j >= 5 && j < 25 && k >= 10; });
  const ThroatMap map(s, 3.0);
  const auto pocket = [&](double deg) {
    const double a = deg * M_PI / 180.0;
    return count(map.classify(Vec3(std::sin(a), 0.0, std::cos(a)), 30.0))[static_cast<int>(VoxelClass::Pocket)];
  };
  EXPECT_EQ(pocket(0.0), 20u * 20u * 9u);
  EXPECT_GT(pocket(110.0), 20u * 5u);
  EXPECT_LT(pocket(110.0), 20u * 25u);
  EXPECT_EQ(pocket(125.0), 0u);
  EXPECT_EQ(pocket(-125.0), 0u);
}

// A horizontal channel 6 high that opens onto a side face: a powder at 0 degrees empties it; at
// an angle of repose θ it keeps what lies above a slope rising at θ from the exit's floor: the
// floor voxels farther than about 6/tan θ from the exit stay.
TEST(DrainClasses, AHorizontalChannelKeepsWhatItsAngleOfReposeHolds) {
  const voxel::VoxelGrid g = block(60, 10, 14);
  const VoidSpace s = carve(g, [](int i, int j, int k) { return i >= 4 && j >= 2 && j < 8 && k >= 4 && k < 10; });
  const ThroatMap map(s, 3.0);
  const std::vector<VoxelClass> water = map.classify(kUp, 0.0);
  EXPECT_EQ(count(water)[static_cast<int>(VoxelClass::Pocket)], 0u);
  const std::vector<VoxelClass> powder = map.classify(kUp, 30.0);
  // The slope from the exit's floor (z = 4, the voxel centre 4.5) rises 1/√3 per voxel.
  for (int i = 4; i < 60; ++i) {
    const double surface = 4.5 + (59 - i) / std::sqrt(3.0);
    if (std::abs(surface - 4.5) < 1.0 || surface > 9.0) continue;  // near the exit, or above the roof
    EXPECT_EQ(at(g, powder, i, 4, 4), VoxelClass::Pocket) << i;
  }
  EXPECT_EQ(at(g, powder, 58, 4, 9), VoxelClass::Drains);
  EXPECT_EQ(at(g, powder, 10, 4, 4), VoxelClass::Pocket);
}

// The U-tube turned by 90 degrees about x (y → z, z → −y), with up turned alike, gives the
// turned map voxel for voxel; and 1 and 2 threads give the same map.
TEST(DrainClasses, TheTurnedPartGivesTheTurnedMapOnAnyThreadCount) {
  const auto tube = [](int i, int j, int k) {
    if (j < 1 || j > 6) return false;
    return (k >= 4 && k < 10 && i >= 4 && i < 30) || (i >= 4 && i < 10 && k >= 4) ||
           (i >= 24 && i < 30 && k >= 4 && k < 26) || (i >= 24 && k >= 20 && k < 26);
  };
  const voxel::VoxelGrid g = block(40, 8, 40);
  const voxel::VoxelGrid turned = block(40, 40, 8);
  // turned (i, j', k') holds g's (i, j = k', k = 39 − j').
  const ThroatMap a(carve(g, tube), 3.0);
  const ThroatMap b(carve(turned, [&](int i, int jj, int kk) { return tube(i, kk, 39 - jj); }), 3.0);
  const std::vector<VoxelClass> ma = a.classify(kUp, 25.0);
  const std::vector<VoxelClass> mb = b.classify(-Vec3::UnitY(), 25.0);
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 8; ++j)
      for (int k = 0; k < 40; ++k) ASSERT_EQ(at(g, ma, i, j, k), at(turned, mb, i, 39 - k, j)) << i << j << k;
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const std::vector<VoxelClass> one = ThroatMap(carve(g, tube), 3.0).classify(kUp, 25.0);
  omp_set_num_threads(2);
  const std::vector<VoxelClass> two = ThroatMap(carve(g, tube), 3.0).classify(kUp, 25.0);
  omp_set_num_threads(threads);
  EXPECT_EQ(one, two);
  EXPECT_EQ(one, ma);
}

TEST(DrainClasses, BadRulesAreRefused) {
  const voxel::VoxelGrid g = block(4, 4, 4);
  EXPECT_THROW(ThroatMap(carve(g, [](int, int, int) { return true; }), 0.0), Error);
  const ThroatMap m(carve(g, [](int, int, int) { return true; }), 1.0);
  EXPECT_THROW(m.classify(kUp, 91.0), Error);
  EXPECT_THROW(m.classify(kUp, std::nan("")), Error);
}

}  // namespace
}  // namespace tpms::drainage
