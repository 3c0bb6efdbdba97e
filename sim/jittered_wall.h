// Any drive law under g-jitter (sim/jitter.h), seen from the frame that falls with the residual
// acceleration: there the walls move by s(t) - d(t), and a meeting is the first root of the gap
// between the ball's parabola and that motion, found by safe steps (sim/safe_steps.h) with the
// bound |gap''| <= max |s''| + |g| + sum |a_k|, taken afresh at each kink of the drive. What a
// meeting does to the ball is the drive's rule, applied in the cell's frame.
#pragma once

#include <memory>

#include "sim/jitter.h"
#include "sim/wall_law.h"

namespace sim {

// Gap (in diameters) at which a closing ball counts as touching a jittered wall: the time error
// is then at most this over the closing speed (raised to the heights' resolution where below it).
inline constexpr double kJitterTolerance = 1e-12;

class Jittered final : public WallLaw {
 public:
  Jittered(std::unique_ptr<WallLaw> drive, Jitter jitter);
  std::string_view name() const override { return drive_->name(); }
  double offset(double t) const override { return drive_->offset(t) - jitter_.shift(t); }
  double speed(double t) const override { return drive_->speed(t) - jitter_.shift_rate(t); }
  double phase(double t) const override { return drive_->phase(t); }
  double reach() const override { return drive_->reach() + jitter_.reach(); }
  double speed_range() const override { return drive_->speed_range() + jitter_.rate_range(); }
  double apogee_phase() const override { return drive_->apogee_phase(); }
  double period() const override { return drive_->period(); }
  double acceleration_bound() const override { return drive_->acceleration_bound() + jitter_.bound(); }
  double next_break(double t) const override { return drive_->next_break(t); }

  void set_epoch(double epoch) override { jitter_.set_epoch(epoch); }
  double lab_shift(double t) const override { return jitter_.shift(t); }
  double lab_shift_rate(double t) const override { return jitter_.shift_rate(t); }
  const WallLaw& drive() const override { return *drive_; }
  double search_span() const override { return drive_->period(); }
  const Jitter& jitter() const { return jitter_; }

  // The drive's rule, in the cell's frame.
  void apply(Vec3& v, double t, Side side, Rng& rng) const override;

 private:
  double search(double z, double vz, double gz, double t, double horizon, Side side) const override;
  std::unique_ptr<WallLaw> drive_;
  Jitter jitter_;
};

}  // namespace sim
