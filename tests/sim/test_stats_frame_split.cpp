// The + / - split of the statistics (sim/stats.h) is by the sign of vz in the frame the run asks
// for: in a cell-frame run, vz - ds/dt, for every split quantity (N+-, F+-, P+-, T+- and the
// rough gases' T_rot+-). Hand-built states next to a moving wall where the lab and the cell sign
// differ, with every value worked out here; the same state in a lab-frame run splits by vz.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/drive.h"
#include "sim/kernel.h"
#include "sim/stats.h"

namespace {

using sim::Vec3;

constexpr double kI = 0.125;  // I = q m (D/2)^2 at q = 1/2: exact in binary

// Four balls in bin 0 (cell z' in [0.5, 1.5)) of a cell whose lower wall is at s = 0.4, moving
// up at W = 1.25. Lab vz and cell vz - W:
//   A  0.5 -> -0.75   (up in the lab, down in the cell)
//   B  2.0 ->  0.75   (up in both)
//   C -0.5 -> -1.75   (down in both)
//   D  1.0 -> -0.25   (up in the lab, down in the cell)
const std::vector<Vec3> kPositions = {Vec3(1, 1, 1.2), Vec3(2.5, 1, 1.4), Vec3(1, 2.5, 1.7), Vec3(2.5, 2.5, 1.0)};
const std::vector<Vec3> kVelocities = {Vec3(0.3, -0.2, 0.5), Vec3(-0.1, 0.4, 2.0), Vec3(0.2, 0.0, -0.5),
                                       Vec3(0.0, 0.5, 1.0)};
// |w|^2: A 6, B 9.25, C 5, D 2.
const std::vector<Vec3> kSpins = {Vec3(1, 2, -1), Vec3(0.5, 0, 3), Vec3(-2, 1, 0), Vec3(0, -1, 1)};
constexpr double kOffset = 0.4, kWallSpeed = 1.25;

sim::StatsConfig config(bool cell) {
  sim::StatsConfig c;
  c.height = 11.0;  // 10 bins of width 1
  c.bins = 10;
  c.windows = 2;
  c.blocks = 2;
  c.cell_frame = cell;
  c.inertia = kI;
  return c;
}

sim::StatsResult split_of(bool cell, double offset = kOffset, double speed = kWallSpeed,
                          const std::vector<Vec3>& r = kPositions) {
  sim::StatsAccumulator acc(config(cell));
  for (int k = 0; k < 4; ++k) {  // the same state four times
    sim::Frame f;
    f.time = k;
    f.wall_offset = offset;
    f.wall_speed = speed;
    f.positions = r;
    f.velocities = kVelocities;
    f.angular_velocities = kSpins;
    acc.add(f);
  }
  return acc.result();
}

TEST(StatsFrameSplit, CellFrameRunSplitsByTheCellFrameVz) {
  const sim::StatsResult r = split_of(true);
  auto at = [&](const char* name) { return r.profiles.at(name).at(2, 0); };
  EXPECT_DOUBLE_EQ(at("n"), 4.0);
  EXPECT_DOUBLE_EQ(at("N_plus"), 1.0);   // B
  EXPECT_DOUBLE_EQ(at("N_minus"), 3.0);  // A, C, D
  EXPECT_DOUBLE_EQ(at("F_plus"), 0.75);
  EXPECT_DOUBLE_EQ(at("F_minus"), -0.75 - 1.75 - 0.25);
  EXPECT_DOUBLE_EQ(at("P_plus"), 0.5625);
  EXPECT_DOUBLE_EQ(at("P_minus"), 0.5625 + 3.0625 + 0.0625);
  EXPECT_DOUBLE_EQ(at("T_plus"), 0.5625);
  EXPECT_DOUBLE_EQ(at("T_minus"), 3.6875 / 3.0);
  EXPECT_DOUBLE_EQ(at("T_rot_plus"), kI * 9.25 / 3.0);                  // B's spin
  EXPECT_DOUBLE_EQ(at("T_rot_minus"), kI * (6.0 + 5.0 + 2.0) / 9.0);    // A, C and D's
  EXPECT_DOUBLE_EQ(at("T_rot"), kI * 22.25 / 12.0);                     // the split's whole
  EXPECT_DOUBLE_EQ(at("Tz"), (0.5625 + 3.6875) / 4.0);
}

TEST(StatsFrameSplit, LabFrameRunSplitsTheSameStateByTheLabVz) {
  const sim::StatsResult r = split_of(false);
  auto at = [&](const char* name) { return r.profiles.at(name).at(2, 0); };
  EXPECT_DOUBLE_EQ(at("N_plus"), 3.0);   // A, B, D
  EXPECT_DOUBLE_EQ(at("N_minus"), 1.0);  // C
  EXPECT_DOUBLE_EQ(at("F_plus"), 3.5);
  EXPECT_DOUBLE_EQ(at("F_minus"), -0.5);
  EXPECT_DOUBLE_EQ(at("T_plus"), (0.25 + 4.0 + 1.0) / 3.0);
  EXPECT_DOUBLE_EQ(at("T_minus"), 0.25);
  EXPECT_DOUBLE_EQ(at("T_rot_plus"), kI * (6.0 + 9.25 + 2.0) / 9.0);
  EXPECT_DOUBLE_EQ(at("T_rot_minus"), kI * 5.0 / 3.0);
}

TEST(StatsFrameSplit, AWallMovingDownTurnsTheSplitTheOtherWay) {
  // W = -1.25: cell vz = lab vz + 1.25, so C (-0.5 -> 0.75) moves up in the cell, the others too.
  const sim::StatsResult r = split_of(true, kOffset, -kWallSpeed);
  auto at = [&](const char* name) { return r.profiles.at(name).at(2, 0); };
  EXPECT_DOUBLE_EQ(at("N_plus"), 4.0);
  EXPECT_DOUBLE_EQ(at("N_minus"), 0.0);
  EXPECT_DOUBLE_EQ(at("T_rot_plus"), kI * 22.25 / 12.0);
  EXPECT_TRUE(std::isnan(at("T_rot_minus")));
  EXPECT_TRUE(std::isnan(at("T_minus")));
}

TEST(StatsFrameSplit, KernelFramesOfACellFrameRunCarryTheWallSpeedTheSplitUses) {
  // The same balls placed in a rough gas by a saw-tooth whose lower wall, at t = 0 (perigee),
  // moves up at V1 = 2b / (alpha T) = 1.25 (b = 1.5, T = 4, alpha = 0.6): its frame splits as the
  // hand-built one does.
  sim::GasParams gas;
  gas.box = Vec3(4, 4, 11);
  gas.n = 4;
  gas.rough.beta = 0.5;
  gas.rough.q = 0.5;
  sim::DriveParams d;
  d.law = sim::Law::Sawtooth;
  d.amplitude = 1.5, d.period = 4.0, d.asymmetry = 0.6;
  sim::Kernel k(gas, sim::make_wall_law(d, gas.box.z()));
  const double s = k.law().offset(0.0);
  ASSERT_DOUBLE_EQ(s, -1.5);
  ASSERT_DOUBLE_EQ(k.law().speed(0.0), kWallSpeed);
  std::vector<Vec3> r = kPositions;
  for (Vec3& x : r) x.z() += s - kOffset;  // the same cell heights
  k.place(r, kVelocities);
  k.spin(kSpins);
  const sim::Frame f = k.frame();
  EXPECT_DOUBLE_EQ(f.wall_speed, kWallSpeed);
  EXPECT_DOUBLE_EQ(f.wall_offset, s);
  sim::StatsAccumulator acc(config(true));
  acc.add(f);
  const sim::StatsResult out = acc.result();
  const sim::StatsResult hand = split_of(true, s, kWallSpeed, r);
  for (const char* name : {"N_plus", "N_minus", "T_plus", "T_minus", "T_rot_plus", "T_rot_minus"})
    EXPECT_DOUBLE_EQ(out.profiles.at(name).at(2, 0), hand.profiles.at(name).at(2, 0)) << name;
  EXPECT_DOUBLE_EQ(out.profiles.at("N_plus").at(2, 0), 1.0);
}

}  // namespace
