// The steady verdict on simulated gases: one known to drift (still cooling, or still compacting
// after a short warm-up) is never called steady; one known to be steady (elastic, between static
// walls, at equilibrium from the start) is, within a bounded length. Runs as run.until_converged
// does: a snapshot every N/10 collisions, the watch asked after each chunk of the run.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "sim/convergence.h"
#include "sim/drive.h"
#include "sim/kernel.h"
#include "sim/stats.h"

namespace {

struct GasRun {
  sim::Kernel kernel;
  sim::StatsAccumulator stats;
  uint64_t start = 0;  // collisions at the end of the warm-up

  GasRun(const std::string& law, double asymmetry, int n, double e, uint64_t warmup)
      : kernel(gas(n, e), sim::make_wall_law(drive(law, asymmetry), 60.0)), stats(config()) {
    kernel.run({warmup});
    start = kernel.collisions();
    kernel.subscribe(sim::SamplingRule::collisions(std::max(1, n / 10)),
                     [this](const sim::Frame& f) { stats.add(f); });
  }
  static sim::GasParams gas(int n, double e) {
    sim::GasParams g;
    g.n = n;
    g.e = e;
    return g;
  }
  static sim::DriveParams drive(const std::string& law, double asymmetry) {
    sim::DriveParams d;
    d.law = sim::law_from_name(law);
    d.asymmetry = asymmetry;
    return d;
  }
  static sim::StatsConfig config() {
    sim::StatsConfig c;
    c.pdf_z = {};
    return c;
  }
  double per_ball() const { return double(kernel.collisions() - start) / kernel.size(); }
  // Runs in chunks of `chunk` collisions per ball, asking the watch after each, until it says
  // steady or `cap` collisions per ball are done; returns the collisions per ball at the stop.
  double until_steady(double chunk, double cap) {
    sim::ConvergenceWatch watch(stats, stats.config().convergence);
    const auto step = static_cast<uint64_t>(chunk * kernel.size());
    while (per_ball() < cap) {
      kernel.run({step});
      if (watch.steady()) return per_ball();
    }
    return -1.0;
  }
};

TEST(ConvergencePhysics, FreeCoolingIsNeverSteady) {
  // e = 0.9 between static walls: the temperature falls all the run long (Haff's law; past 200
  // collisions per ball the gas clusters and the run slows down).
  GasRun run("static", 0.5, 300, 0.9, 0);
  EXPECT_LT(run.until_steady(5, 200), 0.0);
  const sim::StatsResult r = run.stats.result();
  EXPECT_FALSE(r.verdict.steady);
  // The drift inside each window reads as a long correlation too: few effective samples.
  EXPECT_GT(r.convergence, r.criteria.threshold) << sim::describe(r.verdict, r.criteria);
  EXPECT_LT(r.verdict.whole.effective_samples, r.criteria.min_effective_samples);
  EXPECT_NE(r.verdict.whole.worst.find("T_"), std::string::npos) << r.verdict.whole.worst;
}

TEST(ConvergencePhysics, DenseBiparabolaAfterAShortWarmupIsNotSteady) {
  // The case: BP Nsym, N = 3000, e = 0.7 after 100 N collisions of warm-up was called
  // converged after 10 collisions per ball, while N+ at the centre moved by a quarter over the
  // windows. Not steady there, nor within 100 collisions per ball (the paper's length).
  GasRun run("biparabolic", 0.25, 3000, 0.7, 300000);
  EXPECT_LT(run.until_steady(10, 10), 0.0);
  const sim::SteadyVerdict at10 = run.stats.verdict(run.stats.config().convergence);
  EXPECT_FALSE(at10.steady);
  EXPECT_LT(at10.whole.effective_samples, run.stats.config().convergence.min_effective_samples);
  EXPECT_LT(run.until_steady(10, 100), 0.0);
  EXPECT_FALSE(run.stats.result().verdict.steady);
}

TEST(ConvergencePhysics, ElasticGasBetweenStaticWallsIsSteadyWithinABoundedLength) {
  // At equilibrium from the start (uniform positions, Maxwellian velocities): steady as soon as
  // the data allow, that is once the shortest check (80% of the run) has 50 collisions per ball
  // and 100 effective samples per window, and well before 500 collisions per ball.
  GasRun run("static", 0.5, 300, 1.0, 0);
  const double stop = run.until_steady(5, 500);
  EXPECT_GE(stop, 50 / 0.8);
  EXPECT_LT(stop, 500);
  const sim::StatsResult r = run.stats.result();
  EXPECT_TRUE(r.verdict.steady) << sim::describe(r.verdict, r.criteria);
  EXPECT_LT(r.convergence, 1.5);
}

}  // namespace
