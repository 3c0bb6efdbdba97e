#include "sim/event_queue.h"

#include "sim/types.h"

namespace sim {

void TournamentTree::reset(int n) {
  n_ = n;
  leaves_ = 1;
  while (leaves_ < n) leaves_ *= 2;
  key_.assign(leaves_, kInf);
  node_.assign(2 * leaves_, 0);
  for (int i = 0; i < leaves_; ++i) node_[leaves_ + i] = i;
  for (int k = leaves_ - 1; k >= 1; --k) node_[k] = node_[2 * k];
}

void TournamentTree::update(int i, double key) {
  key_[i] = key;
  // Replay the matches on the path from the leaf to the root.
  for (int k = (leaves_ + i) >> 1; k >= 1; k >>= 1) {
    const int a = node_[2 * k], b = node_[2 * k + 1];
    node_[k] = key_[b] < key_[a] ? b : a;
  }
}

void TournamentTree::shift(double delta) {
  for (int i = 0; i < n_; ++i) key_[i] -= delta;
}

}  // namespace sim
