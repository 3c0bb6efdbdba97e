// The initial placement (sim/initial_state.h) against a reference written here: random sequential
// addition is "draw a point in the box, keep it unless a kept ball lies within the spacing
// 1.001", so a plain version of that rule, fed the same random stream, must keep the same points,
// bit for bit. A dense box takes the lattice instead: every site 1.001 apart, inside the box.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <tuple>
#include <vector>

#include "sim/initial_state.h"
#include "sim/rng.h"

namespace {

using sim::Vec3;

constexpr double kSpacing = 1.001;

// Random sequential addition by its definition, with a grid of cells 2 wide (a ball within the
// spacing is in one of the 27 cells around): each point's coordinates drawn z, then y, then x.
std::vector<Vec3> reference_rsa(const Vec3& box, double z0, int n, sim::Rng& rng) {
  std::map<std::tuple<int, int, int>, std::vector<int>> cells;
  auto cell = [&](const Vec3& r) {
    return std::make_tuple(static_cast<int>(std::floor(r.x() / 2)), static_cast<int>(std::floor(r.y() / 2)),
                           static_cast<int>(std::floor((r.z() - z0) / 2)));
  };
  std::vector<Vec3> out;
  while (static_cast<int>(out.size()) < n) {
    const double z = z0 + 0.5 + rng.uniform() * (box.z() - 1.0);
    const double y = 0.5 + rng.uniform() * (box.y() - 1.0);
    const double x = 0.5 + rng.uniform() * (box.x() - 1.0);
    const Vec3 r(x, y, z);
    const auto [cx, cy, cz] = cell(r);
    bool free = true;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells.find({cx + dx, cy + dy, cz + dz});
          if (it == cells.end()) continue;
          for (int j : it->second)
            if ((out[j] - r).squaredNorm() < kSpacing * kSpacing) free = false;
        }
    if (!free) continue;
    cells[cell(r)].push_back(static_cast<int>(out.size()));
    out.push_back(r);
  }
  return out;
}

// A dilute gas (packing 0.19, just under the lattice's 0.2) in a box that is not the paper's, with
// the cell's floor not at 0: every point as the reference keeps it.
TEST(InitialPositions, RandomSequentialAdditionKeepsWhatTheRuleKeepsBitForBit) {
  const Vec3 box(17.0, 23.0, 41.0);
  const double z0 = -3.25;
  const int n = static_cast<int>(0.19 * box.x() * box.y() * box.z() * 6.0 / M_PI);
  sim::Rng a(20261222), b(20261222);
  const std::vector<Vec3> got = sim::random_positions(box, z0, n, a);
  const std::vector<Vec3> want = reference_rsa(box, z0, n, b);
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < got.size(); ++i)
    ASSERT_EQ(got[i], want[i]) << "ball " << i << " of " << n;
  EXPECT_EQ(a.uniform(), b.uniform());  // the same draws taken
}

// Every pair of a placement at least the spacing apart and every centre half a diameter inside,
// dilute (random addition) and dense (the lattice).
TEST(InitialPositions, NoTwoBallsCloserThanTheSpacingAndEveryCentreInside) {
  const Vec3 box(9.0, 6.5, 14.0);
  const double z0 = 2.5;
  for (const int n : {40, 600}) {
    sim::Rng rng(7);
    const std::vector<Vec3> r = sim::random_positions(box, z0, n, rng);
    ASSERT_EQ(static_cast<int>(r.size()), n);
    double closest = INFINITY;
    for (size_t i = 0; i < r.size(); ++i) {
      for (int a = 0; a < 3; ++a) {
        const double lo = (a == 2 ? z0 : 0.0) + 0.5, hi = (a == 2 ? z0 : 0.0) + box[a] - 0.5;
        EXPECT_GE(r[i][a], lo) << n << " ball " << i;
        EXPECT_LE(r[i][a], hi) << n << " ball " << i;
      }
      for (size_t j = 0; j < i; ++j) closest = std::min(closest, (r[i] - r[j]).norm());
    }
    EXPECT_GE(closest, kSpacing * (1 - 1e-12)) << n;
  }
}

}  // namespace
