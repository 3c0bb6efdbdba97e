#include "sim/cell_grid.h"

#include <stdexcept>

#include <algorithm>
#include <cmath>

#include "sim/line_trace.h"

namespace sim {

CellGrid::CellGrid(const Vec3& origin, const Vec3& extent, double min_size) : origin_(origin) {
  for (int a = 0; a < 3; ++a) {
    const int n = std::max(1, static_cast<int>(std::floor(extent[a] / min_size)));
    size_[a] = extent[a] / n;
    dims_[a] = n + 2;  // plus the ghost layer on each side
  }
  stride_ = {1, dims_[0], dims_[0] * dims_[1]};
  int k = 0;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) neighbours_[k++] = dx + dy * stride_[1] + dz * stride_[2];
  // The new layer after a move along axis a lies two cells ahead of the old cell, i.e. one ahead
  // of the new one, spread over the other two axes.
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    for (int dir : {-1, 1}) {
      auto& layer = layers_[2 * a + (dir > 0)];
      int m = 0;
      for (int db = -1; db <= 1; ++db)
        for (int dc = -1; dc <= 1; ++dc)
          layer[m++] = dir * stride_[a] + db * stride_[b] + dc * stride_[c];
    }
  }
  head_.assign(static_cast<size_t>(dims_[0]) * dims_[1] * dims_[2], -1);
  for (int a = 0; a < 3; ++a) {
    cross_lo_[a].assign(dims_[a], -kInf);
    cross_hi_[a].assign(dims_[a], kInf);
    for (int i = 2; i <= dims_[a] - 2; ++i) cross_lo_[a][i] = lower_edge(a, i);
    for (int i = 1; i <= dims_[a] - 3; ++i) cross_hi_[a][i] = lower_edge(a, i + 1);
  }
  coords_.resize(head_.size());
  for (size_t c = 0; c < coords_.size(); ++c)
    for (int a = 0; a < 3; ++a)
      coords_[c][a] = static_cast<int16_t>((static_cast<int>(c) / stride_[a]) % dims_[a]);
}

int CellGrid::cell_of(const Vec3& r) const {
  int cell = 0;
  for (int a = 0; a < 3; ++a) {
    int i = static_cast<int>(std::floor((r[a] - origin_[a]) / size_[a]));
    i = std::clamp(i, 0, dims_[a] - 3) + 1;
    cell += i * stride_[a];
  }
  return cell;
}

void CellGrid::clear(int balls) {
  std::fill(head_.begin(), head_.end(), -1);
  next_.assign(balls, -1);
  prev_.assign(balls, -1);
  cell_.assign(balls, -1);
}

void CellGrid::insert(int ball, int cell) {
  trace::touch(trace::Array::CellHead, cell), trace::touch(trace::Array::CellNext, ball);
  trace::touch(trace::Array::CellPrev, ball), trace::touch(trace::Array::CellOf, ball);
  const int h = head_[cell];
  if (h >= 0) trace::touch(trace::Array::CellPrev, h);
  next_[ball] = h;
  prev_[ball] = -1;
  if (h >= 0) prev_[h] = ball;
  head_[cell] = ball;
  cell_[ball] = cell;
}

void CellGrid::remove(int ball) {
  trace::touch(trace::Array::CellPrev, ball), trace::touch(trace::Array::CellNext, ball);
  const int p = prev_[ball], n = next_[ball];
  if (p >= 0) trace::touch(trace::Array::CellNext, p);
  else trace::touch(trace::Array::CellOf, ball), trace::touch(trace::Array::CellHead, cell_[ball]);
  if (n >= 0) trace::touch(trace::Array::CellPrev, n);
  if (p >= 0) next_[p] = n; else head_[cell_[ball]] = n;
  if (n >= 0) prev_[n] = p;
}

namespace {

std::vector<int64_t> widen(const std::vector<int32_t>& v) { return {v.begin(), v.end()}; }

void narrow(const std::vector<int64_t>& from, std::vector<int32_t>& to, int64_t lo, int64_t hi,
            const std::string& what) {
  for (int64_t x : from)
    if (x < lo || x >= hi) throw std::runtime_error("checkpoint: " + what + " out of range");
  to.assign(from.begin(), from.end());
}

}  // namespace

void CellGrid::save(Checkpoint& c, const std::string& prefix) const {
  c.put(prefix + "head", widen(head_));
  c.put(prefix + "next", widen(next_));
  c.put(prefix + "prev", widen(prev_));
  c.put(prefix + "cell", widen(cell_));
}

void CellGrid::restore(const Checkpoint& c, const std::string& prefix) {
  const int64_t balls = static_cast<int64_t>(cell_.size()), cells = static_cast<int64_t>(head_.size());
  narrow(c.ints(prefix + "head", head_.size()), head_, -1, balls, "cell list heads");
  narrow(c.ints(prefix + "next", next_.size()), next_, -1, balls, "cell list links");
  narrow(c.ints(prefix + "prev", prev_.size()), prev_, -1, balls, "cell list links");
  narrow(c.ints(prefix + "cell", cell_.size()), cell_, 0, cells, "ball cells");
}

}  // namespace sim
