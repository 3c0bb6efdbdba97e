// The paper's statistics (PHYSICS.md, "Observables"): per-bin profiles along the cell-frame z and
// local velocity pdfs, for 4 windows of equal time and the whole run, with block errors; and the
// same resolved by drive phase. A frame subscriber: it keeps compact per-snapshot sums, so windows
// are exact in time and the steady verdict (sim/convergence.h) can be asked for at any moment of
// the run, and for any first part of it.
#pragma once

#include <array>
#include <functional>
#include <span>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "sim/checkpoint.h"
#include "sim/convergence.h"
#include "sim/frame.h"

namespace sim {

struct StatsConfig {
  double height = 60.0;        // Lz: bins cover the ball centres' range [0.5, Lz - 0.5]
  int bins = 59;
  std::vector<double> pdf_z;   // cell-frame positions of the local pdfs (empty: no pdfs)
  int pdf_bins = 100;          // speed bins over [-pdf_vmax, pdf_vmax]
  double pdf_vmax = 5.0;
  bool cell_frame = false;     // velocities vz - ds/dt instead of lab-frame vz
  int windows = 4;
  int blocks = 10;             // blocks per window for the errors
  // The snapshots come at times the gas does not choose (run.sampling = "time"): the flux's
  // error is then drawn from the sums Q it is the time derivative of and from the remainder of
  // the sampling rule, less what the drive does at each phase (sim/stats.cpp, flux_error),
  // instead of its blocks, which overstate it 2.6 to 5.4 times in a heap. Snapshots every k
  // collisions come where the gas collides most, and a phase of the drive as often as the gas
  // collides there: what the drive does at a phase is noise then, and the flux keeps its block
  // error (1.0 to 1.06 times the spread of 6 runs at the walls and in a heap).
  bool time_sampling = false;
  int phase_bins = 0;          // 0: no phase-resolved statistics
  ConvergenceCriteria convergence;  // what the steady verdict asks for
  // Rough gases: the moment of inertia I / (m D^2) (sim/rough.h); 0 for a smooth gas, which has
  // no rotational statistics. With I > 0 the frames carry angular velocities, and the profiles
  // add the rotational temperatures (rough_profile_names) and the pdfs that of omega_x.
  double inertia = 0.0;
};

// The profile names, as in the data file.
inline const std::vector<std::string>& profile_names() {
  static const std::vector<std::string> names = {
      "n", "N_plus", "N_minus", "F_plus", "F_minus", "P_plus", "P_minus",
      "T_plus", "T_minus", "Vz_mean", "Tx", "Ty", "Tz", "flux"};
  return names;
}

// Rough gases add these (PHYSICS.md's units, m = 1): the rotational temperature per axis,
// Trot_a = <I w_a^2>, its mean over the axes T_rot and over the balls moving up (T_rot_plus) or
// down (T_rot_minus) only, the translational temperature T_tr = (Tx + Ty + Tz) / 3, and their
// ratio R = T_rot / T_tr.
inline const std::vector<std::string>& rough_profile_names() {
  static const std::vector<std::string> names = {
      "Trot_x", "Trot_y", "Trot_z", "T_rot", "T_rot_plus", "T_rot_minus", "T_tr", "R"};
  return names;
}

// rows x cols values with their errors (NaN where undefined, e.g. T_plus of an empty bin).
struct Table {
  int rows = 0, cols = 0;
  std::vector<double> value, error;
  double at(int r, int c) const { return value[r * cols + c]; }
  double err(int r, int c) const { return error[r * cols + c]; }
};

// pdfs of one velocity component: value and raw count [rows][positions][speed bins], and the
// balls outside the speed range, overflow [rows][positions][2] (0: below -vmax, 1: at or above
// vmax). value = count / (all the balls at that row and position, overflow included, x dv): the
// true density, whose sum times dv is 1 minus the overflow fraction.
struct PdfTable {
  int rows = 0, positions = 0, bins = 0;
  std::vector<double> z, v;  // bin centres of the positions and of the speeds
  std::vector<double> value, count, overflow;
  double at(int r, int p, int b) const { return value[(r * positions + p) * bins + b]; }
  double counts(int r, int p, int b) const { return count[(r * positions + p) * bins + b]; }
  double outside(int r, int p, int side) const { return overflow[(r * positions + p) * 2 + side]; }
  // The fraction of the balls at row r and position p outside the range (0 when none at all).
  double overflow_fraction(int r, int p) const;
};

struct StatsResult {
  std::vector<double> z, z_pair;     // bin centres and pair centres (cell frame)
  std::vector<double> window_edges;  // windows + 1 absolute times
  std::map<std::string, Table> profiles, pairs;  // rows: the windows, then the whole run
  std::array<PdfTable, 3> pdf;                   // vz, vx, vy
  // Rough gases: omega_x at pdf_z, over [-w, w] with w = pdf_vmax / sqrt(I) (the span of the
  // velocities at equal temperature), in bins of the velocities' width.
  PdfTable pdf_wx;
  uint64_t samples = 0;
  double convergence = 0.0;      // the convergence number of the whole run (sim/convergence.h)
  SteadyVerdict verdict;         // steady or not, and what it was judged on
  ConvergenceCriteria criteria;  // what the verdict asked for
  bool verdict_known = true;     // false: read from a file of an older vibrobox, which had none
  // Phase-resolved: rows are phase bins over the whole run.
  std::vector<double> phase;
  std::map<std::string, Table> phase_profiles;
  PdfTable phase_pdf_vz;
};

class StatsAccumulator {
 public:
  explicit StatsAccumulator(StatsConfig config);

  void add(const Frame& frame);        // a snapshot for the windowed statistics
  void add_phase(const Frame& frame);  // a snapshot for the phase-resolved statistics
  StatsResult result() const;
  uint64_t samples() const { return times_.size(); }
  bool rough() const { return config_.inertia > 0.0; }
  // The profiles this accumulator fills: profile_names(), and rough_profile_names() if rough.
  std::vector<std::string> names() const;
  // The first `samples` snapshots judged (windows of equal time over them), and the verdict of
  // the whole run: result().verdict, without the rest of the result.
  ConvergenceCheck check(int64_t samples, const ConvergenceCriteria& criteria) const;
  SteadyVerdict verdict(const ConvergenceCriteria& criteria) const;
  // Ball-ball collisions per ball from the first snapshot to snapshot `samples`.
  double collisions_per_ball(int64_t samples) const;
  const StatsConfig& config() const { return config_; }

  // Every snapshot's sums as they are, and back (into an accumulator of the same config).
  void save(Checkpoint& c, const std::string& prefix) const;
  void restore(const Checkpoint& c, const std::string& prefix);

 private:
  // Per-bin sums of one or many snapshots.
  // A smooth gas keeps kSums of them; a rough one also the rotational energies I w_a^2 per axis
  // and I w^2 of the balls moving up and down: kRoughSums.
  enum Sum { kN, kNp, kNm, kFp, kFm, kPp, kPm, kX2, kY2, kSums,
             kWx2 = kSums, kWy2, kWz2, kWp2, kWm2, kRoughSums };
  using Sums = std::vector<double>;  // sums_ * bins

  int bin_of(double z_cell) const;
  // heights: per bin, the sum of z' - z_lo(b) (snapshot_heights_), or none.
  void accumulate(const Frame& f, Sums& sums, std::vector<uint32_t>* pdf_entries,
                  std::vector<double>* pdf_counts, std::vector<double>* pdf_overflow,
                  std::vector<double>* heights) const;
  std::vector<int> window_starts(size_t samples) const;  // of the first `samples` snapshots
  // The terms of the steady verdict over the first m snapshots, windows starting at `first`:
  // n, T+ and T- of each bin that saw min_count balls in every window (sim/convergence.h).
  std::vector<std::vector<TermWindows>> term_windows_of(int64_t m, const std::vector<int>& first,
                                                        const ConvergenceCriteria& criteria) const;

 public:
  // Each term of the verdict over the first m snapshots, as the verdict sees it: its quantity (0
  // n, 1 T_plus, 2 T_minus), bin, values (raw), the same less the drive-phase part (residual)
  // and the windows' starts (windows + 1 of them). For independent checks of the verdict.
  using TermVisitor = std::function<void(int quantity, int bin, std::span<const double> raw,
                                         std::span<const double> residual, const std::vector<int>& starts)>;
  void for_each_term(int64_t m, const ConvergenceCriteria& criteria, const TermVisitor& visit) const;

 private:
  void visit_terms(int64_t m, const std::vector<int>& first, const ConvergenceCriteria& criteria,
                   const TermVisitor& visit) const;
  std::pair<int, int> row_span(const std::vector<int>& first, int row) const;
  void fill_profiles(StatsResult& out, int row, int first, int last) const;
  void fill_pdfs(StatsResult& out, const std::vector<int>& first) const;
  void fill_phase(StatsResult& out) const;

  StatsConfig config_;
  int sums_ = kSums;          // sums per bin: kSums, or kRoughSums for a rough gas
  // Rough: omega_x in wx_bins_ bins over [-w, w], w = pdf_vmax / sqrt(I) (bins of the
  // velocities' width); wx_scale_ = wx_bins_ / 2w.
  int wx_bins_ = 0;
  double wx_scale_ = 0.0;
  std::vector<int> pdf_bin_;  // raw bin of each pdf position
  std::vector<double> times_;
  std::vector<uint64_t> collisions_;  // ball-ball collisions so far, at each snapshot
  std::vector<Sums> snapshot_sums_;
  // Per snapshot and bin b, the sum of z' - z_lo(b) over its balls (z_lo(b) = 0.5 + b dz, the
  // floor of the bin): with the counts above it, Q_b = dz (balls above b) + that sum, of which
  // the cell-frame flux in b is the time derivative; the flux's error is drawn from it.
  std::vector<std::vector<double>> snapshot_heights_;
  // The drive at each snapshot: its phase (the verdict takes the drive's part out of its series
  // by it), the wall's offset s and speed ds/dt (the flux's error again: what the drive does at
  // each phase is no noise).
  std::vector<double> phases_, wall_offsets_, wall_speeds_;
  // Packed (component, position, speed bin); component + 3 and bin 0 or 1 for an overflow.
  std::vector<std::vector<uint32_t>> snapshot_pdf_;
  std::vector<Sums> phase_sums_;
  std::vector<double> phase_pdf_;  // [phase][position][bin] counts of vz
  std::vector<double> phase_overflow_;  // [phase][position][2] vz outside the range
  std::vector<uint64_t> phase_samples_;
};

// Quantity `name` at one bin from summed sums over m snapshots (NaN where undefined). The rough
// profiles read the rotational sums, which only a rough accumulator keeps.
double profile_value(const std::string& name, const double* sums, int stride, double m);

}  // namespace sim
