// Rough spheres (sim/rough.h): the collision rule against the laws it must keep, and the gas
// against kinetic theory. The rule: g_n' = -e g_n and g_t' = -beta g_t for the contact points'
// relative velocity, momentum and angular momentum about the contact point conserved, energy
// conserved at e = 1, beta = +-1. The gas: a perfectly rough elastic gas shares its energy
// equally between translation and rotation; a dilute rough gas cools as the coupled equations of
// Huthmann & Zippelius (1997) and Luding et al. (1998) say, in collisions per ball; a smooth gas
// keeps no angular state and runs as before.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "sim/drive.h"
#include "sim/kernel.h"
#include "sim/rough.h"
#include "sim/stats.h"
#include "tests/test_seed.h"

namespace {

using sim::Vec3;

Vec3 random_vec(std::mt19937_64& g, double s) {
  std::normal_distribution<double> n(0.0, s);
  return Vec3(n(g), n(g), n(g));
}

// What the rule must keep, for random contacts: momentum; each ball's angular momentum about the
// contact point; g_n' = -e g_n, g_t' = -beta g_t.
TEST(RoughRule, KeepsMomentaAndReversesTheContactVelocityByEAndBeta) {
  std::mt19937_64 g(7);
  const double q = 0.4, a = sim::kRadius, I = q * a * a;
  for (const auto& [e, beta] : {std::pair{1.0, 1.0}, {0.8, 0.3}, {0.5, -0.7}, {1.0, -1.0}}) {
    for (int k = 0; k < 200; ++k) {
      Vec3 v1 = random_vec(g, 1), v2 = random_vec(g, 1), w1 = random_vec(g, 3), w2 = random_vec(g, 3);
      const Vec3 n = random_vec(g, 1).normalized();
      const Vec3 v1b = v1, v2b = v2, w1b = w1, w2b = w2;
      sim::rough_pair(v1, v2, w1, w2, n, e, beta, q);
      EXPECT_LT((v1 + v2 - v1b - v2b).norm(), 1e-12);
      // About the contact point (at -a n from ball 1, +a n from ball 2): I w + r x v.
      const Vec3 l1 = I * w1 + (a * n).cross(v1), l1b = I * w1b + (a * n).cross(v1b);
      const Vec3 l2 = I * w2 + (-a * n).cross(v2), l2b = I * w2b + (-a * n).cross(v2b);
      EXPECT_LT((l1 - l1b).norm(), 1e-12);
      EXPECT_LT((l2 - l2b).norm(), 1e-12);
      auto contact = [&](const Vec3& x1, const Vec3& x2, const Vec3& y1, const Vec3& y2) {
        return Vec3(x1 - x2 - a * (y1 + y2).cross(n));
      };
      const Vec3 gb = contact(v1b, v2b, w1b, w2b), ga = contact(v1, v2, w1, w2);
      EXPECT_NEAR(ga.dot(n), -e * gb.dot(n), 1e-12);
      const Vec3 gtb = gb - gb.dot(n) * n, gta = ga - ga.dot(n) * n;
      EXPECT_LT((gta + beta * gtb).norm(), 1e-12);
      const double energy_b = 0.5 * (v1b.squaredNorm() + v2b.squaredNorm()) + 0.5 * I * (w1b.squaredNorm() + w2b.squaredNorm());
      const double energy = 0.5 * (v1.squaredNorm() + v2.squaredNorm()) + 0.5 * I * (w1.squaredNorm() + w2.squaredNorm());
      if (e == 1.0 && std::abs(beta) == 1.0) EXPECT_NEAR(energy, energy_b, 1e-12 * energy_b);
      else EXPECT_LE(energy, energy_b + 1e-12);
      // Smooth: the spins are untouched and the velocities are the smooth rule's.
      if (beta == -1.0) {
        EXPECT_EQ(w1, w1b);
        EXPECT_EQ(w2, w2b);
      }
    }
  }
  // Against a wall the tangential part of the contact point's velocity goes to -beta of itself.
  for (double beta : {1.0, 0.0, -0.5}) {
    Vec3 v = random_vec(g, 1), w = random_vec(g, 3);
    const Vec3 n(0, 0, 1), vb = v, wb = w;
    sim::rough_wall(v, w, n, beta, q);
    auto tangential = [&](const Vec3& x, const Vec3& y) {
      const Vec3 c = x - a * y.cross(n);
      return Vec3(c - c.dot(n) * n);
    };
    EXPECT_LT((tangential(v, w) + beta * tangential(vb, wb)).norm(), 1e-12);
    EXPECT_EQ(v.z(), vb.z());  // the normal part is the wall law's
  }
}

// A gas in a closed box of fixed elastic, smooth walls.
sim::Kernel closed_gas(int n, double box, double e, double beta, uint64_t seed) {
  sim::GasParams gas;
  gas.n = n;
  gas.box = Vec3(box, box, box);
  gas.e = e;
  gas.seed = seed;
  gas.tc = 0.0;
  gas.rough.beta = beta;
  sim::DriveParams d;
  d.law = sim::Law::Static;
  return sim::Kernel(gas, sim::make_wall_law(d, box));
}

// A ball spinning freely comes back to its orientation after a whole turn, and is turned by the
// angle |w| t about w in between; in the kernel, whose orientations are integrated in pieces
// between events, a ball alone in a big box is where the one-piece formula says.
TEST(RoughRule, OrientationTurnsExactlyWithTheAngularVelocity) {
  const Vec3 w(0.3, -1.2, 0.7);
  const double turn = 2 * M_PI / w.norm();
  const Eigen::Quaterniond q0(Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()));
  EXPECT_LT(sim::spun(q0, w, turn).angularDistance(q0), 1e-12);
  const Eigen::Quaterniond half = sim::spun(q0, w, turn / 2);
  EXPECT_NEAR(half.angularDistance(q0), M_PI, 1e-9);
  // The body axis along w does not move.
  EXPECT_LT(((half * q0.inverse()) * w - w).norm(), 1e-12);
  // A lone ball (no event but its walls', which leave w alone when smooth).
  sim::Kernel k = closed_gas(1, 200.0, 1.0, 0.5, 1);
  k.spin(std::vector<Vec3>{w});
  const Eigen::Quaterniond start = k.frame().orientations[0];
  k.run({UINT64_MAX, 0.37 * turn});
  k.run({UINT64_MAX, 0.63 * turn});
  EXPECT_LT(k.frame().orientations[0].angularDistance(start), 1e-9);
  EXPECT_EQ(k.frame().angular_velocities[0], w);
}

// Through a collision: each ball turns with its old spin up to the contact, then with its new one.
TEST(RoughRule, OrientationFollowsTheSpinThroughACollision) {
  sim::Kernel k = closed_gas(2, 40.0, 1.0, 0.8, 1);
  // Two balls 4 apart on x, off-centre in y, closing at speed 2.
  const std::vector<Vec3> r = {Vec3(18, 20, 20), Vec3(22, 20.4, 20)}, v = {Vec3(1, 0, 0), Vec3(-1, 0, 0)};
  const std::vector<Vec3> w = {Vec3(0, 0, 3), Vec3(1, -2, 0)};
  k.place(r, v);
  k.spin(w);
  const double t0 = k.time();
  const std::vector<Eigen::Quaterniond> q0(k.frame().orientations.begin(), k.frame().orientations.end());
  double t_contact = -1;
  k.observe_collisions([&](const sim::CollisionRecord&) { t_contact = k.time(); });
  k.run({UINT64_MAX, 3.0});
  ASSERT_GT(t_contact, t0);
  ASSERT_EQ(k.collisions(), 1u);
  const sim::Frame f = k.frame();
  for (int i = 0; i < 2; ++i) {
    EXPECT_NE(f.angular_velocities[i], w[i]);  // the collision changed it
    const Eigen::Quaterniond expected =
        sim::spun(sim::spun(q0[i], w[i], t_contact - t0), f.angular_velocities[i], f.time - t_contact);
    EXPECT_LT(f.orientations[i].angularDistance(expected), 1e-9) << i;
  }
}

double t_tr(const sim::Frame& f) {
  double s = 0;
  for (const Vec3& v : f.velocities) s += v.squaredNorm();
  return s / (3.0 * f.velocities.size());
}

double t_rot(const sim::Frame& f, double inertia) {
  double s = 0;
  for (const Vec3& w : f.angular_velocities) s += inertia * w.squaredNorm();
  return s / (3.0 * f.angular_velocities.size());
}

TEST(RoughGas, PerfectlyRoughElasticGasKeepsItsEnergyAndReachesEquipartition) {
  // N = 500 in 30^3 (phi = 0.01), e = 1, beta = 1; rotation started at a fifth of translation.
  sim::Kernel k = closed_gas(500, 30.0, 1.0, 1.0, test::seed(11));
  ASSERT_TRUE(k.rough());
  std::vector<Vec3> w(500);
  {
    const sim::Frame f = k.frame();
    for (int i = 0; i < 500; ++i) w[i] = f.angular_velocities[i] * std::sqrt(0.2);
  }
  k.spin(w);
  const double e0 = k.kinetic_energy() + k.rotational_energy();
  k.run({100000});  // 400 collisions per ball
  EXPECT_NEAR(k.kinetic_energy() + k.rotational_energy(), e0, 1e-9 * e0);
  // T_rot / T_tr averaged over 50 frames 20 collisions per ball apart. One frame's ratio has a
  // relative spread of about sqrt(2 * 2 / (3 N)) = 5.2%; frames this far apart are independent:
  // the mean's error is 0.73%, and 5 of them (6e-7, two-sided) is the bound.
  double sum = 0;
  int frames = 0;
  k.subscribe(sim::SamplingRule::collisions(5000), [&](const sim::Frame& f) {
    sum += t_rot(f, 0.1) / t_tr(f);
    ++frames;
  });
  k.run({250000});
  ASSERT_EQ(frames, 50);
  EXPECT_NEAR(sum / frames, 1.0, 5 * 0.0073);
  EXPECT_NEAR(k.kinetic_energy() + k.rotational_energy(), e0, 1e-9 * e0);
}

TEST(RoughGas, StatisticsOfAnEquilibriumGasShowEquipartitionInEveryBinAndAGaussianSpin) {
  // A perfectly rough elastic gas at equilibrium: R = T_rot / T_tr = 1 in every bin, each
  // axis' rotational temperature equal to the translational one, and omega_x Gaussian with
  // variance T / I (I = 0.1).
  sim::Kernel k = closed_gas(500, 30.0, 1.0, 1.0, test::seed(14));
  k.run({100000});  // 400 collisions per ball: equipartition reached (the test above)
  sim::StatsConfig c;
  c.height = 30.0;
  c.bins = 5;
  c.pdf_z = {15.0};
  c.pdf_bins = 40;
  c.pdf_vmax = 5.0 * std::sqrt(2 * k.kinetic_energy() / (3 * 500));
  c.windows = 4;
  c.blocks = 10;
  c.inertia = 0.1;
  sim::StatsAccumulator acc(c);
  k.subscribe(sim::SamplingRule::collisions(1000), [&](const sim::Frame& f) { acc.add(f); });
  k.run({400000});  // 400 snapshots, 2 collisions per ball apart
  const sim::StatsResult r = acc.result();
  const int whole = 4;
  for (int b = 0; b < 5; ++b) {
    const sim::Table& R = r.profiles.at("R");
    // 5 block errors, and the block error's own uncertainty (10% at 40 blocks) beside it.
    EXPECT_NEAR(R.at(whole, b), 1.0, 5 * 1.1 * R.err(whole, b)) << "bin " << b;
    EXPECT_LT(R.err(whole, b), 0.03) << "bin " << b;
    for (const char* axis : {"x", "y", "z"}) {
      const sim::Table& t = r.profiles.at(std::string("Trot_") + axis);
      const double tr = r.profiles.at("T_tr").at(whole, b);
      EXPECT_NEAR(t.at(whole, b) / tr, 1.0, 5 * 1.1 * std::hypot(t.err(whole, b) / t.at(whole, b), 0.01))
          << "bin " << b << " axis " << axis;
    }
  }
  // The pdf's second moment is T_rot,x / I at its position (bin 2), the Gaussian's.
  const sim::PdfTable& p = r.pdf_wx;
  double m0 = 0, m2 = 0;
  for (int b = 0; b < p.bins; ++b) m0 += p.counts(whole, 0, b), m2 += p.counts(whole, 0, b) * p.v[b] * p.v[b];
  const double variance = r.profiles.at("Trot_x").at(whole, 2) / 0.1;
  // Binning adds dw^2 / 12; the ball count's relative error sqrt(2 / n_eff) with n_eff at least
  // 100 balls x 40 independent blocks.
  const double dw = p.v[1] - p.v[0];
  EXPECT_NEAR(m2 / m0, variance + dw * dw / 12, 5 * std::sqrt(2.0 / 4000) * variance);
  EXPECT_LT(p.overflow_fraction(whole, 0), 1e-4);
}

TEST(RoughGas, PartlyRoughElasticGasDissipatesAndASmoothGasKeepsNoSpin) {
  sim::Kernel partly = closed_gas(300, 25.0, 1.0, 0.0, test::seed(12));
  const double e0 = partly.kinetic_energy() + partly.rotational_energy();
  partly.run({15000});  // 100 collisions per ball
  EXPECT_LT(partly.kinetic_energy() + partly.rotational_energy(), 0.5 * e0);  // |beta| < 1 loses energy
  sim::Kernel smooth = closed_gas(300, 25.0, 0.9, -1.0, test::seed(12));
  EXPECT_FALSE(smooth.rough());
  EXPECT_THROW(smooth.spin(std::vector<Vec3>(300, Vec3::Zero())), std::logic_error);
  smooth.run({3000});
  const sim::Frame f = smooth.frame();
  EXPECT_TRUE(f.angular_velocities.empty());
  EXPECT_EQ(smooth.rotational_energy(), 0.0);
}

// Homogeneous cooling in collisions per ball c = collisions / N (the project's count, as in
// run.collisions_per_ball), with eta = q (1 + beta) / (2 (1 + q)):
//   dT_tr/dc = 8/3 (-A T_tr + B T_rot),  dT_rot/dc = 8/3 (B T_tr - C T_rot),
//   A = (1 - e^2)/4 + eta (1 - eta),  B = eta^2 / q,  C = eta/q (1 - eta/q)
// (docs/model.md; Luding et al. 1998, eq. 7, with time measured by collisions: each collision
// takes 4 T_tr A from translation per pair, as a Monte Carlo over Maxwellian pairs confirms,
// and 3/2 N T_tr is the translation's energy. Their tau = 2c counts the collisions each ball
// takes part in, two a collision, and has rates 4/3.)
struct Cooling {
  double t_tr, t_rot;
};

Cooling theory(double e, double beta, double q, Cooling x, double c) {
  const double eta = q * (1 + beta) / (2 * (1 + q));
  const double A = (1 - e * e) / 4 + eta * (1 - eta), B = eta * eta / q, C = eta / q * (1 - eta / q);
  const int steps = 20000;
  const double h = c / steps;
  auto rate = [&](const Cooling& y) {
    return Cooling{8.0 / 3 * (-A * y.t_tr + B * y.t_rot), 8.0 / 3 * (B * y.t_tr - C * y.t_rot)};
  };
  for (int s = 0; s < steps; ++s) {  // classic Runge-Kutta
    const Cooling k1 = rate(x), k2 = rate({x.t_tr + h / 2 * k1.t_tr, x.t_rot + h / 2 * k1.t_rot});
    const Cooling k3 = rate({x.t_tr + h / 2 * k2.t_tr, x.t_rot + h / 2 * k2.t_rot});
    const Cooling k4 = rate({x.t_tr + h * k3.t_tr, x.t_rot + h * k3.t_rot});
    x.t_tr += h / 6 * (k1.t_tr + 2 * k2.t_tr + 2 * k3.t_tr + k4.t_tr);
    x.t_rot += h / 6 * (k1.t_rot + 2 * k2.t_rot + 2 * k3.t_rot + k4.t_rot);
  }
  return x;
}

// The fixed ratio R* = T_rot / T_tr of homogeneous cooling: dR/dc = 0, the positive root of
// B R^2 + (C - A) R - B = 0.
double fixed_ratio(double e, double beta, double q) {
  const double eta = q * (1 + beta) / (2 * (1 + q));
  const double A = (1 - e * e) / 4 + eta * (1 - eta), B = eta * eta / q, C = eta / q * (1 - eta / q);
  return (A - C + std::sqrt((C - A) * (C - A) + 4 * B * B)) / (2 * B);
}

TEST(RoughGas, DiluteGasCoolsAsKineticTheorySays) {
  // N = 2000 in 50^3 (phi = 0.008), smooth elastic walls: only ball-ball collisions dissipate.
  // Compared at c = 0.5, 1, 2, 4, 8 collisions per ball (T_tr falls by up to 10). A temperature
  // from N balls has a relative error of sqrt(2 / (3 N)) = 1.8%; the bound is 4 of them, plus 2%
  // for what the theory leaves out (the velocity distribution's departure from a Maxwellian and
  // the correlations of a gas that is not infinitely dilute).
  const int n = 2000;
  int at_fixed_point = 0;  // comparisons made at R*
  for (const auto& [e, beta] : {std::pair{0.9, 0.5}, {0.8, 0.0}, {0.95, -0.5}}) {
    sim::Kernel k = closed_gas(n, 50.0, e, beta, test::seed(13));
    const sim::Frame f0 = k.frame();
    const Cooling start{t_tr(f0), t_rot(f0, 0.1)};
    for (double c : {0.5, 1.0, 2.0, 4.0, 8.0}) {
      k.run({static_cast<uint64_t>(c * n) - k.collisions()});
      const sim::Frame f = k.frame();
      const Cooling expected = theory(e, beta, 0.4, start, c);
      const double tol = 4 * std::sqrt(2.0 / (3 * n)) + 0.02;
      EXPECT_NEAR(t_tr(f) / expected.t_tr, 1.0, tol) << "e " << e << " beta " << beta << " c " << c;
      EXPECT_NEAR(t_rot(f, 0.1) / expected.t_rot, 1.0, tol) << "e " << e << " beta " << beta << " c " << c;
      // The ratio R = T_rot / T_tr on its way from 1 to the fixed point R*, the root of
      // B R^2 + (C - A) R - B = 0: a ratio of two temperatures, twice the variance.
      const double r = t_rot(f, 0.1) / t_tr(f), r_theory = expected.t_rot / expected.t_tr;
      EXPECT_NEAR(r / r_theory, 1.0, 4 * std::sqrt(4.0 / (3 * n)) + 0.02) << "e " << e << " beta " << beta << " c " << c;
      // Where the theory has come within 2% of R* (beta = 0.5 by c = 8; beta = 0 is 2.4% away
      // then, beta = -0.5 relaxes 5 times slower), the gas is at R* too.
      if (std::abs(r_theory / fixed_ratio(e, beta, 0.4) - 1.0) < 0.02 && ++at_fixed_point)
        EXPECT_NEAR(r / fixed_ratio(e, beta, 0.4), 1.0, 4 * std::sqrt(4.0 / (3 * n)) + 0.02)
            << "e " << e << " beta " << beta << " c " << c;
    }
  }
  EXPECT_GE(at_fixed_point, 1);  // beta = 0.5 reaches R* by c = 8
}

}  // namespace
