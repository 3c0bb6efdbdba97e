// How many effectively independent samples a correlated series holds: its integrated
// autocorrelation time, by Geyer's initial monotone sequence (C. J. Geyer, Stat. Sci. 7, 473
// (1992)): the autocovariances summed in pairs, Gamma_k = gamma(2k) + gamma(2k + 1), while they
// are positive, each held at most the one before. (Sokal's automatic windowing, which stops at
// the first lag M >= 6 tau(M), was tried first: on a dense gas, whose fast local correlation
// hides a slow mode of the heap, it closed early and gave twice the effective samples this does,
// tests/app/control/test_warmup.cpp.) With two additions the verdict needs (sim/convergence.h):
// - the series of a run's windows are pooled: each is centred on its own mean (so a window's
//   offset is not taken for correlation) and their autocovariances are summed, so that tau comes
//   from the whole run while the windows' means stay the windows' own;
// - long correlations are found on coarser series: where the window does not close within
//   kMaxLag lags (the pairs still positive), consecutive pairs are averaged and the search goes
//   on there. The error of the
//   mean is the same at every level (Var(mean) = 2 tau_b Gamma_b(0) / n_b), so tau in samples is
//   tau_b b Gamma_b(0) / Gamma(0), at a cost of at most 2 kMaxLag operations per sample.
// And the drive's periodic part is taken out first (remove_phase_mean): a bin's density
// oscillates with the drive, and that oscillation, seen through snapshots that sweep the phase,
// would read as a correlation that never decays, while it averages out of a window's mean.
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace sim {

// Lags searched at one level before the series is coarsened.
inline constexpr int kMaxLag = 63;

struct IntegratedTime {
  // tau_int = 1/2 + sum_{t>=1} rho(t) in samples (1/2 for independent ones), at least 1/2.
  double tau = std::numeric_limits<double>::quiet_NaN();
  // Its standard error by Sokal's formula for a sum over lags 0..M: tau sqrt(2 (2M + 1) / n).
  double tau_error = std::numeric_limits<double>::quiet_NaN();
  int64_t window = 0;      // M: the last lag summed, in samples of the level it closed at
  int64_t coarsening = 1;  // samples per block at that level
  // The window never closed (the series is too short for its correlation: tau is then a lower
  // bound), or the estimate's own error is over max_relative_error of it.
  bool uncertain = true;
  // Effectively independent samples in n of them: n / (2 tau), at most n.
  double effective(int64_t n) const;
};

// tau of the pooled series.
IntegratedTime integrated_time(std::span<const std::span<const double>> windows,
                               double max_relative_error = 0.2);
IntegratedTime integrated_time(std::span<const double> series, double max_relative_error = 0.2);

// Takes out of x the mean of x at each drive phase: phases in [0, 1) cut into `bins` bins, each
// sample less its bin's mean over the whole series, plus the series' mean (so the mean stays).
// Bins with no sample are left alone; bins < 2 changes nothing.
void remove_phase_mean(std::span<double> x, std::span<const double> phase, int bins);

}  // namespace sim
