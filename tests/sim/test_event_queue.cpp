// The event queue against std::priority_queue (with lazy deletion) under random updates like the
// kernel's: the same entries in the same order (the key, then the index), ties and +inf included.
// Typed, so that another EventQueue (a calendar queue was tried: bench/RESULTS.md) is tested alike.
#include <gtest/gtest.h>

#include <cmath>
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

template <class Q>
class EventQueues : public ::testing::Test {};
using Queues = ::testing::Types<sim::TournamentTree>;
TYPED_TEST_SUITE(EventQueues, Queues);

// coarse > 0: keys on a grid of that step, so that many are equal.
template <class Q>
void against_priority_queue(int n, double coarse) {
  Q q;
  q.reset(n);
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> ref;
  std::vector<int> version(n, 0);
  sim::Rng rng(42);
  auto draw = [&](double now, double span) {
    const double k = now + rng.uniform() * span;
    return coarse > 0 ? now + coarse * std::floor((k - now) / coarse) : k;
  };
  for (int i = 0; i < n; ++i) {
    const double key = draw(0.0, 10.0);
    q.update(i, key);
    ref.push({key, i, 0});
  }
  for (int step = 0; step < 200000; ++step) {
    // Pop the smallest from the reference, skipping stale entries.
    while (ref.top().version != version[ref.top().index]) ref.pop();
    const Entry top = ref.top();
    ASSERT_EQ(q.top(), top.index) << "step " << step;  // the key, then the index
    ASSERT_EQ(q.key(q.top()), top.key) << "step " << step;
    ASSERT_EQ(q.top_key(), top.key) << "step " << step;
    const double now = top.key;
    // Like the kernel: the popped entry and a random other one get new, later keys.
    for (int i : {q.top(), static_cast<int>(rng.uniform() * n)}) {
      const double key = rng.uniform() < 0.01 ? sim::kInf : draw(now, 5.0);
      ++version[i];
      q.update(i, key);
      ref.push({key, i, version[i]});
    }
  }
}

TYPED_TEST(EventQueues, MatchPriorityQueueUnderRandomUpdates) { against_priority_queue<TypeParam>(1000, 0.0); }
TYPED_TEST(EventQueues, MatchPriorityQueueWithManyEqualKeys) { against_priority_queue<TypeParam>(1000, 0.25); }
TYPED_TEST(EventQueues, MatchPriorityQueueWithAFewEntries) { against_priority_queue<TypeParam>(3, 0.0); }

TYPED_TEST(EventQueues, ShiftKeepsOrderAndSubtracts) {
  TypeParam q;
  q.reset(5);
  const double keys[] = {7.0, 3.0, 9.0, 4.0, sim::kInf};
  for (int i = 0; i < 5; ++i) q.update(i, keys[i]);
  EXPECT_EQ(q.top(), 1);
  q.shift(2.0);
  EXPECT_EQ(q.top(), 1);
  EXPECT_DOUBLE_EQ(q.key(1), 1.0);
  EXPECT_DOUBLE_EQ(q.key(0), 5.0);
  EXPECT_EQ(q.key(4), sim::kInf);
  q.update(1, 100.0);
  EXPECT_EQ(q.top(), 3);
}

TYPED_TEST(EventQueues, SingleEntryAndAllInfinite) {
  TypeParam q;
  q.reset(1);
  EXPECT_EQ(q.top(), 0);
  EXPECT_EQ(q.key(0), sim::kInf);
  q.update(0, 2.5);
  EXPECT_EQ(q.key(q.top()), 2.5);
  // All +inf: the lowest index, as a tree's ties give; then a finite key comes back.
  TypeParam r;
  r.reset(4);
  for (int i = 3; i >= 0; --i) r.update(i, sim::kInf);
  EXPECT_EQ(r.top(), 0);
  r.update(2, 1e-300);
  EXPECT_EQ(r.top(), 2);
}

}  // namespace
