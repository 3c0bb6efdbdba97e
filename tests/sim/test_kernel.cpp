// Conservation laws and invariants of the kernel, and reproducibility under a fixed seed.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include "sim/drive.h"
#include "sim/kernel.h"
#include "sim/static_wall.h"

namespace {

sim::Kernel make(const std::string& law, int n, double e, uint64_t seed) {
  sim::GasParams gas;
  gas.n = n;
  gas.e = e;
  gas.seed = seed;
  sim::DriveParams drive;
  drive.law = sim::law_from_name(law);
  return sim::Kernel(gas, sim::make_wall_law(drive, gas.box.z()));
}

// A wall search that misses the upper wall (as the search envelope once did at a graze): the
// always-on check stops the run at the ball's first frame outside, naming the ball.
// The kernel's own check of a gas, at the ends of each range: e in (0, 1], each beta in [-1, 1],
// inertia_q in (0, 1], at least one ball. (The scene reader refuses the same first; this is what
// a program using sim/ directly meets.)
TEST(Kernel, RefusesAGasJustPastTheEndsOfEachRangeAndTakesItsEnds) {
  auto gas_with = [](auto change) {
    sim::GasParams gas;
    gas.n = 20;
    change(gas);
    sim::DriveParams drive;
    drive.law = sim::law_from_name("sawtooth");
    return std::make_pair(gas, drive);
  };
  auto builds = [](const std::pair<sim::GasParams, sim::DriveParams>& g) {
    try {
      sim::Kernel k(g.first, sim::make_wall_law(g.second, g.first.box.z()));
      return true;
    } catch (const std::invalid_argument&) {
      return false;
    }
  };
  const double above1 = std::nextafter(1.0, 2.0), below_m1 = std::nextafter(-1.0, -2.0);
  EXPECT_FALSE(builds(gas_with([](sim::GasParams& g) { g.e = 0.0; })));
  EXPECT_TRUE(builds(gas_with([](sim::GasParams& g) { g.e = 1e-3; })));
  EXPECT_TRUE(builds(gas_with([](sim::GasParams& g) { g.e = 1.0; })));
  EXPECT_FALSE(builds(gas_with([&](sim::GasParams& g) { g.e = above1; })));
  EXPECT_FALSE(builds(gas_with([](sim::GasParams& g) { g.n = 0; })));
  EXPECT_TRUE(builds(gas_with([](sim::GasParams& g) { g.n = 1; })));
  for (int which = 0; which < 3; ++which) {
    auto beta = [which](sim::GasParams& g) -> double& {
      return which == 0 ? g.rough.beta : which == 1 ? g.rough.beta_wall : g.rough.beta_side;
    };
    EXPECT_TRUE(builds(gas_with([&](sim::GasParams& g) { beta(g) = -1.0; }))) << which;
    EXPECT_TRUE(builds(gas_with([&](sim::GasParams& g) { beta(g) = 1.0; }))) << which;
    EXPECT_FALSE(builds(gas_with([&](sim::GasParams& g) { beta(g) = below_m1; }))) << which;
    EXPECT_FALSE(builds(gas_with([&](sim::GasParams& g) { beta(g) = above1; }))) << which;
  }
  EXPECT_FALSE(builds(gas_with([](sim::GasParams& g) { g.rough.q = 0.0; })));
  EXPECT_TRUE(builds(gas_with([](sim::GasParams& g) { g.rough.q = 1.0; })));
  EXPECT_FALSE(builds(gas_with([&](sim::GasParams& g) { g.rough.q = above1; })));
}

class MissesTheUpperWall final : public sim::FixedWalls {
 public:
  explicit MissesTheUpperWall(sim::WallContact c) : FixedWalls(c, 1.0) {}
  std::string_view name() const override { return "broken"; }
  double search(double z, double vz, double gz, double t, double horizon, sim::Side side) const override {
    return side == sim::Side::Upper ? sim::kInf : FixedWalls::search(z, vz, gz, t, horizon, side);
  }
  void apply(sim::Vec3& v, double, sim::Side, sim::Rng&) const override { v.z() = -v.z(); }
};

TEST(Kernel, ABallThroughAWallStopsTheRunNamingIt) {
  sim::GasParams gas;
  gas.n = 1;
  sim::Kernel k(gas, std::make_unique<MissesTheUpperWall>(sim::WallContact{0.5, gas.box.z() - 0.5}));
  const std::vector<sim::Vec3> r{sim::Vec3(10, 10, 58)}, v{sim::Vec3(0, 0, 1)};
  k.place(r, v);
  k.subscribe(sim::SamplingRule::time(0.5), [](const sim::Frame&) {});
  try {
    k.run({UINT64_MAX, 10.0});
    FAIL() << "the ball left the cell unseen";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("ball 0 is outside the cell"), std::string::npos) << e.what();
  }
  EXPECT_LT(k.time(), 2.5);  // the first frame past 59.5 + 1e-6, at t = 2
}

// e = 1, static elastic walls: energy is a constant of the motion; momentum is conserved in every
// ball-ball collision (the walls change it); no overlap, no ball outside at any snapshot.
TEST(Kernel, ElasticStaticWallsConserveEnergyOverAMillionCollisions) {
  sim::Kernel k = make("static", 4500, 1.0, 11);
  const double e0 = k.kinetic_energy();
  double worst_momentum = 0.0, worst_pair_energy = 0.0;
  k.observe_collisions([&](const sim::CollisionRecord& c) {
    const sim::Vec3 before = c.vi_before + c.vj_before, after = c.vi_after + c.vj_after;
    worst_momentum = std::max(worst_momentum, (after - before).norm() / (1.0 + before.norm()));
    const double eb = c.vi_before.squaredNorm() + c.vj_before.squaredNorm();
    const double ea = c.vi_after.squaredNorm() + c.vj_after.squaredNorm();
    worst_pair_energy = std::max(worst_pair_energy, std::abs(ea - eb) / eb);
  });
  int snapshots = 0;
  double min_distance = sim::kInf;
  bool inside = true;
  k.subscribe(sim::SamplingRule::collisions(450), [&](const sim::Frame&) {
    ++snapshots;
    min_distance = std::min(min_distance, k.min_pair_distance());
    inside = inside && k.all_inside(1e-9);
  });
  k.run({1000000});
  EXPECT_EQ(k.collisions(), 1000000u);
  EXPECT_EQ(snapshots, 1000000 / 450);
  EXPECT_NEAR(k.kinetic_energy(), e0, 1e-10 * e0);
  EXPECT_LT(worst_momentum, 1e-14);
  EXPECT_LT(worst_pair_energy, 1e-13);
  EXPECT_GE(min_distance, 1.0 - 1e-9);
  EXPECT_TRUE(inside);
}

// Inelastic collisions: momentum conserved, energy lost by exactly (1 - e^2)/4 (g.n)^2.
TEST(Kernel, InelasticCollisionsLoseTheEnergyTheFormulaSays) {
  const double e = 0.8;
  sim::Kernel k = make("sawtooth", 1200, e, 3);
  int checked = 0;
  k.observe_collisions([&](const sim::CollisionRecord& c) {
    const double gn = (c.vi_before - c.vj_before).dot(c.normal);
    ASSERT_LT(gn, 0.0);  // approaching along the line of centres
    const double lost = 0.5 * (c.vi_before.squaredNorm() + c.vj_before.squaredNorm() -
                               c.vi_after.squaredNorm() - c.vj_after.squaredNorm());
    EXPECT_NEAR(lost, 0.25 * (1.0 - e * e) * gn * gn, 1e-12 * (1.0 + gn * gn));
    const sim::Vec3 dp = c.vi_after + c.vj_after - c.vi_before - c.vj_before;
    EXPECT_LT(dp.norm(), 1e-13);
    // Normal relative speed after = -e times before.
    EXPECT_NEAR((c.vi_after - c.vj_after).dot(c.normal), -e * gn, 1e-12);
    ++checked;
  });
  k.run({100000});
  EXPECT_EQ(checked, 100000);
}

// A driven dissipative run, the paper's case: no overlap, every ball inside the moving cell.
TEST(Kernel, DrivenRunsKeepEveryBallInsideTheMovingCell) {
  for (const char* law : {"sawtooth", "biparabolic", "sine"}) {
    sim::Kernel k = make(law, 1200, 0.8, 5);
    double min_distance = sim::kInf;
    bool inside = true;
    k.subscribe(sim::SamplingRule::time(0.37), [&](const sim::Frame&) {
      min_distance = std::min(min_distance, k.min_pair_distance());
      inside = inside && k.all_inside(1e-9);
    });
    k.run({120000});
    EXPECT_GE(min_distance, 1.0 - 1e-9) << law;
    EXPECT_TRUE(inside) << law;
    EXPECT_GT(k.wall_events(), 0u) << law;
  }
}

std::vector<double> trajectory(const std::string& law, uint64_t seed) {
  sim::Kernel k = make(law, 300, 0.9, seed);
  std::vector<double> out;
  k.subscribe(sim::SamplingRule::collisions(300), [&](const sim::Frame& f) {
    out.push_back(f.time);
    for (const auto& r : f.positions) out.insert(out.end(), r.data(), r.data() + 3);
    for (const auto& v : f.velocities) out.insert(out.end(), v.data(), v.data() + 3);
  });
  k.run({30000});
  return out;
}

TEST(Kernel, SameSeedGivesIdenticalTrajectoriesAndAnotherSeedDoesNot) {
  for (const char* law : {"sawtooth", "thermal"}) {
    const auto a = trajectory(law, 17), b = trajectory(law, 17), c = trajectory(law, 18);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(a, b) << law;  // bit for bit
    EXPECT_NE(a, c) << law;
  }
}

// Frames at a drive phase come once per period at that phase; time frames every dt.
TEST(Kernel, SamplingRulesFireWhenAsked) {
  sim::Kernel k = make("biparabolic", 200, 0.9, 1);
  std::vector<double> phases, times;
  k.subscribe(sim::SamplingRule::at_phase(0.5), [&](const sim::Frame& f) {
    phases.push_back(f.phase);
    EXPECT_NEAR(f.wall_offset, 1.0, 1e-9);  // apogee: s = +b
  });
  k.subscribe(sim::SamplingRule::time(0.25), [&](const sim::Frame& f) { times.push_back(f.time); });
  k.run({sim::StopRule{UINT64_MAX, 40.0 * 4.0}});
  EXPECT_EQ(phases.size(), 40u);
  for (double p : phases) EXPECT_NEAR(p, 0.5, 1e-12);
  ASSERT_EQ(times.size(), 640u);
  for (size_t i = 0; i < times.size(); ++i) EXPECT_NEAR(times[i], 0.25 * (i + 1), 1e-9);
}

// Long runs shift their clock by whole periods; the absolute time keeps counting.
TEST(Kernel, RebasingKeepsAbsoluteTimeAndPhase) {
  sim::Kernel k = make("sawtooth", 50, 1.0, 2);
  k.run({sim::StopRule{UINT64_MAX, 1000.0}});
  EXPECT_NEAR(k.time(), 1000.0, 1e-9);
  const sim::Frame f = k.frame();  // 1000 = 250 periods of 4: perigee
  EXPECT_NEAR(std::min(f.phase, 1.0 - f.phase), 0.0, 1e-9);
  EXPECT_NEAR(f.wall_offset, -1.0, 1e-9);
}

}  // namespace

namespace {

// The TC model's rule: a collision is elastic when either ball collided less than tc ago. Three
// balls on a line, e = 0.5: A hits B (both fresh: inelastic, B leaves at (1 + e)/2 = 0.75), then
// B, 0.0027 later, hits C, which never collided: elastic (B stops, C takes 0.75), since B is
// within tc = 0.01; a third collision with tc = 0 is inelastic.
TEST(Kernel, TcModelMakesACollisionElasticWhenEitherBallIsFresh) {
  for (const double tc : {0.01, 0.0}) {
    sim::GasParams gas;
    gas.n = 3;
    gas.e = 0.5;
    gas.tc = tc;
    sim::DriveParams drive;
    drive.law = sim::Law::Static;
    sim::Kernel k(gas, sim::make_wall_law(drive, gas.box.z()));
    const std::vector<sim::Vec3> r{sim::Vec3(5, 10, 30), sim::Vec3(6.001, 10, 30), sim::Vec3(7.003, 10, 30)};
    const std::vector<sim::Vec3> v{sim::Vec3(1, 0, 0), sim::Vec3(0, 0, 0), sim::Vec3(0, 0, 0)};
    k.place(r, v);
    std::vector<sim::CollisionRecord> seen;
    k.observe_collisions([&](const sim::CollisionRecord& c) { seen.push_back(c); });
    k.run({2});
    ASSERT_EQ(seen.size(), 2u);
    EXPECT_NEAR(seen[0].vj_after.x(), 0.75, 1e-12);  // A on B: inelastic either way
    const bool bc = (seen[1].i == 1 && seen[1].j == 2) || (seen[1].i == 2 && seen[1].j == 1);
    ASSERT_TRUE(bc);
    const sim::Vec3 c_after = seen[1].i == 2 ? seen[1].vi_after : seen[1].vj_after;
    EXPECT_NEAR(c_after.x(), tc > 0 ? 0.75 : 0.75 * 0.75, 1e-12) << "tc " << tc;
    EXPECT_EQ(k.counters().tc_elastic, tc > 0 ? 1u : 0u);
  }
}

// e = 0.1, dense: without a guard the gas collapses (collisions pile up with time standing still);
// the TC model keeps time going, and no overlap appears. Bounded by CTest's TIMEOUT.
TEST(Kernel, TcModelStopsInelasticCollapse) {
  auto make = [](double tc) {
    sim::GasParams gas;
    gas.n = 4500;
    gas.e = 0.1;
    gas.seed = 7;
    gas.tc = tc;
    sim::DriveParams drive;
    return sim::Kernel(gas, sim::make_wall_law(drive, gas.box.z()));
  };
  // Without the TC model the gas collapses: collisions pile up at one instant, and the
  // watchdog stops the run there (sim/stall.h), naming a colliding pair.
  sim::Kernel collapsing = make(0.0);
  try {
    collapsing.run({1700000});
    ADD_FAILURE() << "no collapse without the TC model";
  } catch (const sim::StallError& e) {
    EXPECT_EQ(e.stall().kind, sim::Stall::Kind::Zeno);
    EXPECT_GT(e.stall().collisions, e.stall().events / 2);
    EXPECT_GE(e.stall().partner, 0);
    EXPECT_LT(e.stall().span, 1e-9);
  }
  EXPECT_EQ(collapsing.counters().tc_elastic, 0u);
  EXPECT_TRUE(collapsing.all_inside(1e-9));
  // With it the clock runs.
  sim::Kernel k = make(1e-6);
  k.run({1500000});
  const double t0 = k.time();
  k.run({200000});
  EXPECT_GT(k.time() - t0, 0.01);
  EXPECT_GT(k.counters().tc_elastic, 0u);
  EXPECT_GE(k.min_pair_distance(), 1.0 - 1e-9);
  EXPECT_TRUE(k.all_inside(1e-9));
}

}  // namespace
