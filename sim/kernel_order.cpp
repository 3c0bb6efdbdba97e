// The balls' order in memory: every GasParams::renumber_every collisions the kernel moves them
// into slots cell by cell, so that the balls a scan reads lie together (a large cell's records
// are far outside the caches, and the balls wander off their first neighbours). Only slots
// change: each ball keeps its number (ball_), its state and its events, bit for bit.
#include <vector>

#include "sim/kernel.h"

namespace sim {
namespace {

// a[k] = old a[from[k]] for each new slot k.
template <class T>
void gather(std::vector<T>& a, const std::vector<int32_t>& from) {
  if (a.empty()) return;  // a smooth gas's angular arrays
  std::vector<T> out(from.size());
  for (size_t k = 0; k < from.size(); ++k) out[k] = a[from[k]];
  a.swap(out);
}

}  // namespace

void Kernel::renumber() {
  next_renumber_ = collisions_ + renumber_every_;
  const int n = size();
  // The new slots: cell after cell in the grid's order, each cell's list in its order.
  std::vector<int32_t> from, to(n), cells;
  from.reserve(n);
  cells.reserve(n);
  for (int c = 0; c < grid_.count(); ++c)
    for (int j = grid_.head(c); j >= 0; j = grid_.next(j)) {
      to[j] = static_cast<int32_t>(from.size());
      from.push_back(j);
      cells.push_back(c);
    }
  std::vector<double> keys(n);
  for (int k = 0; k < n; ++k) keys[k] = queue_.key(from[k]);
  // Every per-ball array, and the partners named by pair candidates.
  gather(balls_, from), gather(cand_, from), gather(cross_t_, from), gather(cross_dir_, from);
  gather(last_collision_, from), gather(ride_, from), gather(ball_, from);
  gather(omega_, from), gather(orient_, from), gather(orient_t_, from);
  for (Candidate& c : cand_)
    if (c.kind == Kind::Pair) c.partner = to[c.partner];
  // The cell lists and the queue, with the same keys. Inserting from the back keeps each list's
  // order (insert puts a ball at its list's head).
  grid_.clear(n);
  for (int k = n - 1; k >= 0; --k) grid_.insert(k, cells[k]);
  queue_.reset(n);
  for (int k = 0; k < n; ++k) queue_.update(k, keys[k]);
}

}  // namespace sim
