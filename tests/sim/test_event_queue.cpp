// The tournament tree against std::priority_queue (with lazy deletion) under random updates.
#include <gtest/gtest.h>

#include <queue>
#include <vector>

#include "sim/event_queue.h"
#include "sim/rng.h"
#include "sim/types.h"

namespace {

struct Entry {
  double key;
  int index;
  int version;
  bool operator>(const Entry& o) const { return key > o.key || (key == o.key && index > o.index); }
};

TEST(EventQueue, MatchesPriorityQueueUnderRandomUpdates) {
  const int n = 1000;
  sim::TournamentTree tree;
  tree.reset(n);
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> ref;
  std::vector<int> version(n, 0);
  std::vector<double> key(n, sim::kInf);
  sim::Rng rng(42);
  double now = 0.0;
  for (int i = 0; i < n; ++i) {
    key[i] = rng.uniform() * 10.0;
    tree.update(i, key[i]);
    ref.push({key[i], i, 0});
  }
  for (int step = 0; step < 200000; ++step) {
    // Pop the smallest from the reference, skipping stale entries.
    while (ref.top().version != version[ref.top().index]) ref.pop();
    const Entry top = ref.top();
    ASSERT_EQ(tree.key(tree.top()), top.key) << "step " << step;
    now = top.key;
    // Like the kernel: the popped entry and a random other one get new, later keys.
    for (int i : {tree.top(), static_cast<int>(rng.uniform() * n)}) {
      key[i] = rng.uniform() < 0.01 ? sim::kInf : now + rng.uniform() * 5.0;
      ++version[i];
      tree.update(i, key[i]);
      ref.push({key[i], i, version[i]});
    }
  }
}

TEST(EventQueue, ShiftKeepsOrderAndSubtracts) {
  sim::TournamentTree tree;
  tree.reset(5);
  const double keys[] = {7.0, 3.0, 9.0, 4.0, sim::kInf};
  for (int i = 0; i < 5; ++i) tree.update(i, keys[i]);
  EXPECT_EQ(tree.top(), 1);
  tree.shift(2.0);
  EXPECT_EQ(tree.top(), 1);
  EXPECT_DOUBLE_EQ(tree.key(1), 1.0);
  EXPECT_DOUBLE_EQ(tree.key(0), 5.0);
  EXPECT_EQ(tree.key(4), sim::kInf);
  tree.update(1, 100.0);
  EXPECT_EQ(tree.top(), 3);
}

TEST(EventQueue, SingleEntryAndAllInfinite) {
  sim::TournamentTree tree;
  tree.reset(1);
  EXPECT_EQ(tree.top(), 0);
  EXPECT_EQ(tree.key(0), sim::kInf);
  tree.update(0, 2.5);
  EXPECT_EQ(tree.key(tree.top()), 2.5);
}

}  // namespace
