// The budgets of a ball-ball collision as the kernel makes it (sim/kernel.cpp, pair_collision),
// from hand-placed balls: momentum conserved; the energy lost
//   smooth: dE = -(1 - e^2) / 4 (g.n)^2                        (m = 1, reduced mass 1/2)
//   rough:  dE = -(1 - e^2) / 4 (g_c.n)^2 - q / (4 (1 + q)) (1 - beta^2) |g_t|^2
// with g_c = v1 - v2 - a (w1 + w2) x n the contact points' relative velocity, g_t its tangential
// part (PHYSICS.md's rule; the tangential effective mass of two balls is (m/2) q / (1 + q)); and
// for rough spheres each ball's angular momentum about the contact point, I w + r x v with r from
// the contact point to its centre (+a n for ball 1, -a n for ball 2), conserved. The energies are
// the kernel's own, compared to 1e-12 of the energy before (their difference cancels to that).
// Restitutions and an inertia other than the defaults, speeds and spins not of order 1.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/drive.h"
#include "sim/kernel.h"

namespace {

using sim::Vec3;

constexpr double kA = 0.5;  // the radius D / 2

sim::Kernel pair_gas(double e, double beta, double q) {
  sim::GasParams gas;
  gas.box = Vec3(12, 11, 13);
  gas.n = 2;
  gas.e = e;
  gas.tc = 0.0;
  gas.rough.beta = beta;
  gas.rough.q = q;
  sim::DriveParams d;
  d.law = sim::Law::Static;
  return sim::Kernel(gas, sim::make_wall_law(d, gas.box.z()));
}

// Closing along x, off-centre in y and z: an oblique contact.
const std::vector<Vec3> kR = {Vec3(4.0, 5.5, 6.5), Vec3(7.0, 5.85, 6.2)};
const std::vector<Vec3> kV = {Vec3(2.6, 0.35, -0.4), Vec3(-1.9, 0.1, 0.75)};

struct Budget {
  double e, beta;
};

class PairBudget : public testing::TestWithParam<Budget> {};

TEST_P(PairBudget, SmoothCollisionLosesTheNormalEnergyFormulaAndKeepsMomentum) {
  const double e = GetParam().e;
  sim::Kernel k = pair_gas(e, -1.0, 0.4);
  ASSERT_FALSE(k.rough());
  k.place(kR, kV);
  const double e0 = k.kinetic_energy();
  const Vec3 p0 = k.momentum();
  sim::CollisionRecord rec{};
  k.observe_collisions([&](const sim::CollisionRecord& c) { rec = c; });
  k.run({1});
  ASSERT_EQ(k.collisions(), 1u);
  ASSERT_EQ(k.wall_events(), 0u);
  const double gn = (rec.vi_before - rec.vj_before).dot(rec.normal);
  ASSERT_LT(gn, 0.0);  // approaching
  EXPECT_NEAR(k.kinetic_energy() - e0, -(1.0 - e * e) / 4.0 * gn * gn, 1e-12 * e0);
  EXPECT_LT((k.momentum() - p0).norm(), 1e-14 * p0.norm());
  EXPECT_LT((rec.vi_after + rec.vj_after - rec.vi_before - rec.vj_before).norm(), 1e-14 * p0.norm());
  // The normal relative velocity reversed by e, the tangential one unchanged.
  const Vec3 g0 = rec.vi_before - rec.vj_before, g1 = rec.vi_after - rec.vj_after;
  EXPECT_NEAR(g1.dot(rec.normal), -e * gn, 1e-13 * std::abs(gn));
  EXPECT_LT(((g1 - g1.dot(rec.normal) * rec.normal) - (g0 - gn * rec.normal)).norm(), 1e-13 * g0.norm());
  // The record's velocities are the kernel's.
  const sim::Frame f = k.frame();
  EXPECT_EQ(f.velocities[rec.i], rec.vi_after);
  EXPECT_EQ(f.velocities[rec.j], rec.vj_after);
}

TEST_P(PairBudget, RoughCollisionLosesNormalAndTangentialEnergyAndKeepsAngularMomentumAboutTheContact) {
  const double e = GetParam().e, beta = GetParam().beta, q = 0.3, I = q * kA * kA;
  sim::Kernel k = pair_gas(e, beta, q);
  ASSERT_TRUE(k.rough());
  k.place(kR, kV);
  const std::vector<Vec3> w0 = {Vec3(0.9, -2.4, 3.1), Vec3(-1.3, 0.6, 2.2)};
  k.spin(w0);
  const double e0 = k.kinetic_energy() + k.rotational_energy();
  const Vec3 p0 = k.momentum();
  sim::CollisionRecord rec{};
  k.observe_collisions([&](const sim::CollisionRecord& c) { rec = c; });
  k.run({1});
  ASSERT_EQ(k.collisions(), 1u);
  ASSERT_EQ(k.wall_events(), 0u);
  ASSERT_EQ(rec.i + rec.j, 1);
  const Vec3 n = rec.normal;  // from ball j to ball i
  const Vec3 vi = rec.vi_before, vj = rec.vj_before, wi = w0[rec.i], wj = w0[rec.j];
  const Vec3 gc = vi - vj - kA * (wi + wj).cross(n);
  const double gn = gc.dot(n);
  const Vec3 gt = gc - gn * n;
  ASSERT_GT(gt.norm(), 0.5);  // a real tangential part
  const double lost = -(1.0 - e * e) / 4.0 * gn * gn - q / (4.0 * (1.0 + q)) * (1.0 - beta * beta) * gt.squaredNorm();
  EXPECT_NEAR(k.kinetic_energy() + k.rotational_energy() - e0, lost, 1e-12 * e0);
  EXPECT_LT((k.momentum() - p0).norm(), 1e-14 * p0.norm());
  const sim::Frame f = k.frame();
  const Vec3 wi1 = f.angular_velocities[rec.i], wj1 = f.angular_velocities[rec.j];
  const Vec3 li0 = I * wi + (kA * n).cross(vi), li1 = I * wi1 + (kA * n).cross(rec.vi_after);
  const Vec3 lj0 = I * wj + (-kA * n).cross(vj), lj1 = I * wj1 + (-kA * n).cross(rec.vj_after);
  EXPECT_LT((li1 - li0).norm(), 1e-13 * li0.norm());
  EXPECT_LT((lj1 - lj0).norm(), 1e-13 * lj0.norm());
  // The contact velocity after: -e of the normal part, -beta of the tangential one.
  const Vec3 gc1 = rec.vi_after - rec.vj_after - kA * (wi1 + wj1).cross(n);
  EXPECT_NEAR(gc1.dot(n), -e * gn, 1e-13 * gc.norm());
  EXPECT_LT((gc1 - gc1.dot(n) * n + beta * gt).norm(), 1e-13 * gc.norm());
}

// Elastic and inelastic, smooth to perfectly rough tangentially.
INSTANTIATE_TEST_SUITE_P(Restitutions, PairBudget,
                         testing::Values(Budget{1.0, 1.0}, Budget{0.7, 0.4}, Budget{0.55, -0.3}, Budget{0.9, 0.0}),
                         [](const testing::TestParamInfo<Budget>& i) {
                           return "e" + std::to_string(static_cast<int>(std::lround(100 * i.param.e))) + "_beta" +
                                  (i.param.beta < 0 ? "m" : "") +
                                  std::to_string(static_cast<int>(std::lround(std::abs(100 * i.param.beta))));
                         });

}  // namespace
