// The kernel's watchdog (sim/stall.h): a run that can no longer make progress stops with a
// StallError saying what happened and where, in bounded time (CTest's TIMEOUT), the state left
// valid at the event where it was seen; real gases never trip it; work-bounded chunks change no
// bit of the trajectory.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "sim/checkpoint.h"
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
// guard, 1e-3 V_e, that is at most 2000 a ride, and the run goes through.
sim::Kernel resting_on_the_wall(double rest, sim::DriveParams& d) {
  d.law = sim::Law::Biparabolic;
  d.e_wall = 0.5;
  sim::Kernel k = make(d, 1, 0.8, 1e-6, rest);
  const std::vector<Vec3> r{Vec3(10, 10, k.law().offset(0.0) + 0.5 + 1e-9)}, v{Vec3(0, 0, 0)};
  k.place(r, v);
  return k;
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

// The watchdog's cap on a ride, on hand-made inputs: kRideMargin (4) times the hops the guard
// implies, ΔW / (2 guard), rounded up, never below 2^18 nor above the int32 counter's largest.
TEST(Watchdog, TheRideCapIsAMarginOverTheHopsTheGuardImplies) {
  const double g = std::ldexp(1.0, -20);  // a power of 2: every value below is exact
  EXPECT_EQ(sim::ride_hops(4.0, g), 2097152.0);         // 4 / 2^-19 = 2^21
  EXPECT_EQ(sim::ride_cap(4.0, g), 8388608u);           // 4 x 2^21 = 2^23, the clamp itself
  EXPECT_EQ(sim::ride_cap(4.0, 5e-6), 1600000u);        // the BP ride: 4e5 hops, 4 x 4e5
  EXPECT_EQ(sim::ride_cap(4.0, 3 * g), 2796203u);       // 4 x 2^21 / 3 = 2796202.67, rounded up
  EXPECT_EQ(sim::ride_cap(4.0, 1e-3), sim::kRideHopsMin);  // the default guard: 8000, the floor
  EXPECT_EQ(sim::kRideHopsMin, 262144u);
  // The clamp: 4 x 4 / (2 guard) reaches 2^23 at guard 2^-20 = 9.54e-7.
  EXPECT_EQ(sim::kRideHopsMax, 8388608u);
  EXPECT_EQ(sim::ride_cap(4.0, 1e-6), 8000000u);
  EXPECT_EQ(sim::ride_cap(4.0, std::ldexp(1.0, -21)), sim::kRideHopsMax);
  EXPECT_EQ(sim::ride_cap(4.0, 9e-7), sim::kRideHopsMax);
  EXPECT_EQ(sim::ride_cap(4.0, 1e-300), sim::kRideHopsMax);
  EXPECT_EQ(sim::ride_cap(4.0, 0.0), sim::kRideHopsMax);  // no guard: no bound on a ride
  EXPECT_EQ(sim::ride_hops(4.0, 0.0), INFINITY);
  // Fixed walls: no ride, the floor.
  EXPECT_EQ(sim::ride_hops(0.0, 1e-3), 0.0);
  EXPECT_EQ(sim::ride_cap(0.0, 0.0), sim::kRideHopsMin);
}

// Each moving law's speed range, max ds/dt - min ds/dt, against its own speed sampled over a
// period, and in closed form: the bi-parabola's 2 x 8b/T, the sine's 2 x 2 pi b/T, the saw-tooth's
// V1 + V2 = 2b/(alpha T) + 2b/((1 - alpha) T); 0 for fixed and thermal walls.
TEST(Watchdog, EachLawsSpeedRangeIsItsOwn) {
  for (const char* law : {"sawtooth", "biparabolic", "sine", "static", "thermal"})
    for (double alpha : {0.5, 0.25, 0.8}) {
      sim::DriveParams d;
      d.law = sim::law_from_name(law), d.asymmetry = alpha, d.amplitude = 1.5, d.period = 3.0;
      const auto w = sim::make_wall_law(d, 60.0);
      double lo = INFINITY, hi = -INFINITY;
      for (int k = 0; k < 100000; ++k) {
        const double v = w->speed(d.period * (k + 0.5) / 100000);
        lo = std::min(lo, v), hi = std::max(hi, v);
      }
      EXPECT_NEAR(w->speed_range(), hi - lo, 2e-4 * (1 + hi - lo)) << law << " " << alpha;
      EXPECT_LE(hi - lo, w->speed_range() * (1 + 1e-12)) << law << " " << alpha;
      const double b = d.amplitude, t = d.period;
      const double closed = d.law == sim::Law::Biparabolic ? 16 * b / t
                            : d.law == sim::Law::Sine      ? 4 * std::numbers::pi * b / t
                            : d.law == sim::Law::Sawtooth  ? 2 * b / (alpha * t) + 2 * b / ((1 - alpha) * t)
                                                           : 0.0;
      EXPECT_NEAR(w->speed_range(), closed, 1e-12 * (1 + closed)) << law << " " << alpha;
      if (d.law != sim::Law::Sawtooth) EXPECT_NEAR(w->speed_range(), 2 * sim::max_wall_speed(d), 1e-12) << law;
    }
}

// A ball resting on the bi-parabola's lower wall at the start of its accelerating stretch (phase
// 3/4, the wall at its lowest speed -2 V_e): it rides the whole range, 4 V_e, to the peak.
sim::Kernel resting_at_the_slowest(double rest, double e_wall, std::unique_ptr<sim::WallLaw> law = nullptr) {
  sim::DriveParams d;
  d.law = sim::Law::Biparabolic;
  d.e_wall = e_wall;
  sim::GasParams gas;
  gas.n = 1;
  gas.e = 0.8;
  gas.wall_rest_speed = rest;
  gas.t_start = 0.75 * d.period;
  sim::Kernel k(gas, law ? std::move(law) : sim::make_wall_law(d, gas.box.z()));
  const double t = k.time();
  EXPECT_DOUBLE_EQ(k.law().speed(t), -2.0);
  const std::vector<Vec3> r{Vec3(10, 10, k.law().offset(t) + 0.5 + 1e-12)}, v{Vec3(0, 0, -2.0)};
  k.place(r, v);
  return k;
}

// The ride (BP, e_wall = 0.05, guard 5e-6 V_e): about 4 V_e / (2 x 5e-6) = 4e5 hops in
// one ride, finite, which the old cap of 2^18 stopped. It runs through; saved in mid-ride, past
// 2^18 hops, it is taken back (the restore checks against the same cap) and goes on bit for bit;
// a ride count at the cap is refused.
TEST(Watchdog, AFiniteRideAtASmallGuardRunsThrough) {
  const double rest = 5e-6;
  sim::Kernel k = resting_at_the_slowest(rest, 0.05);
  k.run({UINT64_MAX, 1.5});  // 3e5 hops of 5e-6 into the ride
  sim::Checkpoint c;
  k.save(c, "k.");
  const int64_t ride = c.ints("k.ride", 1)[0];
  EXPECT_GT(ride, int64_t{sim::kRideHopsMin});  // one ride, past the old cap
  EXPECT_NO_THROW(k.run({UINT64_MAX, 2.5}));  // through the peak and off the wall, at 7 = 3 + T
  const uint64_t hops = k.counters().wall_guard;
  EXPECT_NEAR(hops, sim::ride_hops(4.0, rest), 0.01 * 4e5);  // 4e5: the whole range, one ride
  EXPECT_LT(hops, sim::ride_cap(4.0, rest));
  EXPECT_LE(k.wall_events(), hops + 4);  // no hops the guard did not set, then the flight
  EXPECT_DOUBLE_EQ(k.time(), 7.0);
  // Taken back in mid-ride by a kernel with the same guard, it continues bit for bit.
  sim::Kernel b = resting_at_the_slowest(rest, 0.05);
  ASSERT_NO_THROW(b.restore(c, "k."));
  EXPECT_NO_THROW(b.run({UINT64_MAX, 2.5}));
  EXPECT_EQ(b.counters().wall_guard, hops);
  EXPECT_EQ(b.time(), k.time());
  EXPECT_EQ(b.frame().positions[0], k.frame().positions[0]);
  EXPECT_EQ(b.frame().velocities[0], k.frame().velocities[0]);
  // A ride count at the cap cannot be: refused, either wall; one below it is taken.
  const int64_t cap = sim::ride_cap(4.0, rest);
  for (int64_t bad : {cap, -cap, cap - 1}) {
    sim::Checkpoint forged = c;
    forged.put("k.ride", std::vector<int64_t>{bad});
    sim::Kernel f = resting_at_the_slowest(rest, 0.05);
    if (bad == cap - 1)
      EXPECT_NO_THROW(f.restore(forged, "k."));
    else
      EXPECT_THROW(f.restore(forged, "k."), std::runtime_error) << bad;
  }
}

// A wall law that tells the kernel a smaller speed range than its own: a ride on it goes on past
// what the kernel is told the wall allows, which is how a ride that cannot end looks to the
// watchdog (a real one takes a clock that no longer advances, below).
class Understated final : public sim::WallLaw {
 public:
  Understated(std::unique_ptr<sim::WallLaw> law, double fraction)
      : WallLaw(law->contact()), law_(std::move(law)), fraction_(fraction) {}
  std::string_view name() const override { return law_->name(); }
  double offset(double t) const override { return law_->offset(t); }
  double speed(double t) const override { return law_->speed(t); }
  double phase(double t) const override { return law_->phase(t); }
  double reach() const override { return law_->reach(); }
  double speed_range() const override { return fraction_ * law_->speed_range(); }
  double apogee_phase() const override { return law_->apogee_phase(); }
  double period() const override { return law_->period(); }
  double acceleration_bound() const override { return law_->acceleration_bound(); }
  double search(double z, double vz, double gz, double t, double horizon, sim::Side side) const override {
    return law_->hit_time(z, vz, gz, t, horizon, side);
  }
  void apply(Vec3& v, double t, sim::Side side, sim::Rng& rng) const override { law_->apply(v, t, side, rng); }

 private:
  std::unique_ptr<sim::WallLaw> law_;
  double fraction_;
};

std::unique_ptr<sim::WallLaw> understated(double e_wall, double fraction) {
  sim::DriveParams d;
  d.law = sim::Law::Biparabolic;
  d.e_wall = e_wall;
  return std::make_unique<Understated>(sim::make_wall_law(d, 60.0), fraction);
}

// Told an eighth of the range (0.5 V_e), with a guard of 2^-19 V_e: the cap is 4 x 0.5 / 2^-18 =
// 2^19 hops, past the old 2^18; the ride needs 2^20 of them: it stops at the cap, in mid-ride,
// naming the ball, its wall, the cap and the hops the guard implies.
TEST(Watchdog, ARideThatCannotEndStopsAtTheCap) {
  const double rest = std::ldexp(1.0, -19);
  sim::Kernel k = resting_at_the_slowest(rest, 0.5, understated(0.5, 0.125));
  ASSERT_EQ(k.law().speed_range(), 0.5);
  const sim::Stall s = stall_of(k, {UINT64_MAX, 4.0, uint64_t{1} << 21});
  EXPECT_EQ(s.kind, sim::Stall::Kind::Ride);
  EXPECT_EQ(s.ball, 0);
  EXPECT_EQ(s.wall, 0);
  EXPECT_EQ(s.events, 524288u);  // 2^19: scaled with the guard, with the margin
  EXPECT_EQ(s.events, sim::ride_cap(0.5, rest));
  EXPECT_EQ(s.ride_hops, 131072.0);
  EXPECT_EQ(k.counters().wall_guard, s.events);
  EXPECT_GT(s.time, 3.0);
  EXPECT_LT(s.time, 5.0);  // within the ride, which ends at the peak, t = 5
  EXPECT_NEAR(s.hop, rest, 1e-3 * rest);  // 2 guard / Γ1, the wall's acceleration Γ1 = 4 V_e / τ1 = 2
  EXPECT_TRUE(k.all_inside(1e-9));
  const std::string what = sim::StallError(s).what();
  EXPECT_NE(what.find("lower wall"), std::string::npos) << what;
  EXPECT_NE(what.find("524288 resting-contact hops"), std::string::npos) << what;
  EXPECT_NE(what.find("needs at most 1.31e+05"), std::string::npos) << what;
}

// A guard far below the heights' resolution (1e-9 V_e; hops of 5e-19 D): hops the guard did not
// set (rounding) come between those it did, and neither count nor end the ride. Told a range
// 1e-5 of its own, the cap is the floor, 2^18, and the ride (2e9 hops) stops there, well within
// 2^20 events (a ride that rounding ends would run on for billions).
TEST(Watchdog, ARideOfHopsBelowTheHeightsResolutionIsCountedThroughTheRounding) {
  sim::DriveParams d;
  sim::Kernel k = resting_at_the_slowest(1e-9, 0.5, understated(0.5, 1e-5));
  const sim::Stall s = stall_of(k, {UINT64_MAX, 4.0, uint64_t{1} << 20});
  EXPECT_EQ(s.kind, sim::Stall::Kind::Ride);
  EXPECT_EQ(s.ball, 0);
  EXPECT_EQ(s.wall, 0);
  EXPECT_EQ(s.events, sim::kRideHopsMin);
  EXPECT_LT(s.time, 3.0 + 1e-3);  // early in the ride
  EXPECT_GT(s.hop, 0.0);
  EXPECT_LT(s.hop, 1e-6 * d.period);
  EXPECT_GE(k.counters().wall_guard, sim::kRideHopsMin);
  EXPECT_TRUE(k.all_inside(1e-9));
}

// A guard so small that the hops fall below the clock's resolution (1e-300 V_e): the clock stops
// and the ride truly cannot end. Its cap is the clamp, 2^31 - 1 hops, but the Zeno watchdog stops
// it first, after 2^20 events within a vanishing time, naming the ball and its wall.
TEST(Watchdog, ARideBelowTheClocksResolutionStopsAsAZenoCascade) {
  sim::DriveParams d;
  sim::Kernel k = resting_on_the_wall(1e-300, d);
  const sim::Stall s = stall_of(k, {UINT64_MAX, 400.0});
  EXPECT_EQ(s.kind, sim::Stall::Kind::Zeno);
  EXPECT_EQ(s.ball, 0);
  EXPECT_EQ(s.wall, 0);
  EXPECT_EQ(s.events, sim::kZenoEvents);
  EXPECT_LT(s.span, 1e-6);
  EXPECT_LT(s.time, 1e-3 * d.period);  // early in the first ride
  EXPECT_TRUE(k.all_inside(1e-9));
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

namespace {

// A Zeno stall built by hand: the message counts each kind of event it saw, and a side-wall count
// only where there were side-wall hits.
TEST(Watchdog, AZenoMessageCountsEachKindOfEventAndTheSideWallOnlyWhenHit) {
  sim::Stall s;
  s.kind = sim::Stall::Kind::Zeno;
  s.ball = 7, s.wall = 0, s.time = 12.5, s.span = 1e-9;
  s.events = 1000, s.collisions = 3, s.wall_hits = 600, s.side_hits = 397;
  const std::string cornered = sim::describe(s);
  EXPECT_NE(cornered.find("(3 ball-ball, 600 wall, 397 side wall)"), std::string::npos) << cornered;
  EXPECT_NE(cornered.find("caught in a corner"), std::string::npos) << cornered;
  s.side_hits = 0, s.wall_hits = 997;
  const std::string lower = sim::describe(s);
  EXPECT_NE(lower.find("(3 ball-ball, 997 wall)"), std::string::npos) << lower;
  EXPECT_EQ(lower.find("side wall"), std::string::npos) << lower;
  EXPECT_NE(lower.find("ball 7 at the lower wall"), std::string::npos) << lower;
}

// A ride stall built by hand: its message gives the hops, the cap's reason, and the last hop in
// time and in periods of the drive (6e-6 / 4 = 1.5e-6), at 3 digits.
TEST(Watchdog, ARideMessageGivesTheLastHopInTimeAndInPeriods) {
  sim::Stall s;
  s.kind = sim::Stall::Kind::Ride;
  s.ball = 1818, s.wall = 1, s.time = 2.78, s.period = 4.0, s.hop = 6e-6, s.ride_hops = 4.0e5;
  s.events = 262144;
  const std::string d = sim::describe(s);
  EXPECT_NE(d.find("ball 1818 on the upper wall made 262144 resting-contact hops in a row"), std::string::npos) << d;
  EXPECT_NE(d.find("needs at most 4e+05), the last 6e-06 long (1.5e-06 periods)"), std::string::npos) << d;
  s.period = 0.5;
  EXPECT_NE(sim::describe(s).find("(1.2e-05 periods)"), std::string::npos) << sim::describe(s);
}

// A corner: z-wall and side-wall hits each at least a quarter of the other, and more wall hits
// than ball-ball collisions; exactly at each bound and one past it.
TEST(Watchdog, ACornerIsEachWallAtLeastAQuarterOfTheOtherAndMoreWallsThanCollisions) {
  auto cornered = [](uint64_t wall, uint64_t side, uint64_t collisions) {
    sim::Stall s;
    s.kind = sim::Stall::Kind::Zeno;
    s.wall_hits = wall, s.side_hits = side, s.collisions = collisions;
    return s.cornered();
  };
  EXPECT_TRUE(cornered(100, 25, 0));
  EXPECT_FALSE(cornered(100, 24, 0));
  EXPECT_TRUE(cornered(25, 100, 0));
  EXPECT_FALSE(cornered(24, 100, 0));
  EXPECT_TRUE(cornered(60, 40, 59));
  EXPECT_FALSE(cornered(60, 40, 60));
  EXPECT_FALSE(cornered(0, 0, 0));
}

}  // namespace
