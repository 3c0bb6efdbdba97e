// The drive laws: their shape over a period, and the exact wall-collision times against a
// brute-force fine scan of the gap, including roots that fall in a later piece of the law.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "sim/drive.h"
#include "sim/piecewise_law.h"
#include "sim/rng.h"
#include "tests/test_seed.h"

namespace {

using sim::kInf;
using sim::Side;

std::unique_ptr<sim::WallLaw> law(const std::string& name, double alpha) {
  sim::DriveParams d;
  d.law = sim::law_from_name(name);
  d.asymmetry = alpha;
  return sim::make_wall_law(d, 60.0);
}

struct LawCase {
  const char* name;
  double alpha;
};
const LawCase kCases[] = {{"sawtooth", 0.5},
                          {"sawtooth", 0.3},
                          {"biparabolic", 0.5},
                          {"biparabolic", 0.25},
                          {"sine", 0.5}};

TEST(WallLaws, ShapeOverAPeriod) {
  for (const auto& c : kCases) {
    auto w = law(c.name, c.alpha);
    const double T = w->period();
    EXPECT_NEAR(w->offset(0.0), -1.0, 1e-12) << c.name;  // perigee at phase 0
    EXPECT_NEAR(w->reach(), 1.0, 1e-12) << c.name;
    // Mean |speed| over a period is V_e = 4b/T = 1; offset is continuous; speed is its derivative.
    const int steps = 200000;
    double mean_speed = 0.0, s_max = -kInf, s_min = kInf;
    for (int k = 0; k < steps; ++k) {
      const double t = (k + 0.5) * T / steps;
      mean_speed += std::abs(w->speed(t)) / steps;
      s_max = std::max(s_max, w->offset(t));
      s_min = std::min(s_min, w->offset(t));
      const double h = 1e-6;
      const double numeric = (w->offset(t + h) - w->offset(t - h)) / (2 * h);
      if (std::string(c.name) != "sawtooth") {
        EXPECT_NEAR(numeric, w->speed(t), 1e-5) << c.name << " t=" << t;
      }
      EXPECT_NEAR(w->offset(t + 1e-9), w->offset(t), 1e-7) << c.name << " t=" << t;
    }
    EXPECT_NEAR(mean_speed, 1.0, 1e-4) << c.name;
    EXPECT_NEAR(s_max, 1.0, 1e-4) << c.name;
    EXPECT_NEAR(s_min, -1.0, 1e-4) << c.name;
    // Apogee (s = +b): at phase alpha for the saw-tooth, at phase 1/2 for the bi-parabola.
    const bool bp = std::string(c.name) != "sawtooth";  // bi-parabola and sine: apogee at 1/2
    EXPECT_NEAR(w->offset((bp ? 0.5 : c.alpha) * T), 1.0, 1e-9) << c.name;
  }
}

TEST(WallLaws, BiparabolaPeakSpeedIsTwiceVe) {
  auto w = law("biparabolic", 0.5);
  EXPECT_NEAR(w->speed(w->period() / 4), 2.0, 1e-12);  // V = 8b/T
  EXPECT_NEAR(w->speed(3 * w->period() / 4), -2.0, 1e-12);
}

// The first time in [t, t + span] at which the gap closes while approaching, by a fine scan of
// gap(t) = z(t) - contact(t) sampled every step, then bisection.
double brute_hit(const sim::WallLaw& w, double z, double vz, double t, double span, Side side) {
  const double lo = w.contact().lo, hi = w.contact().hi;
  auto gap = [&](double u) {
    const double zb = z + vz * u, s = w.offset(t + u);
    return side == Side::Lower ? zb - (s + lo) : (s + hi) - zb;
  };
  const double step = 2e-4;
  if (gap(0.0) <= 0.0) return kInf;  // the tests start every ball strictly inside
  for (double u = step; u <= span; u += step) {
    if (gap(u) <= 0.0) {
      double a = u - step, b = u;
      for (int k = 0; k < 100; ++k) {
        const double m = 0.5 * (a + b);
        (gap(m) <= 0.0 ? b : a) = m;
      }
      return t + b;
    }
  }
  return kInf;
}

TEST(WallLaws, HitTimesMatchBruteForceScanAcrossPieces) {
  for (const auto& c : kCases) {
    auto w = law(c.name, c.alpha);
    const auto* piecewise = dynamic_cast<const sim::PiecewiseLaw*>(w.get());
    // The sine has no pieces: count its quarter periods instead.
    auto piece_of = [&](double t) {
      const double f = w->phase(t);
      if (!piecewise) return static_cast<int>(f * 4);
      int k = 0;
      while (k + 1 < static_cast<int>(piecewise->pieces().size()) && f >= piecewise->pieces()[k].u1)
        ++k;
      return k;
    };
    sim::Rng rng(99);
    int hits = 0, later_piece = 0, later_period = 0;
    for (int trial = 0; trial < 600; ++trial) {
      const Side side = trial % 2 ? Side::Upper : Side::Lower;
      const double t = 40.0 * rng.uniform();
      const double s = w->offset(t);
      // A ball within 3 diameters of the wall, moving either way, slow or fast.
      const double d = 1e-3 + 3.0 * rng.uniform();
      const double z = side == Side::Lower ? s + 0.5 + d : s + 59.5 - d;
      const double vz = 3.0 * (2.0 * rng.uniform() - 1.0);
      const double span = 12.0;
      const double brute = brute_hit(*w, z, vz, t, span, side);
      const double exact = w->next_hit(z, vz, t, t + span, side);
      if (brute == kInf) {
        EXPECT_EQ(exact, kInf) << c.name << " trial " << trial;
        continue;
      }
      ASSERT_NE(exact, kInf) << c.name << " trial " << trial;
      // The scan steps 2e-4: a closing gap shallower than that may be missed by it, never found
      // late, so the exact root is at or before the scanned one.
      EXPECT_NEAR(exact, brute, 1e-7) << c.name << " trial " << trial << " z " << z << " vz " << vz;
      ++hits;
      if (piece_of(exact) != piece_of(t)) ++later_piece;
      if (exact - t > w->period()) ++later_period;
    }
    EXPECT_GT(hits, 200) << c.name;
    EXPECT_GT(later_piece, 50) << c.name;  // roots found across piece boundaries
    EXPECT_GT(later_period, 0) << c.name;  // and in a later period
  }
}

// After a hit the ball leaves the wall: the next hit is strictly later, never at the same time.
TEST(WallLaws, NoZeroTimeRepeatAfterAHit) {
  for (const auto& c : kCases) {
    auto w = law(c.name, c.alpha);
    sim::Rng rng(5);
    sim::Vec3 v(0.0, 0.0, 0.0);
    for (int trial = 0; trial < 500; ++trial) {
      const double t0 = 10.0 * rng.uniform();
      double z = w->offset(t0) + 0.5 + 2.0 * rng.uniform();
      double vz = -2.0 * rng.uniform() - 0.01;
      const double t = w->next_hit(z, vz, t0, kInf, Side::Lower);  // the envelope bounds it
      ASSERT_NE(t, kInf) << c.name << " trial " << trial << " z " << z << " vz " << vz << " t0 "
                         << t0;
      z += vz * (t - t0);
      v.z() = vz;
      sim::Rng unused(0);
      w->apply(v, t, Side::Lower, unused);
      EXPECT_GT(v.z(), w->speed(t)) << c.name;  // leaving in the wall's frame
      const double again = w->next_hit(z, v.z(), t, t + 50.0, Side::Lower);
      EXPECT_TRUE(again == kInf || again > t + 1e-9) << c.name << " " << again - t;
    }
  }
}

// A ball the saw-tooth's wall reaches exactly at a kink where it turns away (the lower wall at
// apogee, the upper at perigee): the gap closes at V1 - vz (or vz + V2) up to the kink and opens
// after it, so its root lies at the boundary, where rounding may put it just past the closing
// piece while the next piece, opening, has none. The contact must be found at the kink, and
// applied with the closing piece's wall speed (the other one would send the ball into the wall).
TEST(WallLaws, SawtoothKinkTouchIsFoundWithTheClosingPiece) {
  for (const double alpha : {0.5, 0.3}) {
    auto w = law("sawtooth", alpha);
    const double T = w->period();
    const double v1 = 2.0 / (alpha * T), v2 = 2.0 / ((1.0 - alpha) * T);
    sim::Rng rng(31);
    for (int trial = 0; trial < 4000; ++trial) {
      const bool lower = trial % 2 == 0;
      const Side side = lower ? Side::Lower : Side::Upper;
      // The kink, some periods on; the wall's contact plane there; the closing wall speed.
      const double tk = (lower ? alpha * T : T) + T * (trial % 5);
      const double plane = lower ? 1.0 + 0.5 : -1.0 + 59.5;
      const double w_closing = lower ? v1 : -v2;
      // Start within the closing piece, at a speed that closes before the kink and opens after.
      const double t0 = tk - (lower ? alpha : 1.0 - alpha) * T * rng.uniform();
      const double vz = -0.9 * v2 + 0.9 * (v1 + v2) * rng.uniform();
      const double z = plane - vz * (tk - t0);
      const double t = w->next_hit(z, vz, t0, t0 + 3 * T, side);
      ASSERT_NEAR(t, tk, 1e-11) << alpha << " trial " << trial << " t0 " << t0 << " vz " << vz;
      sim::Vec3 v(0.0, 0.0, vz);
      sim::Rng unused(0);
      w->apply(v, t, side, unused);
      EXPECT_NEAR(v.z(), w_closing - (vz - w_closing), 1e-12) << alpha << " trial " << trial;
      // It leaves: the next hit is strictly later.
      const double again = w->next_hit(z + vz * (t - t0), v.z(), t, t + 3 * T, side);
      EXPECT_TRUE(again == kInf || again > t + 1e-6) << alpha << " trial " << trial;
      // Missing the kink by 1e-9 is no contact there.
      const double away = lower ? 1e-9 : -1e-9;
      const double near_miss = w->next_hit(z + away, vz, t0, t0 + 3 * T, side);
      EXPECT_TRUE(near_miss == kInf || near_miss > tk + 1e-6) << alpha << " trial " << trial;
    }
  }
}

TEST(WallLaws, StaticWallsReflect) {
  auto w = law("static", 0.5);
  EXPECT_DOUBLE_EQ(w->next_hit(10.5, -2.0, 1.0, kInf, Side::Lower), 6.0);
  EXPECT_DOUBLE_EQ(w->next_hit(58.5, 0.5, 0.0, kInf, Side::Upper), 2.0);
  EXPECT_EQ(w->next_hit(10.5, 2.0, 0.0, kInf, Side::Lower), kInf);
  sim::Vec3 v(1.0, 2.0, -3.0);
  sim::Rng rng(0);
  w->apply(v, 0.0, Side::Lower, rng);
  EXPECT_EQ(v, sim::Vec3(1.0, 2.0, 3.0));
}

// Thermal walls re-emit with the flux law: <vz^2> = 2 T_w, <vx^2> = T_w over emitted balls.
TEST(WallLaws, ThermalReemissionFollowsTheFluxLaw) {
  sim::DriveParams d;
  d.law = sim::Law::Thermal;
  d.t_lower = 1.5;
  d.t_upper = 3.0;
  auto w = sim::make_wall_law(d, 60.0);
  sim::Rng rng(test::seed(8));
  const int n = 200000;
  double vz2 = 0, vx2 = 0, vz1 = 0;
  for (int i = 0; i < n; ++i) {
    sim::Vec3 v(0, 0, -1);
    w->apply(v, 0.0, Side::Lower, rng);
    ASSERT_GT(v.z(), 0.0);
    vz2 += v.z() * v.z() / n;
    vz1 += v.z() / n;
    vx2 += v.x() * v.x() / n;
  }
  // Rayleigh: <v> = sqrt(pi T / 2), <v^2> = 2T. Errors: sd/sqrt(n), about 0.3% here.
  EXPECT_NEAR(vz2, 3.0, 5 * 3.0 * std::sqrt(1.0 / n) * 1.0);
  EXPECT_NEAR(vz1, std::sqrt(M_PI * 1.5 / 2), 5 * 0.65 * std::sqrt(1.5 / n));
  EXPECT_NEAR(vx2, 1.5, 5 * 1.5 * std::sqrt(2.0 / n));
  sim::Vec3 v(0, 0, 1);
  w->apply(v, 0.0, Side::Upper, rng);
  EXPECT_LT(v.z(), 0.0);
}

// The upper wall at its own temperature T1: the same flux law, pointing down.
TEST(WallLaws, UpperThermalWallEmitsAtT1) {
  sim::DriveParams d;
  d.law = sim::Law::Thermal;
  d.t_lower = 1.0;
  d.t_upper = 4.0;
  auto w = sim::make_wall_law(d, 60.0);
  sim::Rng rng(test::seed(9));
  const int n = 100000;
  double vz2 = 0, vx2 = 0, vy2 = 0;
  for (int i = 0; i < n; ++i) {
    sim::Vec3 v(0, 0, 1);
    w->apply(v, 0.0, Side::Upper, rng);
    ASSERT_LT(v.z(), 0.0);
    vz2 += v.z() * v.z() / n, vx2 += v.x() * v.x() / n, vy2 += v.y() * v.y() / n;
  }
  // vz^2 is exponential of mean 2 T1 (sd 2 T1); vx^2 is T1 chi^2_1 (sd sqrt(2) T1): 5 errors.
  EXPECT_NEAR(vz2, 8.0, 5 * 8.0 / std::sqrt(n));
  EXPECT_NEAR(vx2, 4.0, 5 * 4.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(vy2, 4.0, 5 * 4.0 * std::sqrt(2.0 / n));
}

// Every wall that moves or not: in the wall's frame the normal speed reverses, scaled by e_w,
// v' = (1 + e_w) w - e_w v, and the tangential components stay (PHYSICS.md, Collisions).
TEST(WallLaws, EveryLawAppliesTheWallFrameRule) {
  sim::Rng rng(11);
  for (const char* name : {"static", "sawtooth", "biparabolic", "sine"}) {
    for (double alpha : {0.5, 0.3}) {
      sim::DriveParams d;
      d.law = sim::law_from_name(name);
      d.asymmetry = alpha;
      d.e_wall = 0.7;
      auto w = sim::make_wall_law(d, 60.0);
      for (int k = 0; k < 200; ++k) {
        const double t = 8.0 * rng.uniform(), wall = w->speed(t);
        for (Side side : {Side::Lower, Side::Upper}) {
          // Approaching the wall in its frame.
          const double rel = 0.01 + 3.0 * rng.uniform();
          const double vz = side == Side::Lower ? wall - rel : wall + rel;
          sim::Vec3 v(0.3, -0.2, vz);
          w->apply(v, t, side, rng);
          EXPECT_NEAR(v.z(), (1.0 + 0.7) * wall - 0.7 * vz, 1e-12 * (1 + std::abs(vz))) << name << " t = " << t;
          EXPECT_EQ(v.x(), 0.3);
          EXPECT_EQ(v.y(), -0.2);
        }
      }
    }
  }
}

}  // namespace

namespace {

// The sine's safe steps skip no root, however fast the wall or slow the ball: a fast shaking
// (b = 5, T = 0.5: peak wall speed 63) against balls of 1e-3 to 1, by a very fine scan.
TEST(SineWall, NoRootSkippedWithAFastWallAndSlowBalls) {
  sim::DriveParams d;
  d.law = sim::Law::Sine;
  d.amplitude = 5.0;
  d.period = 0.5;
  auto w = sim::make_wall_law(d, 60.0);
  sim::Rng rng(31);
  int hits = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Side side = trial % 2 ? Side::Upper : Side::Lower;
    const double t = rng.uniform();
    const double s = w->offset(t);
    const double gap = 0.01 + 9.0 * rng.uniform();
    const double z = side == Side::Lower ? s + 0.5 + gap : s + 59.5 - gap;
    const double speed = std::pow(10.0, -3.0 * rng.uniform());
    const double vz = (rng.uniform() < 0.5 ? -1 : 1) * speed;
    const double exact = w->next_hit(z, vz, t, t + 2.0, side);
    // Fine scan: the wall moves at most 63 * 2e-6 = 1.3e-4 per step.
    const double lo = w->contact().lo, hi = w->contact().hi;
    auto g = [&](double u) {
      const double zb = z + vz * u, sw = w->offset(t + u);
      return side == Side::Lower ? zb - (sw + lo) : (sw + hi) - zb;
    };
    double brute = kInf;
    for (double u = 2e-6; u <= 2.0; u += 2e-6)
      if (g(u) <= 0.0) {
        double a = u - 2e-6, b = u;
        for (int k = 0; k < 60; ++k) (g(0.5 * (a + b)) <= 0.0 ? b : a) = 0.5 * (a + b);
        brute = t + b;
        break;
      }
    if (brute == kInf) {
      EXPECT_EQ(exact, kInf) << trial;
    } else {
      ASSERT_NE(exact, kInf) << trial;
      EXPECT_NEAR(exact, brute, 1e-9) << trial;
      ++hits;
    }
  }
  EXPECT_GT(hits, 100);
}

// The contact time is within tolerance / closing speed of the true root.
TEST(SineWall, ContactTimeWithinTheStatedTolerance) {
  for (double tol : {1e-6, 1e-9, 1e-12}) {
    sim::DriveParams d;
    d.law = sim::Law::Sine;
    d.sine_tolerance = tol;
    auto w = sim::make_wall_law(d, 60.0);
    sim::Rng rng(3);
    for (int trial = 0; trial < 200; ++trial) {
      const double t = 4.0 * rng.uniform();
      const double z = w->offset(t) + 0.5 + 0.5 + rng.uniform();
      const double vz = -0.2 - rng.uniform();
      const double hit = w->next_hit(z, vz, t, kInf, Side::Lower);
      ASSERT_NE(hit, kInf);
      // Bisection to machine precision on the true gap.
      auto g = [&](double u) { return z + vz * (u - t) - (w->offset(u) + 0.5); };
      double a = t, b = hit + 1e-3;
      while (g(b) > 0) b += 1e-3;
      for (int k = 0; k < 200; ++k) (g(0.5 * (a + b)) <= 0 ? b : a) = 0.5 * (a + b);
      const double closing = std::abs(vz - w->speed(b));
      EXPECT_LE(std::abs(hit - b), tol / closing * 1.01 + 1e-14) << "tol " << tol;
      EXPECT_LE(hit, b + 1e-14);  // from the safe side: never after the contact
    }
  }
}

}  // namespace
