// g-jitter (sim/jitter.h, sim/jittered_wall.h) and the safe steps under it (sim/safe_steps.h).
// Each test checks what the mechanics predicts: the safe steps never skip a root, not even across
// a kink; the signal's derivatives, epoch and band statistics; every law's contact under jitter
// against a brute-force search of the gap; a ball's whole chain of wall events against the
// analytic flight in the cell's frame; ball-ball times unchanged by a uniform acceleration; and
// the gas's momentum balance, N d' plus the walls' impulses.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "sim/drive.h"
#include "sim/jitter.h"
#include "sim/jittered_wall.h"
#include "sim/kernel.h"
#include "sim/rng.h"
#include "sim/safe_steps.h"
#include "tests/sim/brute_root.h"

namespace {

using sim::Vec3;
using Kind = sim::SafeStepEnd::Kind;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
const auto kNoBreak = [](double) { return sim::kInf; };

// gap(u) = 2 - u/2 - u^2/4 meets zero at u = 2; |gap''| = 1/2.
TEST(SafeSteps, FindTheRootOfAParabolaToTheTolerance) {
  auto gap = [](double u, double* rate) {
    *rate = -0.5 - 0.5 * u;
    return 2.0 - 0.5 * u - 0.25 * u * u;
  };
  double rate = 0.0;
  const double g = gap(0.0, &rate);
  const sim::SafeStepEnd end = sim::safe_steps(gap, kNoBreak, 0.0, g, rate, 10.0, 0.5, 1e-12, 1.0);
  ASSERT_EQ(end.kind, Kind::Root);
  EXPECT_NEAR(end.u, 2.0, 1e-11);
  // With a span that ends before the root: beyond it.
  EXPECT_EQ(sim::safe_steps(gap, kNoBreak, 0.0, g, rate, 1.9, 0.5, 1e-12, 1.0).kind, Kind::Beyond);
}

// A gap closing slowly until a kink at u = 1, then fast (a saw-tooth wall turning towards the
// ball): 1 - u/10 before, 0.9 - 100 (u - 1) after, root at 1.009. With no curvature the first step
// would reach u = 10, far past the root; stopping at the break finds it.
TEST(SafeSteps, NeverStepAcrossABreak) {
  auto gap = [](double u, double* rate) {
    *rate = u < 1.0 ? -0.1 : -100.0;
    return u < 1.0 ? 1.0 - 0.1 * u : 0.9 - 100.0 * (u - 1.0);
  };
  auto at_one = [](double u) { return u < 1.0 ? 1.0 : sim::kInf; };
  double rate = 0.0;
  const double g = gap(0.0, &rate);
  const sim::SafeStepEnd end = sim::safe_steps(gap, at_one, 0.0, g, rate, 20.0, 0.0, 1e-12, 1.0);
  ASSERT_EQ(end.kind, Kind::Root);
  EXPECT_NEAR(end.u, 1.009, 1e-12);
  const sim::SafeStepEnd blind = sim::safe_steps(gap, kNoBreak, 0.0, g, rate, 20.0, 0.0, 1e-12, 1.0);
  EXPECT_GT(std::abs(blind.u - 1.009), 1.0) << "without the break the step skips the root";
}

// Random smooth gaps c + sum A sin(w u + p) with the bound sum A w^2: the root is the first sign
// change of a dense sampling, bisected; where the sampling finds none, none is found.
TEST(SafeSteps, NeverSkipARootOfARandomSmoothGap) {
  sim::Rng rng(5);
  int roots = 0;
  for (int trial = 0; trial < 400; ++trial) {
    double amp[3], w[3], p[3], a = 0.0;
    for (int m = 0; m < 3; ++m) {
      amp[m] = rng.uniform(), w[m] = 0.5 + 6.0 * rng.uniform(), p[m] = kTwoPi * rng.uniform();
      a += amp[m] * w[m] * w[m];
    }
    const double c = 0.05 + 2.0 * rng.uniform();
    auto value = [&](double u) {
      double g = c;
      for (int m = 0; m < 3; ++m) g += amp[m] * std::sin(w[m] * u + p[m]);
      return g;
    };
    auto gap = [&](double u, double* rate) {
      *rate = 0.0;
      for (int m = 0; m < 3; ++m) *rate += amp[m] * w[m] * std::cos(w[m] * u + p[m]);
      return value(u);
    };
    if (value(0.0) <= 0.0) continue;
    const double span = 10.0, step = 1e-4;
    double ref = sim::kInf;
    for (double u = 0.0; u < span; u += step) {
      if (value(u + step) > 0.0) continue;
      double lo = u, hi = u + step;
      for (int it = 0; it < 80; ++it) (value(0.5 * (lo + hi)) > 0.0 ? lo : hi) = 0.5 * (lo + hi);
      ref = hi;
      break;
    }
    double rate = 0.0;
    const double g0 = gap(0.0, &rate);
    const sim::SafeStepEnd end = sim::safe_steps(gap, kNoBreak, 0.0, g0, rate, span, a, 1e-13, 1.0);
    if (ref == sim::kInf) {
      EXPECT_EQ(end.kind, Kind::Beyond) << "trial " << trial;
      continue;
    }
    ++roots;
    ASSERT_EQ(end.kind, Kind::Root) << "trial " << trial;
    EXPECT_NEAR(end.u, ref, 1e-9) << "trial " << trial;
  }
  EXPECT_GT(roots, 150);
}

// d'' = j and d' is d's rate (central differences); an epoch E shifts the clock by E; the bounds
// are the sums of the amplitudes' terms and hold at every sample.
TEST(Jitter, ItsShiftIsTheTwiceIntegratedAccelerationAtEveryEpoch) {
  const std::vector<sim::Tone> tones{{0.3, 0.7, 0.4}, {0.05, 3.1, -1.0}, {0.2, 0.13, 2.0}};
  sim::Jitter j(tones);
  const double h = 1e-3;
  double max_j = 0.0, max_d = 0.0;
  for (double t = 0.0; t < 40.0; t += 0.37) {
    const double d2 = (j.shift(t + h) - 2.0 * j.shift(t) + j.shift(t - h)) / (h * h);
    EXPECT_NEAR(d2, j.acceleration(t), 1e-5) << t;
    EXPECT_NEAR((j.shift(t + h) - j.shift(t - h)) / (2.0 * h), j.shift_rate(t), 1e-6) << t;
    max_j = std::max(max_j, std::abs(j.acceleration(t)));
    max_d = std::max(max_d, std::abs(j.shift(t)));
  }
  EXPECT_DOUBLE_EQ(j.bound(), 0.55);
  EXPECT_LE(max_j, j.bound());
  EXPECT_LE(max_d, j.reach());
  double reach = 0.0, range = 0.0;
  for (const sim::Tone& t : tones) {
    const double w = kTwoPi * t.frequency;
    reach += t.amplitude / (w * w), range += 2.0 * t.amplitude / w;
  }
  EXPECT_DOUBLE_EQ(j.reach(), reach);
  EXPECT_DOUBLE_EQ(j.rate_range(), range);
  // The acceleration is the tones' own: sum a sin(2 pi f t + p).
  EXPECT_NEAR(j.acceleration(1.5), 0.3 * std::sin(kTwoPi * 0.7 * 1.5 + 0.4) + 0.05 * std::sin(kTwoPi * 3.1 * 1.5 - 1.0) +
                                       0.2 * std::sin(kTwoPi * 0.13 * 1.5 + 2.0), 1e-15);
  sim::Jitter later(tones);
  later.set_epoch(1234.5);
  for (double t : {0.0, 0.8, 3.3})
    EXPECT_NEAR(later.shift_rate(t), j.shift_rate(1234.5 + t), 1e-11) << t;
}

// The random band: one tone in each part of the band, equal amplitudes rms sqrt(2/K), its mean
// square over a long time rms^2 (the cross terms average out as 1 / (T df), df the band's part);
// the same seed the same tones.
TEST(Jitter, ARandomBandHasItsRmsAndItsBand) {
  const double rms = 0.02, lo = 0.5, hi = 2.5;
  const int count = 32;
  const auto tones = sim::band_limited(rms, lo, hi, count, 9);
  ASSERT_EQ(tones.size(), 32u);
  const double part = (hi - lo) / count;
  for (int k = 0; k < count; ++k) {
    EXPECT_GE(tones[k].frequency, lo + k * part);
    EXPECT_LT(tones[k].frequency, lo + (k + 1) * part);
    EXPECT_DOUBLE_EQ(tones[k].amplitude, rms * std::sqrt(2.0 / count));
  }
  sim::Jitter j(tones);
  double sum = 0.0;
  int n = 0;
  for (double t = 0.0; t < 4000.0; t += 0.0173, ++n) sum += j.acceleration(t) * j.acceleration(t);
  EXPECT_NEAR(std::sqrt(sum / n), rms, 0.03 * rms);
  // Its values: kurtosis 3 - 1.5 / tones (a Gaussian's is 3), here with 4 tones over a long time.
  sim::Jitter four(sim::band_limited(rms, lo, hi, 4, 2));
  double m2 = 0.0, m4 = 0.0;
  int samples = 0;
  for (double t = 0.0; t < 40000.0; t += 0.0173, ++samples) {
    const double x2 = four.acceleration(t) * four.acceleration(t);
    m2 += x2, m4 += x2 * x2;
  }
  m2 /= samples, m4 /= samples;
  EXPECT_NEAR(m4 / (m2 * m2), 3.0 - 1.5 / 4.0, 0.03);
  EXPECT_EQ(sim::band_limited(rms, lo, hi, count, 9), tones);
  EXPECT_NE(sim::band_limited(rms, lo, hi, count, 10), tones);
  EXPECT_THROW(sim::band_limited(rms, 2.0, 1.0, count, 9), std::invalid_argument);
  EXPECT_THROW(sim::Jitter({{-1.0, 1.0, 0.0}}), std::invalid_argument);
  EXPECT_THROW(sim::Jitter({{1.0, 0.0, 0.0}}), std::invalid_argument);
}

std::vector<sim::Tone> test_tones() { return {{0.4, 0.3, 0.5}, {0.25, 1.7, 2.0}}; }

// Under jitter, every law's contact with a parabola is the first root of the gap between the
// ball's flight and the wall's motion less the jitter's shift, against a brute-force search.
TEST(Jitter, EachWallLawMeetsAFlightAtTheFirstRootOfItsJitteredGap) {
  sim::Rng rng(23);
  for (sim::Law law : {sim::Law::Static, sim::Law::Sawtooth, sim::Law::Biparabolic, sim::Law::Sine,
                       sim::Law::Thermal}) {
    sim::DriveParams drive;
    drive.law = law;
    drive.asymmetry = 0.3;
    sim::Jitter jitter(test_tones());
    jitter.set_epoch(37.0);
    sim::Jittered w(sim::make_wall_law(drive, 60.0), jitter);
    w.set_epoch(37.0);
    const auto& plain = w.drive();
    const double lo = w.contact().lo, hi = w.contact().hi, period = w.period();
    int met = 0;
    for (int trial = 0; trial < 240; ++trial) {
      const bool lower = trial % 2 == 0;
      const sim::Side side = lower ? sim::Side::Lower : sim::Side::Upper;
      const double gz = trial % 3 == 0 ? 0.0 : (trial % 3 == 1 ? -1.0 : 0.6) * (0.2 + rng.uniform());
      const double t = period * 10.0 * rng.uniform();
      const double d = 1.2 + 2.0 * rng.uniform();
      const double z = (lower ? lo + d : hi - d) - jitter.shift(t);  // the falling frame's height
      const double vz = 3.0 * (rng.uniform() - 0.5);
      // The gap in the cell's frame: the flight plus the shift against the drive's own wall.
      auto gap = [&](double u) {
        const double zb = z + (vz + 0.5 * gz * u) * u + jitter.shift(t + u), s = plain.offset(t + u);
        return lower ? zb - (s + lo) : (s + hi) - zb;
      };
      const double horizon = t + 3.0 * period;
      const double hit = w.hit_time(z, vz, gz, t, horizon, side);
      // The reference: the first sampled sign change, bisected.
      const double ref = t + test::first_contact_by_sampling(gap, horizon - t, period / 20000.0);
      if (ref == sim::kInf) {
        EXPECT_EQ(hit, sim::kInf) << sim::law_name(law) << " trial " << trial;
        continue;
      }
      ++met;
      EXPECT_NEAR(hit, ref, 1e-9) << sim::law_name(law) << " trial " << trial << " gz " << gz << " z " << z << " vz " << vz << " t " << t;
    }
    EXPECT_GT(met, 60) << sim::law_name(law);
  }
}

// One ball between the walls of a drive law under jitter (and gravity g): from each wall event
// (time, velocity after, in the cell's frame) to the next, its flight in the cell's frame is
// z + v u + g u^2 / 2 + d(t + u) - d(t) - d'(t) u. At the next event it is on the wall's contact
// plane, and its velocity after is the law's rule applied to the one it came with; for 400
// events, across the kernel's clock shifts.
void expect_chain(sim::Law law, double g, double e_wall) {
  sim::GasParams gas;
  gas.n = 1;
  gas.gravity = g;
  gas.box = Vec3(4.0, 4.0, 8.0);
  gas.jitter = test_tones();
  gas.wall_rest_speed = 0.0;
  sim::DriveParams drive;
  drive.law = law;
  drive.amplitude = 0.5;
  drive.e_wall = e_wall;
  sim::Kernel k(gas, sim::make_wall_law(drive, gas.box.z()));
  const Vec3 r0(2.0, 2.0, 4.0), v0(0.0, 0.0, 2.5);
  k.place(std::vector<Vec3>{r0}, std::vector<Vec3>{v0});
  const sim::Jitter d(test_tones());  // epoch 0: absolute times
  const auto plain = sim::make_wall_law(drive, gas.box.z());
  const double period = plain->period();
  auto local = [&](double t) { return t - std::floor(t / period) * period; };
  struct Event { double t, v; sim::Side side; };
  std::vector<Event> events;
  k.observe_walls([&](int, sim::Side side, double t, const Vec3& v) { events.push_back({t, v.z(), side}); });
  double z = r0.z(), v = v0.z(), t = 0.0;
  int checked = 0;
  while (checked < 400) {
    events.clear();
    k.run({UINT64_MAX, sim::kInf, 1});
    for (const Event& e : events) {
      const double u = e.t - t;
      const double at = z + (v + 0.5 * g * u) * u + d.shift(e.t) - d.shift(t) - d.shift_rate(t) * u;
      const double s = plain->offset(local(e.t));
      const double plane = e.side == sim::Side::Lower ? s + 0.5 : s + gas.box.z() - 0.5;
      ASSERT_NEAR(at, plane, 1e-8) << sim::law_name(law) << " event " << checked << " t " << e.t;
      const double before = v + g * u + d.shift_rate(e.t) - d.shift_rate(t);
      const double w = plain->speed(local(e.t));
      if (law != sim::Law::Thermal)
        ASSERT_NEAR(e.v, w - e_wall * (before - w), 1e-8) << sim::law_name(law) << " event " << checked;
      z = plane, v = e.v, t = e.t;
      ++checked;
    }
  }
  EXPECT_GT(k.time(), 2.0 * 64.0 * period) << "the clock was shifted on the way (every 64 periods)";
  // A frame between events: the ball where its flight since the last one puts it.
  events.clear();
  k.run({UINT64_MAX, 0.37 * period, UINT64_MAX});
  for (const Event& e : events) {
    const double s = plain->offset(local(e.t));
    z = e.side == sim::Side::Lower ? s + 0.5 : s + gas.box.z() - 0.5, v = e.v, t = e.t;
  }
  const sim::Frame f = k.frame();
  const double u = f.time - t;
  EXPECT_NEAR(f.positions[0].z(), z + (v + 0.5 * g * u) * u + d.shift(f.time) - d.shift(t) - d.shift_rate(t) * u, 1e-8);
  EXPECT_NEAR(f.velocities[0].z(), v + g * u + d.shift_rate(f.time) - d.shift_rate(t), 1e-8);
  EXPECT_NEAR(f.wall_offset, plain->offset(local(f.time)), 1e-12) << "the cell's own wall, not the falling frame's";
}

TEST(Jitter, ABallsWallEventsFollowItsFlightInTheCellsFrame) {
  for (sim::Law law : {sim::Law::Static, sim::Law::Sawtooth, sim::Law::Biparabolic, sim::Law::Sine})
    for (double g : {0.0, -0.4}) {
      SCOPED_TRACE(sim::law_name(law) + " g " + std::to_string(g));
      expect_chain(law, g, law == sim::Law::Static ? 1.0 : 0.9);
    }
}

// The same seed gives the same gas with jitter as without: positions and velocities in the cell's
// frame, at the start and at a later absolute start time.
TEST(Jitter, StartsFromTheSameGasAsWithout) {
  for (double t_start : {0.0, 123.4}) {
    sim::GasParams gas;
    gas.n = 50;
    gas.t_start = t_start;
    sim::DriveParams drive;
    drive.law = sim::Law::Sine;
    sim::Kernel plain(gas, sim::make_wall_law(drive, gas.box.z()));
    gas.jitter = test_tones();
    sim::Kernel jittered(gas, sim::make_wall_law(drive, gas.box.z()));
    const sim::Frame a = plain.frame(), b = jittered.frame();
    for (int i = 0; i < gas.n; ++i) {
      EXPECT_NEAR((a.positions[i] - b.positions[i]).norm(), 0.0, 1e-12) << i;
      EXPECT_NEAR((a.velocities[i] - b.velocities[i]).norm(), 0.0, 1e-12) << i;
    }
    EXPECT_EQ(a.wall_offset, b.wall_offset);
  }
}

// A ball all but at rest in the band the jittered floor reaches, nothing else in the cell: its
// searches stop a period ahead and are taken up again (rechecks) until its gap, in the cell's
// frame, closes; it meets the floor at the first root of that gap.
TEST(Jitter, ASlowBallInTheBandMeetsTheFloorWhereItsGapFirstCloses) {
  sim::GasParams gas;
  gas.n = 1;
  // d = 0.2 cos(w t), w = 2 pi 0.05 (a period of 20), d' = 0 at t = 0: from rest the ball's height
  // goes as z0 + v0 t + d(t) - d(0), down to 0.4 below z0.
  gas.jitter = {{0.2 * std::pow(2.0 * std::numbers::pi * 0.05, 2), 0.05, -0.5 * std::numbers::pi}};
  sim::DriveParams drive;
  drive.law = sim::Law::Static;
  sim::Kernel k(gas, sim::make_wall_law(drive, gas.box.z()));
  const double z0 = 0.62, v0 = 1e-4;
  k.place(std::vector<Vec3>{Vec3(10, 10, z0)}, std::vector<Vec3>{Vec3(0, 0, v0)});
  double hit = -1.0;
  k.observe_walls([&](int, sim::Side side, double t, const Vec3&) {
    if (hit < 0.0 && side == sim::Side::Lower) hit = t;
  });
  k.run({UINT64_MAX, 200.0, UINT64_MAX});
  const sim::Jitter d(gas.jitter);
  auto gap = [&](double t) { return z0 + v0 * t + d.shift(t) - d.shift(0.0) - d.shift_rate(0.0) * t - 0.5; };
  double ref = -1.0;
  for (double t = 0.0; t < 200.0; t += 1e-3) {
    if (gap(t + 1e-3) > 0.0) continue;
    double a = t, b = t + 1e-3;
    for (int it = 0; it < 80; ++it) (gap(0.5 * (a + b)) > 0.0 ? a : b) = 0.5 * (a + b);
    ref = b;
    break;
  }
  ASSERT_GT(ref, 2.0) << "the floor reaches it after some periods";
  EXPECT_NEAR(hit, ref, 1e-9);
  EXPECT_GT(k.counters().rechecks, 0u);
}

// Two balls meeting head on in the middle of the cell, with and without jitter: a uniform
// acceleration moves both alike, so they meet at the same time, with the same relative velocity.
TEST(Jitter, LeavesBallBallTimesAsTheyAre) {
  double when[2] = {0, 0}, dv[2] = {0, 0};
  for (int jittered = 0; jittered < 2; ++jittered) {
    sim::GasParams gas;
    gas.n = 2;
    if (jittered) gas.jitter = test_tones();
    sim::DriveParams drive;
    drive.law = sim::Law::Static;
    sim::Kernel k(gas, sim::make_wall_law(drive, 60.0));
    k.place(std::vector<Vec3>{Vec3(10, 10, 20), Vec3(10.3, 10, 33)}, std::vector<Vec3>{Vec3(0, 0, 0.7), Vec3(0, 0, -0.6)});
    k.observe_collisions([&](const sim::CollisionRecord& c) {
      if (when[jittered] == 0.0) when[jittered] = k.time(), dv[jittered] = (c.vi_after - c.vj_after).z();
    });
    k.run({1, sim::kInf, UINT64_MAX});
  }
  EXPECT_GT(when[0], 5.0);
  EXPECT_NEAR(when[1], when[0], 1e-12);
  EXPECT_NEAR(dv[1], dv[0], 1e-12);
}

// An elastic gas between fixed elastic walls under jitter: its momentum along z in the cell's
// frame changes by N (d'(t2) - d'(t1)) from the jitter and by 2 v (v the velocity after) at each
// wall event; ball-ball collisions keep it. Across the side walls and clock shifts.
TEST(Jitter, AGasMomentumChangesByTheJittersPullAndTheWallsImpulses) {
  sim::GasParams gas;
  gas.n = 200;
  gas.seed = 4;
  gas.jitter = test_tones();
  sim::DriveParams drive;
  drive.law = sim::Law::Static;
  sim::Kernel k(gas, sim::make_wall_law(drive, gas.box.z()));
  double impulses = 0.0;
  k.observe_walls([&](int, sim::Side, double, const Vec3& v) { impulses += 2.0 * v.z(); });
  const sim::Jitter d(test_tones());
  const double p0 = k.momentum().z(), t0 = k.time();
  for (int chunk = 0; chunk < 10; ++chunk) {
    k.run({UINT64_MAX, 50.0, UINT64_MAX});
    const double expected = p0 + gas.n * (d.shift_rate(k.time()) - d.shift_rate(t0)) + impulses;
    EXPECT_NEAR(k.momentum().z(), expected, 1e-9 * gas.n) << "t " << k.time();
  }
  EXPECT_GT(k.wall_events(), 1000u);
  EXPECT_GT(k.collisions(), 1000u);
  EXPECT_GT(k.min_pair_distance(), 1.0 - 1e-9);
}

}  // namespace
