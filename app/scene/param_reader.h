// Reading a scene's TOML through one accessor (after pbrt's ParameterDictionary): every lookup
// states the key's type, default and allowed range, records the key as known, and every error
// names the place (file:line:column), the key, the value and what is allowed. Keys nobody asked
// for are reported by report_unused(), with the nearest known key as a suggestion.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <list>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <toml++/toml.h>
#include <vector>

namespace app {

class SceneError : public std::runtime_error {
 public:
  SceneError(const toml::source_region& where, const std::string& message);
  explicit SceneError(const std::string& message) : std::runtime_error(message) {}
};

// "file:line:column" of a TOML node, or the file alone where no position is known.
std::string describe(const toml::source_region& where, const std::string& fallback_file);

// Closed or open bounds of an allowed interval; the text says it as a person would.
struct Range {
  double lo, hi;
  bool lo_open = false, hi_open = false;
  bool contains(double x) const;
  std::string text() const;
};

class Section {
 public:
  // path: the dotted name of this table ("" for the root, "gas", "cell.2.gas").
  Section(const toml::table* table, std::string path, std::string file);
  // Keys missing here are looked up in base (a cell's [gas] falls back on the scene's [gas]).
  void set_fallback(Section* base) { fallback_ = base; }

  // Values set on the command line have no place in a file: errors about them name the --set.
  void set_origins(std::shared_ptr<const std::map<std::string, std::string>> origins) {
    origins_ = std::move(origins);
  }

  bool has(const std::string& key) const;  // here or in the fallback
  // Whether the key's value comes from a --set (here, or in the fallback it is read from).
  bool from_set(const std::string& key) const;
  double number(const std::string& key, double fallback, const Range& range);
  std::optional<double> optional_number(const std::string& key, const Range& range);
  // hi_because: what sets hi, when another key does ("the most that fit in cell.size = ...").
  // A bound of 2^53 or more is none a person would meet: the range is said as "≥ lo".
  int64_t integer(const std::string& key, int64_t fallback, int64_t lo, int64_t hi,
                  const std::string& hi_because = "");
  std::optional<int64_t> optional_integer(const std::string& key, int64_t lo, int64_t hi,
                                          const std::string& hi_because = "");
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key, const std::string& fallback);
  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& allowed);
  std::array<double, 3> vec3(const std::string& key, const std::array<double, 3>& fallback,
                             const Range& range);
  // A sub-table (absent: an empty section). Its unused keys are reported with this one's.
  Section& table(const std::string& key);

  // The tables of an array of tables ([[key]]); absent: none.
  std::vector<Section*> tables(const std::string& key);

  // A key this scene's choices leave without effect (drive.T0 with a saw-tooth): not read, and if
  // no one reads it (here or through a fallback), report_unused says why, e.g. "applies to
  // law = \"thermal\" only".
  void applies_not(const std::string& key, const std::string& why);

  // Throws SceneError for the first key of this table (or of a sub-table) nobody looked up: an
  // inapplicable key with its reason, an unknown one with the nearest known key.
  void report_unused() const;
  // An error about a key of this section, located at its value.
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  // The same text without throwing (for a warning): "place: key = value: message".
  std::string located(const std::string& key, const std::string& message) const;

  const std::string& path() const { return path_; }
  // For keys read by hand (arrays of numbers): the table, and marking the key as known.
  const toml::table& raw() const { static const toml::table empty; return table_ ? *table_ : empty; }
  void mark(const std::string& key) { known_.insert(key); }
  // A key's node here or in the fallback (nullptr: absent), marked as known: for keys read by hand.
  const toml::node* get(const std::string& key) { return lookup(key); }
  const std::string& file() const { return file_; }

 private:
  const toml::node* lookup(const std::string& key);
  std::string qualified(const std::string& key) const;

  const toml::table* table_;
  Section* fallback_ = nullptr;
  std::string path_, file_;
  std::shared_ptr<const std::map<std::string, std::string>> origins_;
  std::set<std::string> known_;
  std::map<std::string, std::string> inapplicable_;  // key -> why it does not apply
  std::list<std::pair<std::string, Section>> children_;  // stable references
};

// "did you mean" helper: the candidate nearest to word by edit distance, if close enough.
std::optional<std::string> nearest(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace app
