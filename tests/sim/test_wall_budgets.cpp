// The energy budget of each kind of wall event as the kernel makes it (sim/kernel.cpp,
// wall_event), one hand-placed ball at a time. PHYSICS.md's rules, with W the wall's velocity at
// the event's time and e_w the wall's restitution:
//   moving or static z wall: vz' = W - e_w (vz - W), tangential velocity unchanged, so
//     dE = ((W - e_w (vz - W))^2 - vz^2) / 2;
//   rough z or side wall (a ball of infinite mass, tangential restitution beta_w): besides,
//     dE_t = -(1/2) q / (1 + q) (1 - beta_w^2) |g_t|^2, g_t the contact point's tangential
//     velocity v_t - a w x n (the wall moves along n only), and the angular momentum about the
//     contact point, I w + (a n) x v, kept (the impulse acts there);
//   thermal wall at T_w: re-emitted with mean energy (T_w + T_w + 2 T_w) / 2 = 2 T_w (a Gaussian
//     tangential velocity, the flux law's <vz^2> = 2 T_w), each wall at its own temperature.
// Drives of b = 1.5, T = 3 (V_e = 2) and alpha = 0.3; e_w = 0.8; q = 0.3.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "sim/drive.h"
#include "sim/kernel.h"

namespace {

using sim::Vec3;

constexpr double kA = 0.5, kQ = 0.3, kI = kQ * kA * kA, kEw = 0.8;

sim::Kernel one_ball(sim::Law law, double beta_wall, double beta_side) {
  sim::GasParams gas;
  gas.box = Vec3(6, 7, 12);
  gas.n = 1;
  gas.rough.q = kQ;
  gas.rough.beta_wall = beta_wall;
  gas.rough.beta_side = beta_side;
  sim::DriveParams d;
  d.law = law;
  d.amplitude = 1.5, d.period = 3.0, d.asymmetry = 0.3;
  d.e_wall = kEw;
  d.t_lower = 0.7, d.t_upper = 1.9;
  return sim::Kernel(gas, sim::make_wall_law(d, gas.box.z()));
}

// Runs in short steps until the first wall event (free flight leaves v and w alone after it).
void run_to_first_wall_event(sim::Kernel& k) {
  for (int step = 0; step < 4000 && k.wall_events() == 0; ++step) k.run({UINT64_MAX, 0.002});
  ASSERT_EQ(k.wall_events(), 1u);
}

double energy(sim::Kernel& k) { return k.kinetic_energy() + k.rotational_energy(); }

struct ZWall {
  sim::Law law;
  double beta_wall;
};

class ZWallBudget : public testing::TestWithParam<ZWall> {};

TEST_P(ZWallBudget, BallGainsWhatTheWallLawGivesAtTheWallsVelocityAtTheEvent) {
  const double beta = GetParam().beta_wall;
  sim::Kernel k = one_ball(GetParam().law, beta, -1.0);
  const double s0 = k.law().offset(0.0);
  const Vec3 v0(0.3, -0.2, -2.5);
  k.place(std::vector<Vec3>{Vec3(3.0, 3.5, s0 + 0.5 + 1.2)}, std::vector<Vec3>{v0});
  const Vec3 w0(1.7, -0.9, 2.3);
  if (k.rough()) k.spin(std::vector<Vec3>{w0});
  const double e0 = energy(k);
  double t_hit = -1;
  sim::Side side = sim::Side::Upper;
  k.observe_walls([&](int, sim::Side s, double t, const Vec3&) { t_hit = t, side = s; });
  run_to_first_wall_event(k);
  ASSERT_EQ(side, sim::Side::Lower);
  ASSERT_LT(t_hit, k.law().period());  // local time = absolute before any rebase
  const double w = k.law().speed(t_hit);
  const double vz1 = w - kEw * (v0.z() - w);
  const sim::Frame f = k.frame();
  EXPECT_NEAR(f.velocities[0].z(), vz1, 1e-12 * std::abs(vz1));
  double expected = 0.5 * (vz1 * vz1 - v0.z() * v0.z());
  const Vec3 n(0, 0, 1);
  if (k.rough()) {
    const Vec3 c = v0 - kA * w0.cross(n), gt = c - c.dot(n) * n;
    expected += -0.5 * kQ / (1.0 + kQ) * (1.0 - beta * beta) * gt.squaredNorm();
    const Vec3 l0 = kI * w0 + (kA * n).cross(v0), l1 = kI * f.angular_velocities[0] + (kA * n).cross(f.velocities[0]);
    // About the contact point the normal impulse has no torque: the tangential components agree.
    EXPECT_LT((l1 - l0).norm(), 1e-12 * l0.norm());
  } else {
    EXPECT_EQ(f.velocities[0].x(), v0.x());
    EXPECT_EQ(f.velocities[0].y(), v0.y());
  }
  EXPECT_NEAR(energy(k) - e0, expected, 1e-12 * (e0 + energy(k)));
}

INSTANTIATE_TEST_SUITE_P(EveryFixedAndMovingLaw, ZWallBudget,
                         testing::Values(ZWall{sim::Law::Sawtooth, -1.0}, ZWall{sim::Law::Biparabolic, -1.0},
                                         ZWall{sim::Law::Sine, -1.0}, ZWall{sim::Law::Static, -1.0},
                                         ZWall{sim::Law::Sawtooth, 0.5}, ZWall{sim::Law::Biparabolic, -0.4},
                                         ZWall{sim::Law::Sine, 1.0}, ZWall{sim::Law::Static, 0.0}),
                         [](const testing::TestParamInfo<ZWall>& i) {
                           return sim::law_name(i.param.law) + (i.param.beta_wall > -1.0 ? "_rough" : "_smooth") +
                                  std::to_string(i.index);
                         });

TEST(SideWallBudget, RoughSideWallReflectsTheNormalAndLosesTheTangentialEnergyFormula) {
  for (const double beta : {1.0, 0.3, -0.6}) {
    sim::Kernel k = one_ball(sim::Law::Static, -1.0, beta);
    const Vec3 v0(-2.2, 0.7, 0.4), w0(-1.1, 2.6, 0.8);
    k.place(std::vector<Vec3>{Vec3(1.3, 3.5, 6.0)}, std::vector<Vec3>{v0});
    k.spin(std::vector<Vec3>{w0});
    const double e0 = energy(k);
    run_to_first_wall_event(k);
    const sim::Frame f = k.frame();
    EXPECT_EQ(f.velocities[0].x(), -v0.x());  // fixed, elastic, specular along its normal
    const Vec3 n(1, 0, 0), c = v0 - kA * w0.cross(n), gt = c - c.dot(n) * n;
    EXPECT_NEAR(energy(k) - e0, -0.5 * kQ / (1.0 + kQ) * (1.0 - beta * beta) * gt.squaredNorm(), 1e-12 * e0) << beta;
    const Vec3 l0 = kI * w0 + (kA * n).cross(v0), l1 = kI * f.angular_velocities[0] + (kA * n).cross(f.velocities[0]);
    EXPECT_LT((l1 - l0).norm(), 1e-12 * l0.norm()) << beta;
  }
}

TEST(ThermalWallBudget, ReemittedBallsCarryTwiceEachWallsTemperatureOnAverage) {
  // One ball between thermal walls at 0.7 and 1.9: the energy after each z-wall event, averaged
  // per wall. One event's energy has mean 2 T_w and standard deviation sqrt(2) T_w (variances
  // 2 T^2 of vx^2 and vy^2, 4 T^2 of vz^2, over 4): the bound is 5 / sqrt(2 M) of the mean.
  sim::Kernel k = one_ball(sim::Law::Thermal, -1.0, -1.0);
  double sum[2] = {0, 0};
  int count[2] = {0, 0};
  k.observe_walls([&](int, sim::Side s, double, const Vec3& v) {
    const int w = static_cast<int>(s);
    sum[w] += 0.5 * v.squaredNorm(), ++count[w];
    EXPECT_GT(s == sim::Side::Lower ? v.z() : -v.z(), 0.0);  // into the cell
  });
  k.run({UINT64_MAX, 40000.0});
  const double t_w[2] = {0.7, 1.9};
  for (int w = 0; w < 2; ++w) {
    ASSERT_GT(count[w], 1000) << w;
    EXPECT_NEAR(sum[w] / count[w] / (2.0 * t_w[w]), 1.0, 5.0 / std::sqrt(2.0 * count[w])) << "wall " << w;
  }
}

}  // namespace
