#include "sim/initial_state.h"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace sim {
namespace {

constexpr double kSpacing = 1.001;

std::array<int, 3> lattice_counts(const Vec3& box) {
  std::array<int, 3> m{};
  for (int a = 0; a < 3; ++a) m[a] = std::max(0, static_cast<int>(std::floor((box[a] - 1.0) / kSpacing)) + 1);
  return m;
}

std::vector<Vec3> lattice_positions(const Vec3& box, double z0, int n, Rng& rng) {
  const auto m = lattice_counts(box);
  std::vector<Vec3> sites;
  sites.reserve(static_cast<size_t>(m[0]) * m[1] * m[2]);
  Vec3 start;
  for (int a = 0; a < 3; ++a) start[a] = 0.5 * (box[a] - (m[a] - 1) * kSpacing);
  for (int k = 0; k < m[2]; ++k)
    for (int j = 0; j < m[1]; ++j)
      for (int i = 0; i < m[0]; ++i)
        sites.emplace_back(start.x() + i * kSpacing, start.y() + j * kSpacing,
                           z0 + start.z() + k * kSpacing);
  // A random subset: the first n of a Fisher-Yates shuffle.
  for (int i = 0; i < n; ++i) {
    const int j = i + static_cast<int>(rng.uniform() * (sites.size() - i));
    std::swap(sites[i], sites[j]);
  }
  sites.resize(n);
  return sites;
}

// Random sequential addition with a hash grid for the overlap test, of cells at least the spacing
// wide (so that a ball within the spacing is in one of the 27 cells around).
bool rsa_positions(const Vec3& box, double z0, int n, Rng& rng, std::vector<Vec3>& out) {
  // Cells of the spacing, or in a huge box cells large enough that there are at most max(8 n, 2^22).
  const double volume = box.x() * box.y() * box.z(), cap = std::max(8.0 * n, 4194304.0);
  const double size = volume > cap ? std::max(1.0, std::cbrt(volume / cap)) + kSpacing : kSpacing;
  std::array<int, 3> dims{};
  for (int a = 0; a < 3; ++a) dims[a] = std::max(1, static_cast<int>(std::floor(box[a] / size)));
  auto cell_index = [&](const Vec3& r, int a) {
    const double f = (a == 2 ? r[a] - z0 : r[a]) / box[a];
    return std::min(dims[a] - 1, std::max(0, static_cast<int>(f * dims[a])));
  };
  std::vector<std::vector<int>> cells(static_cast<size_t>(dims[0]) * dims[1] * dims[2]);
  out.clear();
  const long max_tries = 1000L * n + 1000;
  for (long tries = 0; static_cast<int>(out.size()) < n; ++tries) {
    if (tries > max_tries) return false;
    // Drawn z, then y, then x (the order GCC gave the arguments of a constructor before it was
    // written out: C++ leaves it open, and seeds keep their gases).
    const double z = z0 + 0.5 + rng.uniform() * (box.z() - 1.0);
    const double y = 0.5 + rng.uniform() * (box.y() - 1.0);
    const double x = 0.5 + rng.uniform() * (box.x() - 1.0);
    const Vec3 r(x, y, z);
    const int cx = cell_index(r, 0), cy = cell_index(r, 1), cz = cell_index(r, 2);
    bool free = true;
    for (int dz = -1; dz <= 1 && free; ++dz)
      for (int dy = -1; dy <= 1 && free; ++dy)
        for (int dx = -1; dx <= 1 && free; ++dx) {
          const int x = cx + dx, y = cy + dy, z = cz + dz;
          if (x < 0 || y < 0 || z < 0 || x >= dims[0] || y >= dims[1] || z >= dims[2]) continue;
          for (int j : cells[(static_cast<size_t>(z) * dims[1] + y) * dims[0] + x])
            if ((out[j] - r).squaredNorm() < kSpacing * kSpacing) free = false;
        }
    if (!free) continue;
    cells[(static_cast<size_t>(cz) * dims[1] + cy) * dims[0] + cx].push_back(static_cast<int>(out.size()));
    out.push_back(r);
  }
  return true;
}

}  // namespace

int max_balls(const Vec3& box) {
  const auto m = lattice_counts(box);
  return static_cast<int>(std::min<double>(kMaxBalls, static_cast<double>(m[0]) * m[1] * m[2]));
}

std::vector<Vec3> random_positions(const Vec3& box, double z0, int n, Rng& rng) {
  const int cap = max_balls(box);
  if (n > cap)
    throw std::invalid_argument(std::to_string(n) + " balls do not fit in the box (at most " +
                                std::to_string(cap) + ")");
  const double packing = n * std::numbers::pi / 6.0 / (box.x() * box.y() * box.z());
  std::vector<Vec3> out;
  if (packing < 0.2 && rsa_positions(box, z0, n, rng, out)) return out;
  return lattice_positions(box, z0, n, rng);
}

}  // namespace sim
