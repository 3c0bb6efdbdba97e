// The wall searches of every moving law against the one thing geometry guarantees: a ball whose
// line crosses the whole band the wall's contact plane sweeps, towards the wall, is met by the wall
// before it leaves the band. A search that returns "never" for such a ball lets it through the
// wall (the soak's scene 247 of seed 1: a ball 1800 diameters above a 21-high cell).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "sim/biparabolic.h"
#include "sim/drive.h"
#include "sim/piecewise_law.h"
#include "sim/rng.h"
#include "sim/sawtooth.h"
#include "sim/sine.h"
#include "sim/stall.h"
#include "tests/test_seed.h"

namespace {

using sim::kInf;
using sim::Side;
using sim::WallContact;

// 10^(lo + (hi - lo) u): log-uniform draws over decades.
double decades(sim::Rng& rng, double lo, double hi) {
  return std::pow(10.0, lo + (hi - lo) * rng.uniform());
}

std::unique_ptr<sim::WallLaw> make_law(int which, WallContact wc, double amplitude, double period,
                                       double asymmetry) {
  if (which == 0) return std::make_unique<sim::Biparabolic>(wc, amplitude, period, asymmetry, 0.5);
  if (which == 1) return std::make_unique<sim::Sawtooth>(wc, amplitude, period, asymmetry, 0.5);
  return std::make_unique<sim::Sine>(wc, amplitude, period, 0.5);
}

TEST(WallSearch, ASlowBallOvertakenAtApogeeIsMet) {
  // Soak scene 247's cell: a ball at 8.5e-9 against a wall of peak speed 1.1e-8 that turns at
  // apogee just as the ball's line leaves its band. The contact rounds to just past the band.
  const WallContact wc{0.5, 21.015695981 - 0.5};
  const sim::Biparabolic law(wc, 5.2539239952500006e-09, 3.7082741487540205, 0.001, 0.1);
  const double t = 0.3193188289192892, z = 20.515695720547775, vz = 8.5158057952428075e-09;
  const double hit = law.next_hit(z, vz, t, t + 1e4, Side::Upper);
  ASSERT_NE(hit, kInf);
  // At the contact the ball is at the wall, to the heights' resolution.
  const double gap = law.offset(hit) + wc.hi - (z + vz * (hit - t));
  EXPECT_NEAR(gap, 0.0, 1e-13);
  EXPECT_NEAR(law.phase(hit), 0.5, 1e-3);  // at apogee
}

TEST(WallSearch, ABallLeftJustBeyondARisingWallIsMetWhereTheWallComesBack) {
  // Soak scene 921 of seed 2: a contact 4e7 periods ahead, where a clock tick moves the
  // saw-tooth's fast leg by 1e-9, left a ball 2.5e-10 beyond the upper wall, riding up with it.
  // The wall comes back at the kink (phase alpha): the ball must be met there, not let through.
  const WallContact wc{0.5, 2.001 - 0.5};
  const double period = 621.8614414810528, alpha = 0.999999;
  const sim::Sawtooth law(wc, 5.0025e-07, period, alpha, 0.01);
  const double t = 0.00038352236151695251;  // just after perigee, on the rising leg
  const double z = law.offset(t) + wc.hi + 2.5e-10, vz = law.speed(t) - 3.2e-21;
  const double hit = law.next_hit(z, vz, t, kInf, Side::Upper);
  ASSERT_NE(hit, kInf);
  EXPECT_NEAR(hit, alpha * period, 1e-6 * period);
}

TEST(WallSearch, EveryClosingBallInsideIsMetBeforeItLeavesTheBand) {
  sim::Rng rng(test::seed(247));
  int drawn = 0, met = 0;
  for (int k = 0; k < 150000; ++k) {
    // Cells from 1 to 100 high, periods from 1e-3 to 1e4, amplitudes from 1e-12 of the half
    // height to all of it, asymmetries from 1e-6 to 1.
    const double height = decades(rng, 0.0, 2.0);
    const WallContact wc{0.5, height - 0.5};
    const double period = decades(rng, -3.0, 4.0);
    const double amplitude = decades(rng, -12.0, 0.0) * 0.5 * height;
    const double asymmetry = decades(rng, -6.0, 0.0);
    const int which = k % 3;
    const auto law = make_law(which, wc, amplitude, period, asymmetry);
    // Speeds from 1e-3 to 1e3 of the wall's, towards the wall; starting from 1e-3 of the reach
    // to ten reaches inside the rest plane, or up to 0.3 reach behind it (inside the band).
    const double reach = law->reach();
    const double vz = reach / period * decades(rng, -3.0, 3.0) * (rng.uniform() < 0.5 ? -1 : 1);
    const Side side = vz > 0.0 ? Side::Upper : Side::Lower;
    const double d = reach * decades(rng, -3.0, 1.0) * (rng.uniform() < 0.3 ? -0.3 : 1.0);
    const double z = side == Side::Upper ? wc.hi - d : wc.lo + d;
    const double t = rng.uniform() * period * (rng.uniform() < 0.5 ? 1.0 : 1e6);
    // Only states inside the cell at t: the kernel never has a ball behind a wall.
    const double s = law->offset(t);
    if ((side == Side::Lower ? z - (s + wc.lo) : (s + wc.hi) - z) < 0.0) continue;
    ++drawn;
    const double hit = law->next_hit(z, vz, t, kInf, side);
    if (hit == kInf) {
      ADD_FAILURE() << "law " << which << " height " << height << " period " << period
                    << " amplitude " << amplitude << " asymmetry " << asymmetry << ": t " << t
                    << " z " << z << " vz " << vz << " never met";
      if (drawn - met > 5) return;
      continue;
    }
    ++met;
  }
  EXPECT_EQ(met, drawn);
  EXPECT_GT(drawn, 80000);
}

TEST(WallSearch, AtAHitFoundWhereAPieceBeginsTheWallMovesAsThatPieceSays) {
  // A ball at rest on the wall (or a few ulps off it) where a piece begins that moves the wall
  // into it, far into the run, where the phase of a piece's start rounds to either side: the
  // hit's wall speed must be the closing piece's (apply() reflects with it), never that of the
  // piece before, which moves the wall away (the ball would be sent through the wall).
  sim::Rng rng(test::seed(31));
  int tried = 0;
  for (int k = 0; k < 20000; ++k) {
    const double height = decades(rng, 0.0, 2.0);
    const WallContact wc{0.5, height - 0.5};
    const double period = decades(rng, -3.0, 4.0);
    const double amplitude = decades(rng, -6.0, 0.0) * 0.5 * height;
    const double asymmetry = decades(rng, -3.0, 0.0);
    const int which = k % 2;  // the piecewise laws: bi-parabola, saw-tooth
    const auto law = make_law(which, wc, amplitude, period, asymmetry);
    const auto& pieces = dynamic_cast<const sim::PiecewiseLaw&>(*law).pieces();
    const auto& p = pieces[static_cast<size_t>(rng.uniform() * pieces.size()) % pieces.size()];
    const Side side = rng.uniform() < 0.5 ? Side::Lower : Side::Upper;
    if ((side == Side::Lower) != (p.w0 > 0.0) || p.w0 == 0.0) continue;  // a piece moving away
    const double m = std::floor(decades(rng, 0.0, 6.0));
    double t = (m + p.u0) * period;
    for (int ulps = static_cast<int>(rng.uniform() * 5) - 2; ulps != 0; ulps += ulps > 0 ? -1 : 1)
      t = std::nextafter(t, ulps > 0 ? kInf : -kInf);
    const double off = std::ldexp(std::floor(rng.uniform() * 4), -52) * height;
    const double z = side == Side::Lower ? law->offset(t) + wc.lo + off : law->offset(t) + wc.hi - off;
    ++tried;
    const double hit = law->next_hit(z, 0.0, t, kInf, side);
    ASSERT_NE(hit, kInf) << "law " << which << " t " << t;
    const double closing = side == Side::Lower ? law->speed(hit) : -law->speed(hit);
    EXPECT_GT(closing, 0.0) << "law " << which << " period " << period << " amplitude " << amplitude
                            << " asymmetry " << asymmetry << " t " << t << " hit " << hit << " phase "
                            << law->phase(hit);
  }
  EXPECT_GT(tried, 3000);
}

TEST(WallLaws, ThePhaseIsInZeroToOneAtEveryTimeEvenJustBelowAWholePeriod) {
  for (int which = 0; which < 5; ++which) {
    // The moving laws, then the static and thermal walls (whose phase counts periods too: the
    // phase statistics and stroboscopic movies use it).
    sim::DriveParams d;
    d.law = sim::law_from_name(which == 3 ? "static" : "thermal");
    d.period = 4.0;
    const auto law = which < 3 ? make_law(which, WallContact{0.5, 19.5}, 0.5, 4.0, 0.5) : sim::make_wall_law(d, 20.0);
    for (double t : {0.0, -1e-300, -1e-20, -1e-17, -4.0, std::nextafter(4.0, 0.0), std::nextafter(4e6, 0.0),
                     std::nextafter(-8.0, 0.0), 1e15, -3.999999999999999}) {
      const double f = law->phase(t);
      EXPECT_GE(f, 0.0) << which << " t " << t;
      EXPECT_LT(f, 1.0) << which << " t " << t;
    }
    // Just below a whole period the phase is all but 1 or, rounded, 0: never 1.
    EXPECT_EQ(law->phase(-1e-20), 0.0) << which;
    EXPECT_EQ(law->phase(4.0), 0.0) << which;
    EXPECT_NEAR(law->phase(1.0), 0.25, 1e-15) << which;
  }
}

}  // namespace
