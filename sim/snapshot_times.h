// Snapshot times that cannot lock to the drive. Snapshots every dt sample the drive at the phases
// k dt/T mod 1: when dt/T = p/q they see only q phases, and time averages miss what happens
// between them (the saw-tooth's speed jumps; the cell-frame flux then does not vanish at the
// walls). The default dt is T/(9 + φ′), φ′ = (√5 − 1)/2: dt/T = [0; 9, 1, 1, 1, ...] is as badly
// approximable by fractions as a number can be, so the phases fill [0, 1) evenly at every length.
#pragma once

#include <cstdint>
#include <optional>

namespace sim {

// Snapshots per drive period by default: 9 + φ′ = 9.618..., about the paper's 10.
inline constexpr double kSnapshotsPerPeriod = 9.0 + 0.6180339887498949;

// The default time between snapshots for a drive of this period: period / (9 + φ′).
inline double default_snapshot_dt(double period) {
  return period / kSnapshotsPerPeriod;
}

struct Fraction {
  int64_t p = 0, q = 1;
};

// dt/period as p/q when the snapshots are locked to q phases of the drive: q <= max_q and
// |q dt/period - p| < drift, i.e. the phases drift by less than one gap 1/q in 1/drift snapshots
// (1e-4: ten thousand, ten times the paper's thousand). The smallest such q (a convergent of the
// continued fraction of dt/period), or nothing.
std::optional<Fraction> locked_fraction(double dt, double period, int64_t max_q = 1000,
                                        double drift = 1e-4);

}  // namespace sim
