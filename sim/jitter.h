// g-jitter: the residual acceleration of a low-gravity platform, j(t) = sum_k a_k sin(w_k t + p_k)
// along the cell's axis, on top of constant gravity. A uniform acceleration moves every ball
// alike, so the kernel works in the frame that falls with it: there flights stay the parabolas of
// constant gravity, ball-ball times stay exact, and only the walls move by -d(t) more, where
// d'' = j (the bounded solution, d = -sum a_k / w_k^2 sin(w_k t + p_k)). Heights and speeds are
// brought back to the cell's frame by adding d and d'. A random band-limited signal is a sum of
// many tones with random phases (Rice's representation): its RMS and band are exact, its values
// are Gaussian only as the number of tones grows (excess kurtosis -1.5 / tones).
#pragma once

#include <cstdint>
#include <vector>

namespace sim {

struct Tone {
  double amplitude = 0.0;  // of the acceleration
  double frequency = 1.0;  // cycles per unit time
  double phase = 0.0;      // radians, at absolute time 0
  bool operator==(const Tone&) const = default;
};

// `count` tones of equal amplitude rms sqrt(2 / count), one at a random frequency in each of
// `count` equal parts of [f_lo, f_hi] (so no two share one and the sum never repeats), with
// random phases; the same seed gives the same tones on every machine.
std::vector<Tone> band_limited(double rms, double f_lo, double f_hi, int count, uint64_t seed);
// Throws std::invalid_argument for a tone with a negative or non-finite amplitude, a frequency
// not positive and finite, or a non-finite phase.
void check_tones(const std::vector<Tone>& tones);

class Jitter {
 public:
  explicit Jitter(std::vector<Tone> tones);

  // Local time 0 is absolute time `epoch`: the phases are taken there once, so that evaluations
  // see small arguments.
  void set_epoch(double epoch);

  double acceleration(double t) const;  // j(t)
  double shift(double t) const;         // d(t), d'' = j
  double shift_rate(double t) const;    // d'(t)
  void shift_and_rate(double t, double& d, double& v) const;  // both at once (one angle per tone)
  double bound() const { return bound_; }            // max |j| <= sum |a_k|
  double reach() const { return reach_; }            // max |d| <= sum |a_k| / w_k^2
  double rate_range() const { return rate_range_; }  // max d' - min d' <= 2 sum |a_k| / w_k
  const std::vector<Tone>& tones() const { return tones_; }

 private:
  std::vector<Tone> tones_;
  std::vector<double> omega_, start_;  // angular frequencies; phases at local time 0
  double bound_ = 0.0, reach_ = 0.0, rate_range_ = 0.0;
};

}  // namespace sim
