// The kernel's watchdog (sim/stall.h): a run that can no longer make progress stops with a
// StallError saying what happened and where, in bounded time (CTest's TIMEOUT), the state left
// valid at the event where it was seen; real gases never trip it; work-bounded chunks change no
// bit of the trajectory.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "sim/drive.h"
#include "sim/kernel.h"

namespace {

using sim::Vec3;

sim::Kernel make(const sim::DriveParams& drive, int n, double e, double tc = 1e-6, double rest = 1e-3) {
  sim::GasParams gas;
  gas.n = n;
  gas.e = e;
  gas.tc = tc;
  gas.wall_rest_speed = rest;
  return sim::Kernel(gas, sim::make_wall_law(drive, gas.box.z()));
}

sim::Stall stall_of(sim::Kernel& k, const sim::StopRule& stop) {
  try {
    k.run(stop);
  } catch (const sim::StallError& e) {
    return e.stall();
  }
  ADD_FAILURE() << "the run ended without a stall";
  return {};
}

// A ball losing speed on every hit of an accelerating sine wall, without the resting-contact
// guard: ever shorter bounces that converge in time (the scenes/sine.toml reproducer).
TEST(Watchdog, ZenoCascadeOnAWallStopsWithTheBallAndTheWall) {
  sim::DriveParams d;
  d.law = sim::Law::Sine;
  d.e_wall = 0.3;
  sim::Kernel k = make(d, 1, 0.8, 1e-6, 0.0);
  const std::vector<Vec3> r{Vec3(10, 10, k.law().offset(0.0) + 0.5 + 1e-3)}, v{Vec3(0, 0, 0)};
  k.place(r, v);
  const sim::Stall s = stall_of(k, {UINT64_MAX, 400.0});
  EXPECT_EQ(s.kind, sim::Stall::Kind::Zeno);
  EXPECT_EQ(s.ball, 0);
  EXPECT_EQ(s.wall, 0);  // the lower wall
  EXPECT_GE(s.events, sim::kZenoEvents);
  EXPECT_GT(s.wall_hits, s.events / 4);
  EXPECT_EQ(s.collisions, 0u);
  EXPECT_LT(s.time, 4.0);  // within the first period, not at the end of the run
  EXPECT_TRUE(k.all_inside(1e-9));  // stopped between two events, the state valid
  EXPECT_NE(std::string(sim::StallError(s).what()).find("lower wall"), std::string::npos);
}

// Two rough balls in the saw-tooth cell with rough z and side walls (beta = 1): one gets caught in
// a corner, each bounce off the side wall turned into the z wall and back, ever faster. The
// watchdog says so (its z- and side-wall hits), so that the run's message can name
// gas.beta_side; with smooth side walls the same gas runs through twice as long.
TEST(Watchdog, ARoughBallCaughtInACornerStopsAndSaysSo) {
  sim::GasParams gas;
  gas.n = 2;
  gas.e = 0.8;
  gas.seed = 1;
  gas.rough.beta_wall = 1.0;
  gas.rough.beta_side = 1.0;
  sim::DriveParams d;  // ST Sym
  sim::Kernel k(gas, sim::make_wall_law(d, gas.box.z()));
  const sim::Stall s = stall_of(k, {22000});
  EXPECT_EQ(s.kind, sim::Stall::Kind::Zeno);
  EXPECT_TRUE(s.cornered());
  EXPECT_GT(s.side_hits, s.events / 4);
  EXPECT_GT(s.wall_hits, s.events / 4);
  EXPECT_NE(std::string(sim::StallError(s).what()).find("corner"), std::string::npos);
  gas.rough.beta_side = -1.0;
  sim::Kernel smooth_sides(gas, sim::make_wall_law(d, gas.box.z()));
  EXPECT_NO_THROW(smooth_sides.run({UINT64_MAX, 2 * s.time}));  // past where the rough one stalled
  EXPECT_GE(smooth_sides.time(), 2 * s.time);
}

// A ball at rest on a bi-parabolic wall at perigee, accelerating into it: the guard keeps it
// hopping, about (change of the wall's speed) / (2 guard speed) hops a ride. With the default
// guard, 1e-3 V_e, that is at most 2000 a ride, and the run goes through; with a guard of 1e-9 V_e,
// 2e9 a ride, more than a run can make: it stops with a ride, naming the ball and its wall.
sim::Kernel resting_on_the_wall(double rest, sim::DriveParams& d) {
  d.law = sim::Law::Biparabolic;
  d.e_wall = 0.5;
  sim::Kernel k = make(d, 1, 0.8, 1e-6, rest);
  const std::vector<Vec3> r{Vec3(10, 10, k.law().offset(0.0) + 0.5 + 1e-9)}, v{Vec3(0, 0, 0)};
  k.place(r, v);
  return k;
}

TEST(Watchdog, ARideTooFineForTheDriveStopsWithTheBallAndTheWall) {
  sim::DriveParams d;
  sim::Kernel k = resting_on_the_wall(1e-9 * d.v_scale(), d);
  const sim::Stall s = stall_of(k, {UINT64_MAX, 400.0});
  EXPECT_EQ(s.kind, sim::Stall::Kind::Ride);
  EXPECT_EQ(s.ball, 0);
  EXPECT_EQ(s.wall, 0);
  EXPECT_EQ(s.events, sim::kRideHops);
  EXPECT_LT(s.time, d.period);  // within the first ride
  EXPECT_GT(s.hop, 0.0);
  EXPECT_LT(s.hop, 1e-6 * d.period);
  EXPECT_GE(k.counters().wall_guard, sim::kRideHops);
  EXPECT_TRUE(k.all_inside(1e-9));
  EXPECT_NE(std::string(sim::StallError(s).what()).find("lower wall"), std::string::npos);
}

TEST(Watchdog, TheDefaultGuardRidesThrough) {
  sim::DriveParams d;
  sim::Kernel k = resting_on_the_wall(1e-3 * d.v_scale(), d);
  EXPECT_NO_THROW(k.run({UINT64_MAX, 100 * d.period}));
  EXPECT_DOUBLE_EQ(k.time(), 100 * d.period);
  // It rode from rest at perigee to the peak wall speed 2 V_e, (2 V_e) / (2 guard speed) = 1000
  // hops, far below the watchdog's count, and was thrown off.
  EXPECT_GE(k.counters().wall_guard, 900u);
}

// Three balls on a line with e far below 7 - 4 sqrt(3) and no TC model: inelastic collapse,
// infinitely many collisions in a finite time in exact arithmetic. In doubles the relative
// speeds shrink by e per collision until they vanish within rounding, a few dozen collisions
// at one instant: the kernel comes out of it (no stall, no overlap) and runs to its end.
TEST(Watchdog, InelasticCollapseOfThreeBallsEndsWithinRounding) {
  sim::DriveParams d;
  d.law = sim::Law::Static;
  sim::Kernel k = make(d, 3, 0.02, 0.0);
  const std::vector<Vec3> r{Vec3(5, 10, 30), Vec3(6.2, 10, 30), Vec3(7.3, 10, 30)};
  const std::vector<Vec3> v{Vec3(1, 0, 0), Vec3(0, 0, 0), Vec3(-0.1, 0, 0)};
  k.place(r, v);
  uint64_t at_once = 0;
  double last = -1;
  k.observe_collisions([&](const sim::CollisionRecord&) {
    at_once += k.time() == last;
    last = k.time();
  });
  EXPECT_EQ(k.run({UINT64_MAX, 100.0}), sim::RunEnd::Time);
  EXPECT_GT(at_once, 10u);  // the collapse happened: collisions at one instant
  EXPECT_LT(at_once, sim::kZenoEvents);
  EXPECT_GE(k.min_pair_distance(), 1.0 - 1e-9);
}

// Two balls on lines that never meet: a collision goal cannot be reached, a time goal can.
TEST(Watchdog, NoCollisionsStopsACollisionGoalButNotATimeGoal) {
  sim::DriveParams d;
  d.law = sim::Law::Static;
  const std::vector<Vec3> r{Vec3(5, 5, 30), Vec3(15, 15, 30)};
  const std::vector<Vec3> v{Vec3(0, 0, 1), Vec3(0, 0, -1)};
  sim::Kernel a = make(d, 2, 0.8);
  a.place(r, v);
  const sim::Stall s = stall_of(a, {1000});
  EXPECT_EQ(s.kind, sim::Stall::Kind::NoCollisions);
  EXPECT_GE(s.events, sim::kNoCollisionEvents);
  EXPECT_EQ(s.total_collisions, 0u);
  sim::Kernel b = make(d, 2, 0.8);
  b.place(r, v);
  EXPECT_EQ(b.run({1000, 1e5}), sim::RunEnd::Time);  // a time limit: it ends there
  EXPECT_EQ(b.collisions(), 0u);
  // Balls at rest: no event will ever come.
  sim::Kernel c = make(d, 2, 0.8);
  c.place(r, std::vector<Vec3>{Vec3::Zero(), Vec3::Zero()});
  EXPECT_EQ(stall_of(c, {10}).kind, sim::Stall::Kind::NoCollisions);
}

// A dense, strongly inelastic driven gas (with the TC model and the guard, as shipped) does not
// trip the watchdog: its events are never that close for that long.
TEST(Watchdog, DenseInelasticDrivenGasRunsThrough) {
  sim::DriveParams d;
  d.law = sim::Law::Biparabolic;
  sim::Kernel k = make(d, 8000, 0.3);
  EXPECT_NO_THROW(k.run({400000}));
  EXPECT_EQ(k.collisions(), 400000u);
}

// Work bounds a call: events count one each, frames 1 + N/4; a run cut into work-bounded calls
// is the same run, bit for bit.
TEST(Watchdog, WorkBoundedCallsCountEventsAndChangeNoBit) {
  sim::DriveParams d;  // saw-tooth
  sim::Kernel whole = make(d, 400, 0.8);
  sim::Kernel cut = make(d, 400, 0.8);
  uint64_t frames_whole = 0, frames_cut = 0;
  whole.subscribe(sim::SamplingRule::time(0.37), [&](const sim::Frame&) { ++frames_whole; });
  cut.subscribe(sim::SamplingRule::time(0.37), [&](const sim::Frame&) { ++frames_cut; });
  // Frames every 1e-5 of time: a call of 10000 work units is mostly frames, each 1 + 400/4.
  {
    sim::Kernel busy = make(d, 400, 0.8);
    uint64_t frames = 0;
    busy.subscribe(sim::SamplingRule::time(1e-5), [&](const sim::Frame&) { ++frames; });
    EXPECT_EQ(busy.run({UINT64_MAX, sim::kInf, 10000}), sim::RunEnd::Work);
    const uint64_t work = busy.events() + frames * (1 + 400 / 4);
    EXPECT_GT(frames, 10u);
    EXPECT_GE(work, 10000u);
    EXPECT_LT(work, 10000u + 1 + 400 / 4);
  }
  whole.run({50000});
  while (cut.collisions() < 50000) cut.run({50000 - cut.collisions(), sim::kInf, 777});
  EXPECT_EQ(frames_whole, frames_cut);
  const sim::Frame a = whole.frame();
  const std::vector<Vec3> ra(a.positions.begin(), a.positions.end()), va(a.velocities.begin(), a.velocities.end());
  const sim::Frame b = cut.frame();
  ASSERT_EQ(ra.size(), b.positions.size());
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(std::memcmp(ra.data(), b.positions.data(), ra.size() * sizeof(Vec3)), 0);
  EXPECT_EQ(std::memcmp(va.data(), b.velocities.data(), va.size() * sizeof(Vec3)), 0);
}

}  // namespace
