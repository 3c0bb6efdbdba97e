// Mean and statistical error of a correlated time series, from block averages: the series is cut
// into equal consecutive blocks, long against its correlation time, whose means are independent.
#pragma once

#include <cmath>
#include <vector>

namespace sim {

struct Estimate {
  double mean = 0.0;
  double error = 0.0;  // standard error of the mean
};

inline Estimate block_estimate(const std::vector<double>& series, int blocks) {
  Estimate out;
  const size_t per = blocks > 0 ? series.size() / blocks : 0;
  if (per == 0 || blocks < 2) return out;
  std::vector<double> means(blocks, 0.0);
  for (int b = 0; b < blocks; ++b) {
    for (size_t k = 0; k < per; ++k) means[b] += series[b * per + k];
    means[b] /= static_cast<double>(per);
    out.mean += means[b] / blocks;
  }
  double var = 0.0;
  for (double m : means) var += (m - out.mean) * (m - out.mean);
  out.error = std::sqrt(var / (blocks - 1) / blocks);
  return out;
}

}  // namespace sim
