// The start of a rough gas (sim/kernel.cpp, place_balls): every translational and rotational
// degree of freedom at the temperature T_init, whatever the moment of inertia I = q m (D/2)^2
// (PHYSICS.md, "Rough spheres"; q is the model's inertia_q, in (0, 1]). So at t = 0
//   T_tr = m <v^2> / 3 = T_init,  T_rot = I <w^2> / 3 = T_init,  R = T_rot / T_tr = 1,
// each per axis as well. Tolerances from the statistics of N balls: 3N Gaussian degrees of freedom
// give a temperature of relative spread sqrt(2 / (3N)) (one axis: sqrt(2 / N)), a ratio of two
// independent ones sqrt(2) times that; the bounds are 5 of them. At N = 3000 that is 7.5% for a
// temperature and 10.5% for R: a spin drawn with the wrong inertia (T_rot = T_init q or
// T_init / 4) is far outside.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "sim/drive.h"
#include "sim/kernel.h"
#include "sim/stats.h"
#include "tests/test_seed.h"

namespace {

using sim::Vec3;

constexpr int kBalls = 3000;

struct Start {
  double q, beta, beta_wall, t_init;
};

std::string start_name(const testing::TestParamInfo<Start>& info) {
  const Start& s = info.param;
  return "q" + std::to_string(static_cast<int>(std::lround(100 * s.q))) + (s.beta > -1.0 ? "_rough" : "_roughWallsOnly") +
         "_T" + std::to_string(static_cast<int>(std::lround(10 * s.t_init)));
}

class RoughStart : public testing::TestWithParam<Start> {
 protected:
  sim::Kernel make() const {
    const Start& s = GetParam();
    sim::GasParams gas;
    gas.n = kBalls;  // 20 x 20 x 60, phi = 0.065
    gas.seed = test::seed(29);
    gas.t_init = s.t_init;
    gas.rough.q = s.q;
    gas.rough.beta = s.beta;
    gas.rough.beta_wall = s.beta_wall;
    sim::DriveParams d;
    d.law = sim::Law::Sawtooth;
    return sim::Kernel(gas, sim::make_wall_law(d, gas.box.z()));
  }
  // The moment of inertia from the model's definition, not from the code's Roughness::inertia().
  double inertia() const { return GetParam().q * 0.5 * 0.5; }
};

double five_sigma(double degrees) { return 5.0 * std::sqrt(2.0 / degrees); }

TEST_P(RoughStart, TranslationAndRotationStartAtTheInitialTemperatureOnEveryAxis) {
  sim::Kernel k = make();
  ASSERT_TRUE(k.rough());
  const sim::Frame f = k.frame();
  ASSERT_EQ(f.angular_velocities.size(), static_cast<size_t>(kBalls));
  const double t_init = GetParam().t_init, I = inertia();
  Vec3 tr = Vec3::Zero(), rot = Vec3::Zero();
  for (int i = 0; i < kBalls; ++i) {
    tr += f.velocities[i].cwiseAbs2();
    rot += I * f.angular_velocities[i].cwiseAbs2();
  }
  tr /= kBalls, rot /= kBalls;
  const double t_tr = tr.sum() / 3, t_rot = rot.sum() / 3;
  EXPECT_NEAR(t_tr / t_init, 1.0, five_sigma(3 * kBalls)) << t_tr;
  EXPECT_NEAR(t_rot / t_init, 1.0, five_sigma(3 * kBalls)) << t_rot;
  EXPECT_NEAR(t_rot / t_tr, 1.0, std::sqrt(2.0) * five_sigma(3 * kBalls)) << "R at t = 0";
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(tr[a] / t_init, 1.0, five_sigma(kBalls)) << "axis " << a;
    EXPECT_NEAR(rot[a] / t_init, 1.0, five_sigma(kBalls)) << "axis " << a;
  }
  // The kernel's own energies say the same: E_rot = 3/2 N T_rot.
  EXPECT_NEAR(k.rotational_energy(), 1.5 * kBalls * t_rot, 1e-12 * k.rotational_energy());
  EXPECT_NEAR(k.kinetic_energy(), 1.5 * kBalls * t_tr, 1e-12 * k.kinetic_energy());
}

TEST_P(RoughStart, StatisticsOfTheFirstFrameGiveRNearOneInEachHalfOfTheCell) {
  sim::Kernel k = make();
  sim::StatsConfig c;
  c.height = 60.0;
  c.bins = 2;  // about N / 2 balls in each
  c.windows = 1;
  c.inertia = inertia();
  sim::StatsAccumulator acc(c);
  acc.add(k.frame());
  const sim::StatsResult r = acc.result();
  const int whole = 1;
  for (int b = 0; b < 2; ++b) {
    const double n = r.profiles.at("n").at(whole, b);
    ASSERT_GT(n, 0.3 * kBalls) << b;
    const double t_init = GetParam().t_init;
    EXPECT_NEAR(r.profiles.at("T_tr").at(whole, b) / t_init, 1.0, five_sigma(3 * n)) << b;
    EXPECT_NEAR(r.profiles.at("T_rot").at(whole, b) / t_init, 1.0, five_sigma(3 * n)) << b;
    EXPECT_NEAR(r.profiles.at("R").at(whole, b), 1.0, std::sqrt(2.0) * five_sigma(3 * n)) << b;
  }
}

// Solid spheres (the default q), hollow-ish and thin shells; a gas rough at its walls only keeps
// spins too; temperatures other than 1.
INSTANTIATE_TEST_SUITE_P(SeveralInertias, RoughStart,
                         testing::Values(Start{0.4, 0.5, -1.0, 1.0}, Start{0.1, 0.8, 0.3, 2.5},
                                         Start{2.0 / 3.0, -1.0, 0.5, 0.6}, Start{1.0, 1.0, 1.0, 1.7}),
                         start_name);

}  // namespace
