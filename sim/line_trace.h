// What an event reads and writes of the kernel's state, for the cache model (bench/cache_model,
// issue 32): in a build with VIBROBOX_LINE_TRACE (the sim library built again as
// vibrobox_sim_traced, for that tool only) each touch records which array and which element;
// in every other build it is nothing. The model maps the elements to cache lines under today's
// layout and under others, without writing them.
#pragma once

#include <cstdint>
#include <vector>

namespace sim::trace {

// The kernel's arrays an event reaches, by the element each holds.
enum class Array : uint8_t {
  Ball,           // position, time stamp, velocity, change count (one cache line)
  Candidate,      // the ball's best event
  CrossTime,      // its next cell crossing
  CrossDir,       // and that crossing's axis and direction
  LastCollision,  // the TC model's last collision time
  Ride,           // the wall ride's hops
  CellHead,       // per cell: the first ball of its list
  CellNext,       // per ball: the next ball of its cell's list
  CellPrev,       // per ball: the one before
  CellOf,         // per ball: its cell
  CellCoords,     // per cell: its index along each axis
  Slab,           // per axis and index: the slab's walls (both sides)
  NearZ,          // per z index: whether a z wall can reach a ball there
  QueueNode,      // the event queue's tournament tree, by node
  Count
};

struct Access {
  Array array;
  int64_t index;
};

#ifdef VIBROBOX_LINE_TRACE
inline std::vector<Access>& accesses() {
  static std::vector<Access> a;
  return a;
}
inline void touch(Array a, int64_t index) { accesses().push_back({a, index}); }
#else
inline void touch(Array, int64_t) {}
#endif

}  // namespace sim::trace
