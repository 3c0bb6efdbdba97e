// Gravity in the kernel: free flights are parabolas, and every event on them is exact. Each test
// checks a number the mechanics predicts: the parabola itself across cell crossings, the bounce
// times of an elastic ball over 10^4 bounces, the kinetic plus potential energy of an elastic
// gas, the earliest contact of a parabola with each moving wall (against a brute-force search of
// the gap), and the barometric law between two thermal walls at one temperature.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "sim/drive.h"
#include "sim/kernel.h"
#include "sim/rng.h"
#include "sim/roots.h"
#include "tests/sim/brute_root.h"

namespace {

using sim::Vec3;

sim::Kernel one_ball(double g, const Vec3& r, const Vec3& v, sim::Law law = sim::Law::Static,
                     double e_wall = 1.0, Vec3 box = Vec3(20.0, 20.0, 60.0)) {
  sim::GasParams gas;
  gas.n = 1;
  gas.gravity = g;
  gas.box = box;
  sim::DriveParams drive;
  drive.law = law;
  drive.e_wall = e_wall;
  sim::Kernel k(gas, sim::make_wall_law(drive, box.z()));
  k.place(std::vector<Vec3>{r}, std::vector<Vec3>{v});
  return k;
}

// A gas of n balls between fixed walls (restitution e_wall) under gravity g, in the 20x20x60 cell.
sim::Kernel fixed_walls_gas(int n, double e, double g, double e_wall = 1.0, uint64_t seed = 1) {
  sim::GasParams gas;
  gas.n = n;
  gas.e = e;
  gas.seed = seed;
  gas.gravity = g;
  sim::DriveParams drive;
  drive.law = sim::Law::Static;
  drive.e_wall = e_wall;
  return sim::Kernel(gas, sim::make_wall_law(drive, gas.box.z()));
}

// A ball thrown up through 40 layers of cells and falling back through them, never touching a
// wall: at every frame it is where the parabola puts it, to round-off (the cell crossings it made
// on the way, up and down, did not move it).
TEST(Gravity, AFreeBallIsOnItsParabolaAcrossEveryCellItCrosses) {
  const double g = -1.0;
  const Vec3 r0(10.0, 10.0, 5.0), v0(0.3, -0.2, 9.0);
  sim::Kernel k = one_ball(g, r0, v0);
  for (int step = 1; step <= 360; ++step) {
    k.run({UINT64_MAX, 0.05, UINT64_MAX});
    const double t = 0.05 * step;
    const sim::Frame f = k.frame();
    ASSERT_NEAR(f.time, t, 1e-12);
    const Vec3 r = r0 + v0 * f.time + Vec3(0.0, 0.0, 0.5 * g * f.time * f.time);
    const Vec3 v = v0 + Vec3(0.0, 0.0, g * f.time);
    EXPECT_NEAR((f.positions[0] - r).norm(), 0.0, 1e-11) << "t = " << t;
    EXPECT_NEAR((f.velocities[0] - v).norm(), 0.0, 1e-12) << "t = " << t;
  }
  EXPECT_EQ(k.wall_events(), 0u);
  EXPECT_GT(k.counters().crossings, 70u);  // up through the layers and back down
}

// An elastic ball dropped from height h on a fixed floor under g: it meets the floor at
// t_k = (2k + 1) sqrt(2h/|g|), each time at the speed sqrt(2|g|h), for 10^4 bounces. Round-off
// only: the time error grows with the bounce count (each bounce's time is reckoned from the
// last, to a few ulps of a time up to 6e4), far below 1e-8.
TEST(Gravity, AnElasticBallBouncesOnTheFloorAtTheParabolasTimesFor10000Bounces) {
  const double g = -2.5, h = 10.0, lo = 0.5;
  const double t0 = std::sqrt(2.0 * h / -g), speed = std::sqrt(2.0 * -g * h);
  sim::Kernel k = one_ball(g, Vec3(7.0, 7.0, lo + h), Vec3::Zero(), sim::Law::Static, 1.0,
                           Vec3(14.0, 14.0, 30.0));
  std::vector<double> times, speeds;
  k.observe_walls([&](int, sim::Side side, double t, const Vec3& v) {
    EXPECT_EQ(side, sim::Side::Lower);
    times.push_back(t);
    speeds.push_back(v.z());
  });
  k.run({UINT64_MAX, 20001.0 * t0, UINT64_MAX});
  ASSERT_EQ(times.size(), 10000u);
  double worst_t = 0.0, worst_v = 0.0;
  for (size_t j = 0; j < times.size(); ++j) {
    worst_t = std::max(worst_t, std::abs(times[j] - (2.0 * j + 1.0) * t0));
    worst_v = std::max(worst_v, std::abs(speeds[j] - speed));
  }
  EXPECT_LT(worst_t, 1e-8);
  EXPECT_LT(worst_v, 1e-9 * speed);
  // Between bounces it reaches h again: at the last apex it is at rest at lo + h.
  sim::Kernel apex = one_ball(g, Vec3(7.0, 7.0, lo + h), Vec3::Zero(), sim::Law::Static, 1.0,
                              Vec3(14.0, 14.0, 30.0));
  apex.run({UINT64_MAX, 200.0 * t0, UINT64_MAX});
  EXPECT_NEAR(apex.frame().positions[0].z(), lo + h, 1e-9);
  EXPECT_NEAR(apex.frame().velocities[0].z(), 0.0, 1e-9);
}

// An elastic gas under gravity between fixed elastic walls: kinetic plus potential energy (m = 1,
// -g sum z) is conserved by every event, ball-ball, wall and side wall, while energy moves
// between the two (the gas falls).
TEST(Gravity, AnElasticGasKeepsItsKineticPlusPotentialEnergy) {
  for (double g : {-0.5, 0.3}) {
    sim::Kernel k = fixed_walls_gas(400, 1.0, g, 1.0, 5);
    const double e0 = k.kinetic_energy() + k.potential_energy();
    const double kin0 = k.kinetic_energy();
    for (int chunk = 0; chunk < 10; ++chunk) {
      k.run({3000, sim::kInf, UINT64_MAX});
      EXPECT_NEAR(k.kinetic_energy() + k.potential_energy(), e0, 1e-10 * std::abs(e0)) << "g = " << g;
    }
    EXPECT_GT(k.kinetic_energy(), 1.5 * kin0) << "the gas fell: potential energy became kinetic";
    EXPECT_GT(k.min_pair_distance(), 1.0 - 1e-9);
    EXPECT_TRUE(k.all_inside(1e-9));
  }
}

// The earliest contact of a parabola with each wall law, against a brute-force search: the gap
// g(t) = z + vz u + gz u^2 / 2 - (s(t) + lo) (or its mirror at the upper wall) sampled finely over
// three periods, the first sign change found and bisected. Random states, both signs of gravity:
// balls coming from inside the cell, and balls hopping off the wall.
TEST(Gravity, EachWallLawMeetsAParabolaAtTheFirstRootOfItsGap) {
  sim::Rng rng(17);
  for (sim::Law law : {sim::Law::Static, sim::Law::Sawtooth, sim::Law::Biparabolic, sim::Law::Sine,
                       sim::Law::Thermal}) {
    sim::DriveParams drive;
    drive.law = law;
    drive.asymmetry = 0.3;
    drive.sine_tolerance = 1e-13;
    auto w = sim::make_wall_law(drive, 60.0);
    const double lo = w->contact().lo, hi = w->contact().hi, period = w->period();
    int met = 0;
    for (int trial = 0; trial < 300; ++trial) {
      const bool lower = trial % 2 == 0;
      const sim::Side side = lower ? sim::Side::Lower : sim::Side::Upper;
      const double gz = (trial % 4 < 2 ? -1.0 : 0.6) * (0.2 + 2.0 * rng.uniform());
      const double t = period * 10.0 * rng.uniform();
      const double d = 1.2 + 3.0 * rng.uniform();  // from the rest plane, into the cell
      double z = lower ? lo + d : hi - d;
      double vz = 3.0 * (rng.uniform() - 0.5);
      if (trial % 3 == 0) {
        // Just off the wall, leaving it (a hop): pulled back, it falls onto the wall again after
        // leaving the band the wall sweeps, or before.
        const double gap0 = 0.5 * rng.uniform(), away = 0.1 + 2.0 * rng.uniform();
        z = lower ? w->offset(t) + lo + gap0 : w->offset(t) + hi - gap0;
        vz = lower ? w->speed(t) + away : w->speed(t) - away;
      }
      auto gap = [&](double u) {
        const double zb = z + (vz + 0.5 * gz * u) * u, s = w->offset(t + u);
        return lower ? zb - (s + lo) : (s + hi) - zb;
      };
      const double horizon = t + 3.0 * period;
      const double hit = w->hit_time(z, vz, gz, t, horizon, side);
      // The reference: the first sampled sign change, bisected.
      const double ref = t + test::first_contact_by_sampling(gap, horizon - t, period / 20000.0);
      if (ref == sim::kInf) {
        EXPECT_EQ(hit, sim::kInf) << sim::law_name(law) << " trial " << trial;
        continue;
      }
      ++met;
      EXPECT_NEAR(hit, ref, 1e-9) << sim::law_name(law) << " trial " << trial << " gz " << gz;
    }
    EXPECT_GT(met, 100) << sim::law_name(law);
  }
}

// Thermal walls at one temperature T at both ends, an elastic dilute gas, gravity g: the gas is
// in equilibrium at T, its density the barometric law n(z) ~ exp(-|g| z / T) between the walls'
// contact planes lo and hi, and its temperature the same at every height. Compared: the mean
// height with the truncated exponential's, lo + 1/k - L / (e^{kL} - 1) with k = |g|/T,
// L = hi - lo; the share of the gas below the mean's exponential scale height; and <v_z^2>
// below and above the median height, each within 4 standard errors of batch means.
TEST(Gravity, ADiluteGasBetweenTwoThermalWallsAtOneTemperatureFollowsTheBarometricLaw) {
  const double temperature = 1.0, g = -0.05;
  sim::GasParams gas;
  gas.n = 30;
  gas.e = 1.0;
  gas.seed = 3;
  gas.gravity = g;
  gas.t_init = temperature;
  sim::DriveParams drive;
  drive.law = sim::Law::Thermal;
  drive.t_lower = drive.t_upper = temperature;
  sim::Kernel k(gas, sim::make_wall_law(drive, gas.box.z()));
  k.run({UINT64_MAX, 2000.0, UINT64_MAX});  // to equilibrium
  const double lo = 0.5, hi = 59.5, L = hi - lo, kk = -g / temperature;
  const double mean_z = lo + 1.0 / kk - L / std::expm1(kk * L);
  const double below = lo + 1.0 / kk;  // share below: (1 - e^{-1}) / (1 - e^{-kL})
  const double share = -std::expm1(-1.0) / -std::expm1(-kk * L);
  const int batches = 20, frames = 400;
  std::vector<double> mz, sb, v_low, v_high;
  for (int b = 0; b < batches; ++b) {
    double sz = 0.0, nb = 0.0, sl = 0.0, nl = 0.0, sh = 0.0, nh = 0.0;
    for (int f = 0; f < frames; ++f) {
      k.run({UINT64_MAX, 5.0, UINT64_MAX});
      const sim::Frame fr = k.frame();
      for (int i = 0; i < gas.n; ++i) {
        const double z = fr.positions[i].z(), v2 = fr.velocities[i].z() * fr.velocities[i].z();
        sz += z;
        nb += z < below;
        (z < lo + std::log(2.0) / kk ? sl : sh) += v2;
        (z < lo + std::log(2.0) / kk ? nl : nh) += 1.0;
      }
    }
    mz.push_back(sz / (frames * gas.n));
    sb.push_back(nb / (frames * gas.n));
    v_low.push_back(sl / nl);
    v_high.push_back(sh / nh);
  }
  auto check = [&](const std::vector<double>& x, double expected, const char* what) {
    const double m = std::accumulate(x.begin(), x.end(), 0.0) / x.size();
    double var = 0.0;
    for (double y : x) var += (y - m) * (y - m);
    const double err = std::sqrt(var / (x.size() - 1) / x.size());
    EXPECT_NEAR(m, expected, 4.0 * err) << what << ": " << m << " +- " << err;
    EXPECT_LT(err, 0.02 * std::abs(expected)) << what << ": the test resolves it";
  };
  check(mz, mean_z, "mean height");
  check(sb, share, "share below one scale height");
  check(v_low, temperature, "<v_z^2> in the lower half of the gas");
  check(v_high, temperature, "<v_z^2> in the upper half of the gas");
}

// The contact of a falling ball with one at rest, a quartic in time, on hand-built cases: a drop
// straight down (u = sqrt(2 (h - 1) / |g|)), an oblique one, a ball thrown up beside the other
// that comes down on it, one that flies over it, and no acceleration at all (the line's time).
TEST(Gravity, AFallingBallMeetsOneAtRestWhereTheQuarticSays) {
  const Vec3 down(0.0, 0.0, -2.0);  // relative acceleration: g = -2
  EXPECT_NEAR(sim::pair_collision_time_accelerated(Vec3(0, 0, 5), Vec3::Zero(), down), std::sqrt(4.0), 1e-14);
  // Offset 0.6 across: the contact is at a height of 0.8 above the other's centre.
  EXPECT_NEAR(sim::pair_collision_time_accelerated(Vec3(0.6, 0, 3.8), Vec3::Zero(), down), std::sqrt(3.0), 1e-14);
  // Leaving a touch upwards at 3, 0.5 across: it rises by 2.25 and falls back onto the other where
  // it left it, after 3.
  const double z = std::sqrt(0.75);
  EXPECT_NEAR(sim::pair_collision_time_accelerated(Vec3(0.5, 0, z + 1e-9), Vec3(0, 0, 3), down), 3.0, 1e-7);
  // Flying across fast enough to clear it: 2 across in the time it falls from 1.5 to 1.
  EXPECT_EQ(sim::pair_collision_time_accelerated(Vec3(-3, 0, 1.5), Vec3(6, 0, 0), down), sim::kInf);
  // Without acceleration: the straight line's time, exactly.
  const Vec3 dr(2.0, 0.3, -0.1), dv(-1.0, 0.05, 0.2);
  EXPECT_EQ(sim::pair_collision_time_accelerated(dr, dv, Vec3::Zero()), sim::pair_collision_time(dr, dv));
  // Overlapping at rounding level and leaving too slowly to open the gap before the fall closes
  // it: the contact is where the gap starts closing, at its top (u = 1e-9 / 2), not never.
  EXPECT_NEAR(sim::pair_collision_time_accelerated(Vec3(0, 0, 1.0 - 1e-12), Vec3(0, 0, 1e-9), down), 5e-10, 1e-13);
  // Beyond u_max: not reported.
  EXPECT_EQ(sim::pair_collision_time_accelerated(Vec3(0, 0, 5), Vec3::Zero(), down, 1.9), sim::kInf);
}

// Random pairs against a brute-force search of |dr(u)|^2 - 1, sampled finely and bisected.
TEST(Gravity, TheQuarticsContactIsTheFirstRootOfTheGapForRandomPairs) {
  sim::Rng rng(23);
  int met = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec3 dr(4.0 * (rng.uniform() - 0.5), 4.0 * (rng.uniform() - 0.5), 4.0 * (rng.uniform() - 0.5));
    if (dr.norm() < 1.05) continue;
    const Vec3 dv(2.0 * (rng.uniform() - 0.5), 2.0 * (rng.uniform() - 0.5), 4.0 * (rng.uniform() - 0.5));
    const Vec3 da(0.0, 0.0, (trial % 2 ? -1.0 : 1.0) * (0.1 + 3.0 * rng.uniform()));
    const double u_max = 6.0;
    auto gap = [&](double u) { return (dr + u * (dv + 0.5 * u * da)).squaredNorm() - 1.0; };
    double ref = sim::kInf;
    const double step = 1e-4;
    for (double u = 0.0; u < u_max; u += step) {
      if (gap(u + step) > 0.0) continue;
      double a = u, b = u + step;
      for (int it = 0; it < 80; ++it) (gap(0.5 * (a + b)) > 0.0 ? a : b) = 0.5 * (a + b);
      ref = b;
      break;
    }
    const double got = sim::pair_collision_time_accelerated(dr, dv, da, u_max);
    if (ref == sim::kInf) {
      EXPECT_EQ(got, sim::kInf) << "trial " << trial;
    } else {
      ++met;
      EXPECT_NEAR(got, ref, 1e-9) << "trial " << trial;
    }
  }
  EXPECT_GT(met, 150);
}

// An inelastic ball (e_wall = 0.8) dropped from h on a fixed floor under g: its bounces sum to
// t* = sqrt(2h/|g|) (1 + e)/(1 - e); it comes to rest at its last bounce, when it would leave
// slower than wall_rest_speed, at most 2 wall_rest_speed / (|g| (1 - e)) before t* (the bounces
// the guard cuts off). Then it stays exactly on the floor, not falling, with no more events.
TEST(Gravity, AnInelasticBallDroppedOnAFixedFloorComesToRestWhereItsBouncesSum) {
  const double g = -1.0, h = 10.0, e = 0.8, lo = 0.5;
  sim::Kernel k = one_ball(g, Vec3(7.0, 7.0, lo + h), Vec3::Zero(), sim::Law::Static, e);
  std::vector<double> times;
  k.observe_walls([&](int, sim::Side, double t, const Vec3&) { times.push_back(t); });
  const double t_star = std::sqrt(2.0 * h / -g) * (1.0 + e) / (1.0 - e);
  k.run({UINT64_MAX, 2.0 * t_star, UINT64_MAX});
  ASSERT_EQ(k.counters().rests, 1u);
  const double v_rest = sim::GasParams{}.wall_rest_speed;
  // Impact j (from 0) would leave at e^(j+1) v0; the guard holds the ball at the first impact
  // that would leave below v_rest: impacts 0 .. K - 1, K the least with e^K v0 < v_rest.
  const double v0 = std::sqrt(2.0 * -g * h);
  const size_t impacts = static_cast<size_t>(std::ceil(std::log(v_rest / v0) / std::log(e)));
  EXPECT_EQ(times.size(), impacts);
  const double cut = t_star - times.back();
  EXPECT_GE(cut, -1e-9);
  EXPECT_LE(cut, 2.0 * v_rest / (-g * (1.0 - e)) + 1e-9);
  // At rest: exactly on the floor, and so it stays, without an event, for as long as asked.
  const uint64_t events = k.events();
  k.run({UINT64_MAX, 1e4, UINT64_MAX});
  EXPECT_EQ(k.events(), events);
  EXPECT_EQ(k.frame().positions[0].z(), lo);
  EXPECT_EQ(k.frame().velocities[0].z(), 0.0);
  EXPECT_NEAR(k.frame().positions[0].x(), 7.0, 1e-12);
}

// A ball dropped onto one at rest on the floor, 0.6 across: they meet when its parabola brings
// their centres 1 apart (0.8 above), and everything elastic, the kinetic plus potential energy
// is what it was, through the collision and the bounce of the one below, pushed into the floor.
TEST(Gravity, ABallDroppedOnOneAtRestMeetsItOnTimeAndKeepsTheEnergy) {
  const double g = -1.0, lo = 0.5, z_top = 6.0;
  sim::Kernel k = fixed_walls_gas(2, 1.0, g);
  k.place(std::vector<Vec3>{Vec3(10.0, 10.0, lo), Vec3(10.6, 10.0, z_top)},
          std::vector<Vec3>{Vec3::Zero(), Vec3::Zero()});
  const double e0 = k.kinetic_energy() + k.potential_energy();
  std::vector<double> hits;
  k.observe_collisions([&](const sim::CollisionRecord&) { hits.push_back(k.time()); });
  k.run({1, sim::kInf, UINT64_MAX});
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_EQ(k.counters().rests, 1u);  // the lower one, placed on the floor, came to rest at once
  EXPECT_NEAR(hits[0], std::sqrt(2.0 * (z_top - (lo + 0.8)) / -g), 1e-12);
  EXPECT_NEAR(k.kinetic_energy() + k.potential_energy(), e0, 1e-12);
  k.run({UINT64_MAX, 20.0, UINT64_MAX});
  EXPECT_NEAR(k.kinetic_energy() + k.potential_energy(), e0, 1e-11);
  EXPECT_GT(k.wall_events(), 1u);
}

// A ball set down on one at rest on the floor, inelastic: without the guard they would meet
// again at once, forever (a Zeno stall). With it they leave each other at wall_rest_speed: the
// top ball hops on the other, never higher than the guard's speed lifts it (v^2 / 2|g|), and the
// run goes on.
TEST(Gravity, ABallAtRestOnAnotherHopsOnItAtTheGuardsSpeed) {
  const double g = -1.0, lo = 0.5;
  sim::Kernel k = fixed_walls_gas(2, 0.5, g, 0.5);
  k.place(std::vector<Vec3>{Vec3(10.0, 10.0, lo), Vec3(10.0, 10.0, lo + 1.0 + 1e-9)},
          std::vector<Vec3>{Vec3::Zero(), Vec3::Zero()});
  double highest = 0.0, lowest = sim::kInf;
  for (int step = 0; step < 200; ++step) {
    k.run({UINT64_MAX, 0.05, UINT64_MAX});
    const sim::Frame f = k.frame();
    highest = std::max(highest, f.positions[1].z() - f.positions[0].z());
    lowest = std::min(lowest, f.positions[1].z() - f.positions[0].z());
  }
  const double v = sim::GasParams{}.wall_rest_speed;
  EXPECT_GT(k.counters().pair_guard, 100u);
  EXPECT_GE(lowest, 1.0 - 1e-9);
  EXPECT_LE(highest, 1.0 + 1e-9 + v * v / -g);
  EXPECT_EQ(k.frame().positions[0].z(), lo);  // the lower one back at rest on the floor
}

}  // namespace
