#include "sim/event_queue.h"

#include <stdexcept>

#include "sim/line_trace.h"
#include "sim/types.h"

namespace sim {

void TournamentTree::reset(int n) {
  n_ = n;
  leaves_ = 1;
  while (leaves_ < n) leaves_ *= 2;
  node_.assign(2 * leaves_, Node{kInf, 0});
  for (int i = 0; i < leaves_; ++i) node_[leaves_ + i].index = i;
  for (int k = leaves_ - 1; k >= 1; --k) node_[k] = node_[2 * k];
}

void TournamentTree::update(int i, double key) {
  int k = leaves_ + i;
  trace::touch(trace::Array::QueueNode, k);
  node_[k].key = key;
  // Replay the matches on the path to the root; ties go to the left child.
  for (k >>= 1; k >= 1; k >>= 1) {
    trace::touch(trace::Array::QueueNode, 2 * k), trace::touch(trace::Array::QueueNode, 2 * k + 1);
    trace::touch(trace::Array::QueueNode, k);
    const Node& a = node_[2 * k];
    const Node& b = node_[2 * k + 1];
    const Node winner = b.key < a.key ? b : a;
    if (winner.key == node_[k].key && winner.index == node_[k].index) break;  // nothing above changes
    node_[k] = winner;
  }
}

void TournamentTree::shift(double delta) {
  for (Node& node : node_) node.key -= delta;
}

void TournamentTree::save(Checkpoint& c, const std::string& prefix) const {
  std::vector<double> keys;
  std::vector<int64_t> index;
  for (const Node& node : node_) keys.push_back(node.key), index.push_back(node.index);
  c.put(prefix + "keys", keys);
  c.put(prefix + "index", index);
}

void TournamentTree::restore(const Checkpoint& c, const std::string& prefix) {
  const auto& keys = c.reals(prefix + "keys", node_.size());
  const auto& index = c.ints(prefix + "index", node_.size());
  for (size_t k = 0; k < node_.size(); ++k) {
    if (index[k] < 0 || index[k] >= leaves_) throw std::runtime_error("checkpoint: queue index out of range");
    node_[k] = {keys[k], static_cast<int32_t>(index[k])};
  }
}

}  // namespace sim
