// The kernel at the edges of its parameter space: it finishes, keeps every ball inside, and keeps
// its precision. Each test is bounded by CTest's TIMEOUT, none by a timing assertion.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/drive.h"
#include "sim/initial_state.h"
#include "sim/kernel.h"
#include "sim/stats.h"

namespace {

using sim::Vec3;

sim::Kernel make(const sim::DriveParams& drive, int n, double e, uint64_t seed = 1) {
  sim::GasParams gas;
  gas.n = n;
  gas.e = e;
  gas.seed = seed;
  return sim::Kernel(gas, sim::make_wall_law(drive, gas.box.z()));
}

// A ball at rest on the lower wall while the bi-parabola accelerates it upwards: without the
// resting-contact guard it would meet the wall again at once, forever.
TEST(Extremes, BallAtRestOnAnAcceleratingWallRidesIt) {
  sim::DriveParams d;
  d.law = sim::Law::Biparabolic;
  sim::Kernel k = make(d, 1, 1.0);
  const double s = k.law().offset(0.0);  // phase 0: perigee, speed 0, accelerating up
  const std::vector<Vec3> r{Vec3(10, 10, s + 0.5)}, v{Vec3(0, 0, 0)};
  k.place(r, v);
  k.run({UINT64_MAX, 10 * d.period});
  EXPECT_TRUE(k.all_inside(1e-9));
  EXPECT_GT(k.counters().wall_guard, 0u);
  EXPECT_LT(k.wall_events(), 200000u);  // hops of 1e-3, not an endless cascade
}

// e_wall < 1 on an accelerating wall: bounces shrink geometrically (collapse onto the wall, as on
// a vibrating table); the guard turns the collapse into riding, released when the wall slows.
TEST(Extremes, CollapseOntoAnInelasticSineWallFinishes) {
  sim::DriveParams d;
  d.law = sim::Law::Sine;
  d.e_wall = 0.5;
  sim::Kernel k = make(d, 1, 1.0);
  // At rest just above the wall at perigee, where the wall starts accelerating up into it.
  const std::vector<Vec3> r{Vec3(10, 10, k.law().offset(0.0) + 0.5 + 1e-3)}, v{Vec3(0, 0, 0)};
  k.place(r, v);
  uint64_t early_hits = 0;
  k.observe_walls([&](int, sim::Side, double t, const Vec3&) { early_hits += t < 0.25 * d.period; });
  k.run({UINT64_MAX, 25 * d.period});
  EXPECT_TRUE(k.all_inside(1e-9));
  EXPECT_GT(early_hits, 10u);  // the bounces pile up while the wall accelerates...
  EXPECT_GT(k.counters().wall_guard, 0u);  // ...until the guard makes the ball ride
  EXPECT_NEAR(k.time(), 100.0, 1e-9);
}

// Resting on a wall that moves at the ball's speed, or grazing a side wall: no event at all.
TEST(Extremes, RestingAndGrazingContactsMakeNoZeroTimeEvents) {
  sim::DriveParams d;  // symmetric saw-tooth: +1 for half a period
  sim::Kernel k = make(d, 2, 1.0);
  const double s = k.law().offset(0.0);
  const std::vector<Vec3> r{Vec3(10, 10, s + 0.5), Vec3(0.5, 5, 30)};
  const std::vector<Vec3> v{Vec3(0, 0, k.law().speed(0.0)), Vec3(0, 0.1, 0)};
  k.place(r, v);
  k.run({UINT64_MAX, 0.49 * d.period});
  EXPECT_EQ(k.wall_events(), 0u);
  EXPECT_TRUE(k.all_inside(1e-12));
}

// A wall speed a millionth of the gas speed, and a clock that starts at t = 1e9 (a whole number
// of periods): the same trajectory as from t = 0, bit for bit, shifted by 1e9.
TEST(Extremes, TinyAmplitudeAndLateClockKeepPrecision) {
  sim::DriveParams d;
  d.amplitude = 1e-6;  // V_e = 4b/T = 1e-6
  auto frames = [&](double t_start, std::vector<double>* times) {
    sim::GasParams gas;
    gas.n = 500;
    gas.e = 0.9;
    gas.t_start = t_start;
    sim::Kernel k(gas, sim::make_wall_law(d, gas.box.z()));
    std::vector<double> out;
    k.subscribe(sim::SamplingRule::collisions(5000), [&](const sim::Frame& f) {
      times->push_back(f.time);
      for (const auto& p : f.positions) out.insert(out.end(), p.data(), p.data() + 3);
    });
    k.run({50000});
    EXPECT_TRUE(k.all_inside(1e-9));
    EXPECT_GE(k.min_pair_distance(), 1.0 - 1e-9);
    return out;
  };
  std::vector<double> t0, t1;
  const auto a = frames(0.0, &t0), b = frames(1e9, &t1);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a, b);
  for (size_t i = 0; i < t0.size(); ++i) EXPECT_NEAR(t1[i] - t0[i], 1e9, 1e-6);
}

// e = 1 with a driven wall and a cold start: the energy grows with no steady state, and the
// steady verdict says so: its convergence number, over the 4 windows, is far above any threshold
// (it was above 3 with the number of the last two windows only, and a drift shows more over all
// four), and the run is not called steady.
TEST(Extremes, ElasticDrivenGasHasNoSteadyState) {
  sim::DriveParams d;
  sim::GasParams gas;
  gas.n = 300;
  gas.e = 1.0;
  gas.t_init = 0.01;
  sim::Kernel k(gas, sim::make_wall_law(d, gas.box.z()));
  sim::StatsConfig c;
  c.pdf_z = {};
  sim::StatsAccumulator acc(c);
  k.subscribe(sim::SamplingRule::time(0.5), [&](const sim::Frame& f) { acc.add(f); });
  const double e0 = k.kinetic_energy();
  k.run({200000});
  EXPECT_GT(k.kinetic_energy(), 10 * e0);
  const sim::StatsResult r = acc.result();
  EXPECT_GT(r.convergence, 3.0);
  EXPECT_FALSE(r.verdict.steady) << sim::describe(r.verdict, r.criteria);
  // The Tz of the centre bin rises from window to window.
  const auto& tz = r.profiles.at("Tz");
  EXPECT_GT(tz.at(3, 29), tz.at(0, 29));
}

// The densest start: the largest N the placement fits is refused no jammed box: it starts with
// every pair at least 1.001 apart and runs; one more ball is refused.
TEST(Extremes, DensestPackingStartsAndOneMoreIsRefused) {
  const sim::Vec3 box(20, 20, 60);
  const int cap = sim::max_balls(box);
  EXPECT_EQ(cap, 21299);  // 19 x 19 x 59 sites of spacing 1.001
  sim::DriveParams d;
  d.law = sim::Law::Static;
  sim::Kernel k = make(d, cap, 1.0);
  EXPECT_GE(k.min_pair_distance(), 1.001 - 1e-9);
  k.run({20000});
  EXPECT_GE(k.min_pair_distance(), 1.0 - 1e-9);
  EXPECT_TRUE(k.all_inside(1e-9));
  EXPECT_THROW(make(d, cap + 1, 1.0), std::invalid_argument);
}

}  // namespace

namespace {

// The paper's part 1: one ball, e_wall = 0.9, large amplitude. The ball locks onto the drive:
// its speed settles (within 1% over the last 100 wall hits) and the time between hits on the
// same wall to a whole number of periods.
TEST(Extremes, SingleBallLocksOntoTheDrive) {
  for (const char* law : {"sine", "biparabolic"}) {
    sim::DriveParams d;
    d.law = sim::law_from_name(law);
    d.amplitude = 5.0;
    d.e_wall = 0.9;
    sim::Kernel k = make(d, 1, 1.0, 3);
    std::vector<double> speed, lower;
    k.observe_walls([&](int, sim::Side s, double t, const Vec3& v) {
      speed.push_back(std::abs(v.z()));
      if (s == sim::Side::Lower) lower.push_back(t);
    });
    k.run({UINT64_MAX, 1000 * d.period});
    ASSERT_GT(speed.size(), 200u) << law;
    double lo = 1e300, hi = 0;
    for (size_t i = speed.size() - 100; i < speed.size(); ++i) lo = std::min(lo, speed[i]), hi = std::max(hi, speed[i]);
    EXPECT_LT((hi - lo) / lo, 0.01) << law;
    for (size_t i = lower.size() - 20; i < lower.size(); ++i) {
      const double periods = (lower[i] - lower[i - 1]) / d.period;
      EXPECT_NEAR(periods, std::round(periods), 1e-3) << law;
      EXPECT_GE(std::round(periods), 1.0) << law;
    }
  }
}

}  // namespace
