// A small, fully specified random generator (xoshiro256**), so that a seed gives the same
// numbers on every platform and the state can be saved and restored.
#pragma once

#include <array>
#include <cstdint>

namespace sim {

class Rng {
 public:
  explicit Rng(uint64_t seed);

  uint64_t next_u64();
  // Uniform in [0, 1).
  double uniform();
  // Standard normal (Box-Muller; each call draws two uniforms and keeps the spare).
  double normal();

  std::array<uint64_t, 4> state() const { return s_; }
  // Everything the next numbers depend on (the spare normal included), and back.
  std::array<uint64_t, 6> save() const;
  void restore(const std::array<uint64_t, 6>& saved);

 private:
  std::array<uint64_t, 4> s_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace sim
