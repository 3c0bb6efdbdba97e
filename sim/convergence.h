// Is the gas steady? The test behind `run.until_converged`, the `steady` attribute of /stats and
// what `vibrobox stats` and a sweep's manifest.json say (scenes/README.md, "Statistics").
//
// A verdict that cannot pass on too little data: the window means of n, T+ and T- must agree
// over all the windows (a chi^2 about their weighted mean, with errors that account for the
// correlation of successive snapshots through each series' integrated autocorrelation time),
// each window must hold enough effectively independent samples, the data must span enough
// collisions per ball, and all of it must hold at several successive lengths of the run. A
// verdict that fails says which checks failed and how long a run would pass. The maths here are pure functions, each tested on hand-made
// inputs; StatsAccumulator::check (sim/stats.h) feeds them a run's snapshots.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "sim/autocorrelation.h"

namespace sim {

class StatsAccumulator;

// Upper point of chi^2 with k degrees of freedom where a normal's upper point is z (Wilson-
// Hilferty: within 1% for k >= 1 at 1%, for k >= 10 at 0.1%); the upper 1% point.
double chi2_upper(int k, double z);
double chi2_upper_1pc(int k);

// The limit of a quantity's trend RMS over `terms` bins: the threshold, tightened to the RMS a
// steady run exceeds in 0.1% of runs (sqrt of chi^2_terms's upper 0.1% point over terms) where
// there are bins enough for that, but never below trend_share of the threshold.
double trend_limit(int terms, double threshold, double trend_share);

// chi^2 of window means about their error-weighted mean, with windows - 1 degrees of freedom:
// sum_w (x_w - xbar)^2 / s_w^2, xbar = sum_w (x_w / s_w^2) / sum_w (1 / s_w^2). NaN unless there
// are at least two windows, every mean is finite and every error finite and positive.
double window_chi2(std::span<const double> means, std::span<const double> errors);

// The trend of window means: the error-weighted least-squares slope of x_w against w over its
// error, squared (a chi^2 of one degree of freedom; a drift that goes one way over the windows
// shows here more than in window_chi2, which spreads it over windows - 1 degrees). NaN as there.
double window_trend(std::span<const double> means, std::span<const double> errors);

// RMS of many terms' chi^2, each with dof degrees of freedom: sqrt(mean chi^2 / dof); about 1
// when the windows agree within their errors, more when they do not. Non-finite terms are left
// out; NaN if none is left.
double rms_per_dof(std::span<const double> chi2, int dof);

// The p-quantile by nearest rank: the smallest value with at least a fraction p of the values at
// or below it (NaN of nothing). The effective samples of a run: over its windows, the smallest
// p-quantile of their series' effective samples (0 where a window has none).
double quantile(std::vector<double> x, double p);
double effective_samples(const std::vector<std::vector<double>>& per_window, double p);

// What a verdict asks for. The defaults are the project's (scenes/README.md, "Statistics").
struct ConvergenceCriteria {
  double threshold = 1.5;               // the convergence number must be below this
  // The least share of the threshold a trend's RMS is held to (trend_limit): a drift one way
  // concentrates in the trend's one degree of freedom; the steady runs measured give trends of
  // at most 1.16, fig4.toml at its suggested length 1.38 (scenes/README.md, "How often it errs").
  double trend_share = 0.95;
  double min_effective_samples = 100;   // in every window
  double min_collisions_per_ball = 50;  // ball-ball collisions per ball, first to last snapshot
  int checks = 3;                       // the verdict holds at this many lengths of the run:
  double check_spacing = 0.1;           // all the snapshots, 10% fewer, 20% fewer
  double effective_quantile = 0.1;      // ... in 90% of the series (n, T+, T- of each bin)
  double max_relative_error = 0.2;      // a series' tau is uncertain when its error is over this
  int phase_bins = 16;                  // the drive-phase part taken out before tau is measured
  double min_count = 30;  // a bin's term counts when every window saw this many balls there
};

// One term of the verdict (n, T+ or T- in one bin) over a run's windows: each window's mean and
// error, from one tau_int pooled over the windows (sim/autocorrelation.h).
struct TermWindows {
  std::vector<double> mean, error, effective;  // per window; effective = its samples / (2 tau)
  double tau = std::numeric_limits<double>::quiet_NaN();  // in samples
  bool uncertain = true;
};
// From the term's values over the run (raw) and the same less their drive-phase part (residual),
// with windows [starts[w], starts[w + 1]). A window's mean is raw's; its error^2 is the residual's
// variance x 2 tau / samples, plus the phase part's variance / samples (what an uneven sampling of
// the phases adds).
TermWindows term_windows(std::span<const double> raw, std::span<const double> residual,
                         std::span<const int> starts, const ConvergenceCriteria& criteria);

// One length of the run, judged.
struct ConvergenceCheck {
  int64_t samples = 0;  // snapshots, from the first
  // The convergence number: the largest, over n, T+ and T-, of rms_per_dof over the bins of
  // their windows' scatter (window_chi2) and of their trend (window_trend), the trend's scaled
  // by threshold / trend_limit (so that it fails where it passes its own limit).
  double number = std::numeric_limits<double>::quiet_NaN();
  std::string worst;  // which of them it is, e.g. "trend of T_plus"
  // Effectively independent samples per window (effective_samples(): the quantile over the
  // series, the smallest window): each series' window length over 2 tau_int.
  double effective_samples = 0.0;
  double unresolved = 0.0;  // the fraction of the series whose tau_int is uncertain
  // tau_int (in snapshots) of the series at the quantile: the one effective_samples comes from.
  double tau_int = std::numeric_limits<double>::quiet_NaN();
  double collisions_per_ball = 0.0;  // first to last snapshot
  int terms = 0;                     // (bin, quantity) terms in the number
  bool passes(const ConvergenceCriteria& c) const;
};

// A check's number, effective samples, unresolved fraction and tau from its terms: terms[q] are
// quantity q's (names[q] names it in `worst`), every window of each holding min_count balls.
void judge(const std::vector<std::vector<TermWindows>>& terms, const std::vector<std::string>& names,
           const ConvergenceCriteria& criteria, ConvergenceCheck& out);

// The lengths a verdict is checked at, longest first: samples, then criteria.check_spacing of
// them fewer each time, criteria.checks in all (fewer when the run is too short to cut).
std::vector<int64_t> check_lengths(int64_t samples, const ConvergenceCriteria& criteria);

// The verdict of a run: its check over all the snapshots, and steady when every check passes.
struct SteadyVerdict {
  ConvergenceCheck whole;
  int held = 0;  // successive checks that passed, from the whole run back
  bool steady = false;
  // The convergence number of the first check that failed on it (NaN if none did).
  double failed_number = std::numeric_limits<double>::quiet_NaN();
  // Not steady: the collisions per ball (after the warm-up) at which the effective samples and
  // the collisions per ball of every check would pass, from the measured tau_int (effective
  // samples grow as the run); NaN when steady or unknown.
  double suggested_collisions_per_ball = std::numeric_limits<double>::quiet_NaN();
};

// tau_int of a check in collisions per ball (snapshots are collisions_per_ball / (samples - 1)
// apart); NaN where unknown.
double tau_in_collisions_per_ball(const ConvergenceCheck& check);

// The verdict of a run of `samples` snapshots: check(m) of each of check_lengths, longest first,
// until one fails; steady when all pass; with its suggested length.
SteadyVerdict judge_lengths(int64_t samples, const ConvergenceCriteria& criteria,
                            const std::function<ConvergenceCheck(int64_t)>& check);

// That length: the whole run scaled so that its shortest check holds min_effective_samples and
// min_collisions_per_ball, times 1.25 (1 + 2 u) with u the fraction of uncertain series, rounded
// up to two significant digits; NaN when steady or when the run has no effective samples. A
// check that failed on its convergence number x asks for (x / (0.8 threshold))^2 times the run
// too: a transient that is over weighs as 1 / sqrt(length) against the errors.
double suggested_length(const SteadyVerdict& verdict, const ConvergenceCriteria& criteria);

// One line saying what the verdict found. Steady: "steady: convergence 1.12 < 1.5, 240 effective
// samples per window (>= 100; tau_int 0.52 collisions per ball, 3% of series uncertain), 312
// collisions per ball (>= 50), held at 3 of 3 checks". Not steady: the failed checks first, each
// with its value and limit, then those that passed, then what to do ("about 3400 collisions per
// ball for 100 effective samples per window: --set run.collisions_per_ball=3400, or
// run.until_converged"; a convergence number over the threshold: the gas was still changing).
std::string describe(const SteadyVerdict& verdict, const ConvergenceCriteria& criteria);

// Watches a run's statistics for run.until_converged: steady() after each chunk of the run says
// whether to stop. The verdict costs a pass over every snapshot, so it is judged only once the
// snapshots have grown by `growth` since the last time it was (the run stops at most that much
// later than it could have), and not at all while the shortest check has too few collisions per
// ball or snapshots. A verdict that fails for too few effective samples or collisions per ball
// sets how far the run must grow before the next (at 90% of the length they ask for: the run grows
// to what its measured tau_int says it needs, without a verdict at every 10% on the way).
// Construct it when the run, or the resumed part of it, begins, with the `skip_until` a
// checkpoint kept: it takes the snapshots so far as those of the chunk before, so a resumed run
// stops where the uninterrupted one did (checkpoints fall between chunks).
class ConvergenceWatch {
 public:
  ConvergenceWatch(const StatsAccumulator& stats, ConvergenceCriteria criteria,
                   double growth = 0.1, int64_t skip_until = 0);
  bool steady();
  const SteadyVerdict& last() const { return last_; }
  // Snapshots below which no verdict is judged (0: none); for checkpoints.
  int64_t skip_until() const { return skip_until_; }

 private:
  const StatsAccumulator& stats_;
  ConvergenceCriteria criteria_;
  double growth_;
  int64_t previous_;  // snapshots at the chunk before
  int64_t skip_until_;
  SteadyVerdict last_;
};

}  // namespace sim
