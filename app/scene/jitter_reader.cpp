#include "app/scene/jitter_reader.h"

#include <cmath>

namespace app {
namespace {

constexpr double kInf = sim::kInf;
// A band's seed where it gives none: the gas's, mixed, so that the tones' draws are not the gas's.
constexpr uint64_t kBandSeedMix = 0x9e3779b97f4a7c15ull;

// What a band draws its tones from (a scene's seeds are at most INT64_MAX, and so is this).
uint64_t band_seed(const JitterEntry& j, uint64_t gas_seed) {
  return j.seed.value_or((gas_seed ^ kBandSeedMix) & static_cast<uint64_t>(INT64_MAX));
}

const char* kToneKeys = "a tone entry (amplitude, frequency, phase)";
const char* kBandKeys = "a band entry (rms, band, tones, seed)";

// band = [f_lo, f_hi], 0 < f_lo < f_hi.
void read_band(Section& e, JitterEntry& j) {
  const toml::node* n = e.get("band");
  if (!n) e.fail("rms", "a band entry needs band = [f_lo, f_hi] beside rms");
  const toml::array* a = n->as_array();
  if (!a || a->size() != 2 || !(*a)[0].is_number() || !(*a)[1].is_number())
    e.fail("band", "expected [f_lo, f_hi], two frequencies in cycles per unit time");
  j.f_lo = (*a)[0].value<double>().value(), j.f_hi = (*a)[1].value<double>().value();
  if (!(j.f_lo > 0.0 && j.f_hi > j.f_lo && std::isfinite(j.f_hi)))
    e.fail("band", "must be [f_lo, f_hi] with 0 < f_lo < f_hi, finite");
}

JitterEntry read_entry(Section& e) {
  JitterEntry j;
  j.band = e.has("rms") || e.has("band");
  if (j.band) {
    for (const char* k : {"amplitude", "frequency", "phase"}) e.applies_not(k, std::string("applies to ") + kToneKeys + ", not to " + kBandKeys);
    if (!e.has("rms")) e.fail("band", "a band entry needs rms, its RMS acceleration, beside band");
    j.rms = e.number("rms", 0.0, {0.0, kInf, true, true});
    read_band(e, j);
    j.tones = static_cast<int>(e.integer("tones", 64, 1, kMaxJitterTones));
    if (e.has("seed")) j.seed = static_cast<uint64_t>(e.integer("seed", 1, 0, INT64_MAX));
  } else {
    for (const char* k : {"tones", "seed"}) e.applies_not(k, std::string("applies to ") + kBandKeys + ", not to " + kToneKeys);
    if (!e.has("amplitude")) e.fail("frequency", "a tone entry needs amplitude (or give rms and band for a random band)");
    if (!e.has("frequency")) e.fail("amplitude", "a tone entry needs frequency, in cycles per unit time");
    j.tone.amplitude = e.number("amplitude", 0.0, {0.0, kInf, true, true});
    j.tone.frequency = e.number("frequency", 1.0, {0.0, kInf, true, true});
    j.tone.phase = e.number("phase", 0.0, {-kInf, kInf, true, true});
  }
  return j;
}

}  // namespace

std::vector<JitterEntry> read_jitter(Section& gravity) {
  std::vector<JitterEntry> out;
  for (Section* e : gravity.tables("jitter")) out.push_back(read_entry(*e));
  return out;
}

void resolve_band_seeds(std::vector<JitterEntry>& entries, uint64_t gas_seed) {
  for (JitterEntry& j : entries)
    if (j.band) j.seed = band_seed(j, gas_seed);
}

std::vector<sim::Tone> jitter_tones(const std::vector<JitterEntry>& entries, uint64_t gas_seed) {
  std::vector<sim::Tone> tones;
  for (const JitterEntry& j : entries) {
    if (!j.band) {
      tones.push_back(j.tone);
      continue;
    }
    const auto drawn = sim::band_limited(j.rms, j.f_lo, j.f_hi, j.tones, band_seed(j, gas_seed));
    tones.insert(tones.end(), drawn.begin(), drawn.end());
  }
  return tones;
}

void add_jitter(toml::table& t, const std::vector<JitterEntry>& entries, uint64_t gas_seed) {
  if (entries.empty()) return;
  toml::array a;
  for (const JitterEntry& j : entries) {
    if (j.band) {
      const auto seed = static_cast<int64_t>(band_seed(j, gas_seed));
      a.push_back(toml::table{{"rms", j.rms}, {"band", toml::array{j.f_lo, j.f_hi}}, {"tones", j.tones}, {"seed", seed}});
    } else {
      a.push_back(toml::table{{"amplitude", j.tone.amplitude}, {"frequency", j.tone.frequency}, {"phase", j.tone.phase}});
    }
  }
  if (!t.contains("gravity")) t.insert("gravity", toml::table{});
  t["gravity"].as_table()->insert("jitter", a);
}

}  // namespace app
