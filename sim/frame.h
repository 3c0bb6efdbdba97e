// The frame stream: what the kernel hands each subscriber, and when. A frame is a read-only view
// valid only during the callback; subscribers copy what they keep.
#pragma once

#include <cstdint>
#include <functional>
#include <span>

#include "sim/types.h"

namespace sim {

struct Frame {
  double time = 0.0;         // absolute simulated time
  double phase = 0.0;        // drive phase in [0, 1), 0 = perigee
  double wall_offset = 0.0;  // s(t): lab position of the lower wall
  double wall_speed = 0.0;   // ds/dt
  uint64_t collisions = 0;   // ball-ball collisions so far
  uint64_t wall_events = 0;  // ball-wall events so far (side and z walls)
  std::span<const Vec3> positions;   // lab frame
  std::span<const Vec3> velocities;  // lab frame
  // Rough gases only (empty for smooth ones): angular velocities and orientations.
  std::span<const Vec3> angular_velocities;
  std::span<const Eigen::Quaterniond> orientations;
};

// When a subscriber wants frames. Counting starts when it subscribes.
struct SamplingRule {
  enum class Kind { Collisions, Time, Phase };
  Kind kind = Kind::Collisions;
  uint64_t every = 1;  // Collisions: one frame every this many ball-ball collisions
  double dt = 1.0;     // Time: one frame every dt of simulated time
  double phase = 0.0;  // Phase: one frame per drive period, at this phase
  uint64_t limit = 0;  // stop after this many frames (0: never)

  static SamplingRule collisions(uint64_t k) { return {Kind::Collisions, k, 0.0, 0.0}; }
  static SamplingRule time(double dt) { return {Kind::Time, 0, dt, 0.0}; }
  static SamplingRule at_phase(double phase) { return {Kind::Phase, 0, 0.0, phase}; }
  // One frame, dt from now.
  static SamplingRule once_after(double dt) { return {Kind::Time, 0, dt, 0.0, 1}; }
};

using Subscriber = std::function<void(const Frame&)>;

// When Kernel::run returns, counted from the call (whichever comes first). Work bounds the
// call's cost whatever the gas does: each event counts 1, each frame sent 1 + N/4 (its copy and
// its subscribers' work), so that a caller looking at a stop signal between calls sees it soon.
// A finite collision goal with no time limit arms the watchdog for runs that stop colliding.
struct StopRule {
  uint64_t collisions = UINT64_MAX;
  double time = kInf;
  uint64_t work = UINT64_MAX;
};

// Why Kernel::run returned.
enum class RunEnd { Collisions, Time, Work };

}  // namespace sim
