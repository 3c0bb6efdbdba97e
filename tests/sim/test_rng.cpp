// The random stream is the published one: splitmix64 seeding (Vigna's reference vector for seed
// 1234567) and xoshiro256** (its first outputs from the state {1, 2, 3, 4}), so that a scene's
// seed names the same gas on every machine and in every version.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "sim/rng.h"

namespace {

TEST(Rng, TheSeedIsSpreadBySplitmix64AsItsReferenceVectorSays) {
  const sim::Rng rng(1234567);
  const std::array<uint64_t, 4> expected = {6457827717110365317ULL, 3203168211198807973ULL,
                                            9817491932198370423ULL, 4593380528125082431ULL};
  EXPECT_EQ(rng.state(), expected);
}

TEST(Rng, TheStreamIsXoshiro256StarStarAsItsReferenceOutputsSay) {
  sim::Rng rng(0);
  rng.restore({1, 2, 3, 4, 0, 0});
  const uint64_t expected[6] = {11520ULL, 0ULL, 1509978240ULL, 1215971899390074240ULL, 1216172134540287360ULL,
                                607988272756665600ULL};
  for (uint64_t e : expected) EXPECT_EQ(rng.next_u64(), e);
}

TEST(Rng, UniformsAreTheTop53BitsOverTwoToThe53) {
  sim::Rng a(0), b(0);
  a.restore({1, 2, 3, 4, 0, 0});
  b.restore({1, 2, 3, 4, 0, 0});
  for (int k = 0; k < 6; ++k) {
    const uint64_t u = b.next_u64();
    EXPECT_EQ(a.uniform(), static_cast<double>(u >> 11) / 9007199254740992.0) << k;
  }
}

TEST(Rng, NormalsAreBoxMullerPairsOfTwoUniformsTheSecondKeptForTheNextCall) {
  sim::Rng a(42), b(42);
  for (int k = 0; k < 4; ++k) {
    const double u1 = 1.0 - b.uniform(), u2 = b.uniform();
    const double radius = std::sqrt(-2.0 * std::log(u1)), angle = 2.0 * std::numbers::pi * u2;
    EXPECT_EQ(a.normal(), radius * std::cos(angle)) << k;
    EXPECT_EQ(a.normal(), radius * std::sin(angle)) << k;
  }
  // The spare survives a save and a restore: the stream goes on as if never stopped.
  sim::Rng c(9), d(9);
  c.normal();
  d.normal();
  const auto saved = c.save();
  sim::Rng e(1);
  e.restore(saved);
  EXPECT_EQ(e.normal(), d.normal());
  EXPECT_EQ(e.normal(), d.normal());
}

}  // namespace
