// The initial state: random non-overlapping positions inside the cell, Gaussian velocities.
#pragma once

#include <vector>

#include "sim/rng.h"
#include "sim/types.h"

namespace sim {

// Largest N the initial placement fits in a box: a simple cubic lattice of spacing 1.001, and
// never more than kMaxBalls.
inline constexpr int kMaxBalls = 1 << 24;
int max_balls(const Vec3& box);

// n ball centres in [0.5, L - 0.5] along x, y and [z0 + 0.5, z0 + Lz - 0.5] along z, no two
// closer than one diameter: random sequential addition when dilute, a random subset of the
// lattice sites when dense. Throws std::invalid_argument when n > max_balls(box).
std::vector<Vec3> random_positions(const Vec3& box, double z0, int n, Rng& rng);

}  // namespace sim
