// The event queue: one key (the time of its next event) per ball. The kernel needs the ball with
// the smallest key and cheap key updates; any type meeting EventQueue will do.
#pragma once

#include <concepts>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/checkpoint.h"

namespace sim {

template <class Q>
concept EventQueue = requires(Q q, const Q cq, int i, double key) {
  q.reset(i);         // i entries, all keys +inf
  q.update(i, key);   // set the key of entry i
  { cq.top() } -> std::convertible_to<int>;      // entry with the smallest key
  { cq.key(i) } -> std::convertible_to<double>;  // key of entry i
  q.shift(key);       // subtract the same amount from every key (order is unchanged)
};

// A complete binary tree over the entries (a tournament): each inner node holds the key and index
// of the smallest entry below it. update replays the matches from the leaf up and stops as soon
// as a node comes out unchanged: O(log n) at worst, top is O(1).
class TournamentTree {
 public:
  void reset(int n);
  void update(int i, double key);
  int top() const { return node_[1].index; }
  double top_key() const { return node_[1].key; }  // key(top())
  double key(int i) const { return node_[leaves_ + i].key; }
  void shift(double delta);
  int size() const { return n_; }
  // Every node as it is, and back. (Ties go to the left child: the order is the key, then the
  // index, whatever the order of past updates.)
  void save(Checkpoint& c, const std::string& prefix) const;
  void restore(const Checkpoint& c, const std::string& prefix);

 private:
  struct Node {
    double key;
    int32_t index;
  };
  int n_ = 0;
  int leaves_ = 1;          // power of two >= n
  std::vector<Node> node_;  // node_[1] is the root, leaves at [leaves_, 2 leaves_)
};

static_assert(EventQueue<TournamentTree>);

}  // namespace sim
