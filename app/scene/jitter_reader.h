// [[gravity.jitter]]: the residual acceleration of a low-gravity platform (sim/jitter.h), as
// entries of a cell's [gravity], each a tone (amplitude, frequency, phase) or a random band-limited
// signal (rms, band = [f_lo, f_hi], tones, seed), summed. The resolved scene writes each entry back
// with every key, a band's seed included, so that it gives the same tones again.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>
#include <toml++/toml.h>

#include "app/scene/param_reader.h"
#include "sim/jitter.h"
#include "sim/types.h"

namespace app {

struct JitterEntry {
  bool band = false;
  sim::Tone tone;  // a tone
  double rms = 0.0, f_lo = 0.0, f_hi = 0.0;  // a band: its RMS acceleration and its frequencies
  int tones = 64;
  std::optional<uint64_t> seed;  // none: from the gas's seed
  bool operator==(const JitterEntry&) const = default;
};

// Most tones a band may have.
inline constexpr int kMaxJitterTones = 4096;

// The entries of [[gravity.jitter]] (none if absent), each key checked.
std::vector<JitterEntry> read_jitter(Section& gravity);
// Each band's seed made explicit: the gas's, mixed, where it gives none (so that a scene and its
// resolved text, which writes the seed, hold the same entries).
void resolve_band_seeds(std::vector<JitterEntry>& entries, uint64_t gas_seed);
// Their tones: a band's drawn from its seed, or from the gas's seed where it gives none.
std::vector<sim::Tone> jitter_tones(const std::vector<JitterEntry>& entries, uint64_t gas_seed);
// The resolved entries, in [gravity] (made if there is none).
void add_jitter(toml::table& t, const std::vector<JitterEntry>& entries, uint64_t gas_seed);

}  // namespace app
