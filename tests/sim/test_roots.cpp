// The root finders against a brute-force fine scan of the gap, and on hand-made cases.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/rng.h"
#include "sim/roots.h"

namespace {

using sim::kInf;
using sim::Vec3;

// First time in [0, t_max] at which |dr + dv t| drops to 1, by a fine scan and bisection.
double brute_pair_time(const Vec3& dr, const Vec3& dv, double t_max, double step) {
  auto gap = [&](double t) { return (dr + dv * t).norm() - 1.0; };
  double t0 = 0.0;
  for (double t = step; t <= t_max; t += step) {
    if (gap(t) <= 0.0) {
      double lo = t0, hi = t;
      for (int k = 0; k < 80; ++k) {
        const double mid = 0.5 * (lo + hi);
        (gap(mid) <= 0.0 ? hi : lo) = mid;
      }
      return hi;
    }
    t0 = t;
  }
  return kInf;
}

TEST(Roots, PairTimeMatchesBruteForceScan) {
  sim::Rng rng(2024);
  int hits = 0, misses = 0;
  for (int trial = 0; trial < 6000; ++trial) {
    const Vec3 dr(4 * rng.uniform() - 2, 4 * rng.uniform() - 2, 4 * rng.uniform() - 2);
    const Vec3 dv(rng.normal(), rng.normal(), rng.normal());
    if (dr.norm() <= 1.0) continue;
    // Skip near-grazing pairs, where a scan cannot decide.
    const double t_closest = std::max(0.0, -dr.dot(dv) / dv.squaredNorm());
    const double closest = (dr + dv * t_closest).norm();
    if (std::abs(closest - 1.0) < 1e-3) continue;
    const double exact = sim::pair_collision_time(dr, dv);
    const double brute = brute_pair_time(dr, dv, 10.0, 1e-3);
    if (brute == kInf) {
      // The scan only looks up to t = 10.
      EXPECT_TRUE(exact == kInf || exact > 10.0) << trial;
      ++misses;
    } else {
      EXPECT_NEAR(exact, brute, 1e-9 * (1.0 + brute)) << trial;
      ++hits;
    }
  }
  EXPECT_GT(hits, 200);
  EXPECT_GT(misses, 200);
}

TEST(Roots, PairTimeHandMadeCases) {
  // Head-on at unit closing speed from distance 3: touch after 2.
  EXPECT_DOUBLE_EQ(sim::pair_collision_time(Vec3(3, 0, 0), Vec3(-1, 0, 0)), 2.0);
  // Receding: never.
  EXPECT_EQ(sim::pair_collision_time(Vec3(3, 0, 0), Vec3(1, 0, 0)), kInf);
  // Passing at impact parameter 2: never.
  EXPECT_EQ(sim::pair_collision_time(Vec3(3, 2, 0), Vec3(-1, 0, 0)), kInf);
  // Slightly overlapping and approaching: now.
  EXPECT_EQ(sim::pair_collision_time(Vec3(0.999, 0, 0), Vec3(-1, 0, 0)), 0.0);
  // Slightly overlapping but separating: never (no endless zero-time events).
  EXPECT_EQ(sim::pair_collision_time(Vec3(0.999, 0, 0), Vec3(1, 0, 0)), kInf);
  // Far apart, slow: the cancellation-free form keeps full precision.
  const double t = sim::pair_collision_time(Vec3(1e6 + 1, 0, 0), Vec3(-1e-3, 0, 0));
  EXPECT_NEAR(t, 1e9, 1e-3);
}

TEST(Roots, FirstContactCases) {
  // Linear closing gap 2 at rate 1.
  EXPECT_DOUBLE_EQ(sim::first_contact(2.0, -1.0, 0.0, 10.0), 2.0);
  EXPECT_EQ(sim::first_contact(2.0, -1.0, 0.0, 1.0), kInf);  // beyond the window
  EXPECT_EQ(sim::first_contact(2.0, 1.0, 0.0, 10.0), kInf);  // opening
  // Concave gap 1 + 0 u - u^2: closes at u = 1.
  EXPECT_DOUBLE_EQ(sim::first_contact(1.0, 0.0, -1.0, 10.0), 1.0);
  // Just after a contact (gap 0, opening at rate 1) with a concave gap: back at u = 1.
  EXPECT_DOUBLE_EQ(sim::first_contact(0.0, 1.0, -1.0, 10.0), 1.0);
  // Convex gap 1 - 2u + u^2 = (1-u)^2 touches at u = 1 without crossing: a graze counts.
  EXPECT_NEAR(sim::first_contact(1.0, -2.0, 1.0, 10.0), 1.0, 1e-7);
  // Convex gap that never closes.
  EXPECT_EQ(sim::first_contact(1.0, -1.0, 1.0, 10.0), kInf);
  // Convex gap 2 - 3u + u^2 closes at u = 1 (the smaller root).
  EXPECT_DOUBLE_EQ(sim::first_contact(2.0, -3.0, 1.0, 10.0), 1.0);
  // Overlap while approaching: now; overlap while leaving with an opening convex gap: never.
  EXPECT_EQ(sim::first_contact(-1e-12, -1.0, 0.0, 10.0), 0.0);
  EXPECT_EQ(sim::first_contact(-1e-12, 1.0, 0.5, 10.0), kInf);
}

// Overlapping by rounding, leaving slowly, the wall accelerating towards the ball: the gap's
// maximum stays below 0, so the ball is in contact from the vertex u = -b / 2a on, where the gap
// starts closing (b^2 - 4ac < 0 there: a plain square root gave NaN, read as never).
TEST(Roots, ConcaveOverlapThatNeverOpensClosesAtTheVertex) {
  EXPECT_EQ(sim::first_contact(-1e-15, 0.0, -1.0, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(sim::first_contact(-1e-15, 1e-9, -1.0, 1.0), 5e-10);
  EXPECT_DOUBLE_EQ(sim::first_contact(-1e-15, 1e-9, -4.0, 1.0), 1.25e-10);
  EXPECT_EQ(sim::first_contact(-1e-15, 1e-9, -1.0, 4e-10), kInf);  // the vertex beyond the window
  // Continuous with the double root: b^2 = 4ac exactly, at the vertex too.
  EXPECT_DOUBLE_EQ(sim::first_contact(-0.25, 1.0, -1.0, 1.0), 0.5);
  // With the gap opening (b^2 > 4ac) the contact is where it closes again, after the vertex.
  EXPECT_DOUBLE_EQ(sim::first_contact(-1e-15, 1e-6, -1.0, 1.0),
                   0.5e-6 + std::sqrt(0.25e-12 - 1e-15));
}

// a * c below the normal range: the discriminant keeps full precision (1e-300 * 1e-15 underflows).
TEST(Roots, TinyCurvatureKeepsFullPrecision) {
  // g = 1e-15 - 1e-300 u^2 closes at sqrt(1e285).
  const double concave = std::sqrt(1e285);
  EXPECT_NEAR(sim::first_contact(1e-15, 0.0, -1e-300, kInf), concave, 2e-15 * concave);
  // g = 1e-12 - 3e-156 u + 1e-300 u^2 (b^2 and 4ac subnormal) closes at 2c / (3 + sqrt 5) 1e-156.
  const double convex = 2e-12 / (3e-156 + std::sqrt(5.0) * 1e-156);
  EXPECT_NEAR(sim::first_contact(1e-12, -3e-156, 1e-300, kInf), convex, 2e-15 * convex);
}

// The quadratic gap root against a scan, over random coefficients.
TEST(Roots, FirstContactMatchesScan) {
  sim::Rng rng(7);
  int found = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const double c = 2 * rng.uniform(), b = 4 * rng.uniform() - 2, a = 2 * rng.uniform() - 1;
    const double u_max = 5.0;
    auto g = [&](double u) { return c + b * u + a * u * u; };
    // Skip tangencies the scan cannot resolve.
    if (a > 0 && std::abs(b * b - 4 * a * c) < 1e-3) continue;
    double brute = kInf;
    const double step = 1e-4;
    for (double u = step; u <= u_max; u += step)
      if (g(u) <= 0.0) {
        double lo = u - step, hi = u;
        for (int k = 0; k < 80; ++k) {
          const double mid = 0.5 * (lo + hi);
          (g(mid) <= 0.0 ? hi : lo) = mid;
        }
        brute = hi;
        break;
      }
    const double exact = sim::first_contact(c, b, a, u_max);
    if (brute == kInf) {
      EXPECT_EQ(exact, kInf) << c << " " << b << " " << a;
    } else {
      EXPECT_NEAR(exact, brute, 1e-9) << c << " " << b << " " << a;
      ++found;
    }
  }
  EXPECT_GT(found, 500);
}

}  // namespace
