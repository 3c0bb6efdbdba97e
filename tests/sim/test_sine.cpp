// The sine wall's root search for balls far from the wall: a slow ball beyond the band the wall
// sweeps (the rest plane +- b) is flown to the band, not stepped towards it period by period
// (the soak found balls 1e5-1e9 periods away that ran the search out of steps: tests/data/soak).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "sim/drive.h"
#include "sim/rng.h"
#include "sim/stall.h"

namespace {

using sim::kInf;
using sim::Side;

std::unique_ptr<sim::WallLaw> sine(double amplitude, double period, double height) {
  sim::DriveParams d;
  d.law = sim::Law::Sine;
  d.amplitude = amplitude;
  d.period = period;
  return sim::make_wall_law(d, height);
}

// The first root of the gap after t0 by a scan of step h and a bisection (the reference).
double brute_root(const sim::WallLaw& w, double z, double vz, double t, double t0, double t1,
                  double h, Side side) {
  const double lo = w.contact().lo, hi = w.contact().hi;
  auto g = [&](double u) {
    const double zb = z + vz * (u - t), s = w.offset(u);
    return side == Side::Lower ? zb - (s + lo) : (s + hi) - zb;
  };
  for (double u = t0 + h; u <= t1; u += h)
    if (g(u) <= 0.0) {
      double a = u - h, b = u;
      for (int k = 0; k < 80; ++k) (g(0.5 * (a + b)) <= 0.0 ? b : a) = 0.5 * (a + b);
      return b;
    }
  return kInf;
}

// The soak's scene: b = 1, T = 0.047, a ball 0.38 beyond the band closing at 1.2e-5 (6.7e5
// periods away). Within the kernel's horizon there is no contact; with none, the contact comes
// within a period of the ball reaching the band.
TEST(SineFar, SlowBallBeyondTheBand) {
  const double period = 0.046936766553413431;
  auto w = sine(1.0, period, 20.0);
  const double z = 1.8842704710490099, vz = -1.2236438632457126e-05;
  EXPECT_EQ(w->next_hit(z, vz, 0.0, 11511.351652596722, Side::Lower), kInf);
  const double hit = w->next_hit(z, vz, 0.0, kInf, Side::Lower);
  const double entry = (z - (w->contact().lo + 1.0)) / -vz;
  ASSERT_NE(hit, kInf);
  const double ref = brute_root(*w, z, vz, 0.0, entry, entry + 2 * period, 1e-6, Side::Lower);
  ASSERT_NE(ref, kInf);
  EXPECT_NEAR(hit, ref, 1e-9);
  EXPECT_LE(hit, ref + 1e-12);  // never after the contact
}

// A slow ball moving away beyond the band never touches it, nor one that reaches the band only
// after the horizon; one that reaches it before (the soak's scene: 3.3e9 periods away) is touched
// within a period of the wall's.
TEST(SineFar, BeyondTheBandLeavingOrClosing) {
  const double b = 5.0025e-10, period = 5.3116030690547245;
  auto w = sine(b, period, 2.001);
  const double z = 1.3209837736179892, vz = 1.0426594091981093e-11;
  EXPECT_EQ(w->next_hit(z, -vz, 0.0, kInf, Side::Upper), kInf);
  const double entry = (w->contact().hi - b - z) / vz;
  EXPECT_EQ(w->next_hit(z, vz, 0.0, entry * (1 - 1e-9), Side::Upper), kInf);
  const double hit = w->next_hit(z, vz, 0.0, 17265103570.178101, Side::Upper);
  EXPECT_GE(hit, entry * (1 - 1e-15));
  EXPECT_LE(hit, entry + period);
}

// A ball 2e14 periods from the band (the soak's scene: b = 16.9, T = 0.076, 1.5e-15 D per unit
// of time): where it would arrive one tick of the clock is 2.6% of a period, and no contact time
// can be resolved. The run stops there (a Resolution stall), as for a Zeno cascade.
TEST(SineFar, ContactBeyondTheClockResolutionStops) {
  const double b = 16.869065000578345, period = 0.07606323359295325;
  auto w = sine(b, period, 227.6673698562045);
  const double z = 17.39224071268098, vz = -1.5030380583290303e-15;
  const double entry = (z - (w->contact().lo + b)) / -vz;
  try {
    w->next_hit(z, vz, 0.0, 138707051292587.67, Side::Lower);
    ADD_FAILURE() << "no stall";
  } catch (const sim::StallError& e) {
    EXPECT_EQ(e.stall().kind, sim::Stall::Kind::Resolution);
    EXPECT_NEAR(e.stall().span, entry, 2 * period);
    EXPECT_NE(std::string(e.what()).find("beyond the clock's resolution"), std::string::npos)
        << e.what();
  }
  // Before the horizon comes the band, nothing to resolve: no contact.
  EXPECT_EQ(w->next_hit(z, vz, 0.0, entry / 2, Side::Lower), kInf);
}

// A fast ball (the soak's: 1.1e14 D per unit of time against a wall of b = 1.5e-5) meets the
// wall when it gets there, not later: the safe step, written (rate + root) / a, cancelled to 0
// (then crept on by 4e-15 a step, 0.44 D at this speed) or to a huge step past the wall.
TEST(SineFar, FastBallMeetsTheWallOnTime) {
  auto w = sine(1.4999999999999999e-05, 4.0, 60.0);
  for (const double speed : {1e3, 1e8, 1.1e14}) {
    for (const double z : {2.1, 0.5 + 1e-5, 59.0}) {
      const double t = 0.3;
      const double hit = w->next_hit(z, -speed, t, kInf, Side::Lower);
      ASSERT_NE(hit, kInf);
      // Bisection on the true gap over the flight to the wall's farthest reach.
      auto g = [&](double u) { return z - speed * (u - t) - (w->offset(u) + 0.5); };
      double a = t, b = t + (z - 0.5 + 2e-5) / speed;
      for (int k = 0; k < 200; ++k) (g(0.5 * (a + b)) <= 0 ? b : a) = 0.5 * (a + b);
      const double tol = std::max(1e-12, 8 * 2.2e-16 * (z + 60.0));  // the default tolerance, or the floor
      EXPECT_LE(hit, b * (1 + 1e-15)) << speed << " " << z;  // never after the contact
      EXPECT_GE(hit, b - 1.01 * tol / speed - 1e-15 * b) << speed << " " << z;
    }
  }
}

// Balls a few periods from the band, both walls, against a fine scan: the flight to the band
// skips no contact (a band drawn too narrow would land past the contacts at its edge).
TEST(SineFar, NoContactSkippedNearTheBandEdge) {
  const double b = 1.0, period = 1.0, height = 20.0;
  auto w = sine(b, period, height);
  sim::Rng rng(17);
  int hits = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Side side = trial % 2 ? Side::Upper : Side::Lower;
    const double t = period * rng.uniform();
    const double speed = 0.05 + 0.5 * rng.uniform();
    const double away = speed * period * 3.0 * rng.uniform();  // up to 3 periods from the band
    const double lo = w->contact().lo, hi = w->contact().hi;
    const double z = side == Side::Lower ? lo + b + away : hi - b - away;
    const double vz = side == Side::Lower ? -speed : speed;
    const double end = t + away / speed + 2.0 * period;
    const double hit = w->next_hit(z, vz, t, end, side);
    const double ref = brute_root(*w, z, vz, t, t, end, 2e-6, side);
    if (ref == kInf) {
      EXPECT_EQ(hit, kInf) << trial;
      continue;
    }
    ASSERT_NE(hit, kInf) << trial;
    EXPECT_NEAR(hit, ref, 1e-9) << trial;
    ++hits;
  }
  EXPECT_GT(hits, 50);
}

}  // namespace
