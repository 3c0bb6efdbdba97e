#include "app/scene/param_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

namespace app {
namespace {

std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::array: return "an array";
    case toml::node_type::table: return "a table";
    default: return "a date or time";
  }
}

// A float as the user wrote it: the fewest digits that read back to it (0.8, not toml++'s
// 0.80000000000000004), with its point kept (-1.0).
std::string show_float(double x) {
  if (!std::isfinite(x)) return std::isnan(x) ? "nan" : (x > 0 ? "inf" : "-inf");
  char text[40];
  // At least the integer part's digits: 40.0 is "40.0", not "4e+01".
  const double mag = std::abs(x);
  const int first = mag >= 1.0 && mag < 1e16 ? static_cast<int>(std::floor(std::log10(mag))) + 1 : 1;
  for (int digits = std::min(first, 17); digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, x);
    if (std::strtod(text, nullptr) == x) break;
  }
  std::string out = text;
  if (out.find_first_of(".e") == std::string::npos) out += ".0";
  return out;
}

std::string show(const toml::node& n) {
  std::ostringstream out;
  if (auto f = n.as_floating_point()) return show_float(f->get());
  if (auto s = n.as_string()) out << '"' << s->get() << '"';
  else if (n.is_table()) out << "{...}";
  else if (auto a = n.as_array()) {  // each element as a scene would write it: [0.1, 1.0]
    out << '[';
    for (size_t i = 0; i < a->size(); ++i) out << (i ? ", " : "") << show(*a->get(i));
    out << ']';
  }
  else n.visit([&](auto&& v) { out << v; });
  return out.str();
}

std::string format_number(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1])});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string describe(const toml::source_region& where, const std::string& fallback_file) {
  std::string file = where.path ? *where.path : fallback_file;
  if (where.begin.line == 0) return file;
  return file + ":" + std::to_string(where.begin.line) + ":" + std::to_string(where.begin.column);
}

SceneError::SceneError(const toml::source_region& where, const std::string& message)
    : std::runtime_error(describe(where, "scene") + ": " + message) {}

bool Range::contains(double x) const {
  if (!std::isfinite(x)) return false;
  const bool above = lo_open ? x > lo : x >= lo;
  const bool below = hi_open ? x < hi : x <= hi;
  return above && below;
}

std::string Range::text() const {
  if (std::isinf(hi)) return (lo_open ? "> " : ">= ") + format_number(lo);
  return std::string(lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) +
         (hi_open ? ")" : "]");
}

namespace {

// Words people write for our keys, which no edit distance finds.
const std::map<std::string, std::string> kSynonyms = {
    {"restitution", "e"},      {"coefficient_of_restitution", "e"}, {"wall_restitution", "e_wall"},
    {"n", "N"},                {"balls", "N"},                      {"particles", "N"},
    {"temperature", "T_init"}, {"T", "T_init"},                     {"law_name", "law"},
    {"frequency", "period"},   {"alpha", "asymmetry"},              {"b", "amplitude"},
    {"resolution", "size"},    {"colour", "color"},                 {"steps", "collisions"}};

}  // namespace

std::optional<std::string> nearest(const std::string& word,
                                   const std::vector<std::string>& candidates) {
  if (auto it = kSynonyms.find(word); it != kSynonyms.end())
    if (std::find(candidates.begin(), candidates.end(), it->second) != candidates.end()) return it->second;
  std::optional<std::string> best;
  size_t best_d = std::max<size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    const size_t d = edit_distance(word, c);
    if (d < best_d) best_d = d, best = c;
  }
  return best;
}

Section::Section(const toml::table* table, std::string path, std::string file)
    : table_(table), path_(std::move(path)), file_(std::move(file)) {}

std::string Section::qualified(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool Section::has(const std::string& key) const {
  return (table_ && table_->contains(key)) || (fallback_ && fallback_->has(key));
}

const toml::node* Section::lookup(const std::string& key) {
  known_.insert(key);
  const toml::node* n = table_ ? table_->get(key) : nullptr;
  // A key set here is a key of the fallback too (a --set gas.N reaches every cell and the
  // scene's [gas], which then no cell reads when each sets its own).
  for (Section* f = fallback_; n && f; f = f->fallback_) f->known_.insert(key);
  return n || !fallback_ ? n : fallback_->lookup(key);
}

std::string Section::located(const std::string& key, const std::string& message) const {
  if (!(table_ && table_->contains(key)) && fallback_ && fallback_->has(key))
    return fallback_->located(key, message);  // the value came from the fallback: point there
  const toml::node* n = table_ ? table_->get(key) : nullptr;
  const std::string text = qualified(key) + (n ? " = " + show(*n) : "") + ": " + message;
  if (origins_ && origins_->count(qualified(key)))
    return origins_->at(qualified(key)) + ": " + text;
  if (n) return describe(n->source(), file_) + ": " + text;
  return file_ + ": " + text;
}

void Section::fail(const std::string& key, const std::string& message) const {
  throw SceneError(located(key, message));
}

std::optional<double> Section::optional_number(const std::string& key, const Range& range) {
  const toml::node* n = lookup(key);
  if (!n) return std::nullopt;
  if (!n->is_number()) fail(key, "expected a number, got " + type_name(*n));
  const double x = n->value<double>().value();
  if (!range.contains(x)) fail(key, "must be " + range.text());
  return x;
}

double Section::number(const std::string& key, double fallback, const Range& range) {
  return optional_number(key, range).value_or(fallback);
}

std::optional<int64_t> Section::optional_integer(const std::string& key, int64_t lo, int64_t hi,
                                                 const std::string& hi_because) {
  const toml::node* n = lookup(key);
  if (!n) return std::nullopt;
  // An integral number written as a float (N = 1e3, --set gas.N=1e3) is that integer.
  const std::optional<double> real = n->is_floating_point() ? n->value<double>() : std::nullopt;
  const bool integral = real && std::isfinite(*real) && std::trunc(*real) == *real && std::abs(*real) < 0x1p62;
  if (!n->is_integer() && !integral) fail(key, "expected an integer, got " + type_name(*n));
  const int64_t x = n->is_integer() ? n->as_integer()->get() : static_cast<int64_t>(*real);
  if (x < lo || x > hi)
    fail(key, "must be an integer " +
                  (hi >= (int64_t{1} << 53) ? "≥ " + std::to_string(lo)
                                            : "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]") +
                  (x > hi && !hi_because.empty() ? " (" + hi_because + ")" : ""));
  return x;
}

int64_t Section::integer(const std::string& key, int64_t fallback, int64_t lo, int64_t hi,
                         const std::string& hi_because) {
  return optional_integer(key, lo, hi, hi_because).value_or(fallback);
}

bool Section::boolean(const std::string& key, bool fallback) {
  const toml::node* n = lookup(key);
  if (!n) return fallback;
  if (!n->is_boolean()) fail(key, "expected true or false, got " + type_name(*n));
  return n->as_boolean()->get();
}

std::string Section::string(const std::string& key, const std::string& fallback) {
  const toml::node* n = lookup(key);
  if (!n) return fallback;
  if (!n->is_string()) fail(key, "expected a string, got " + type_name(*n));
  return n->as_string()->get();
}

std::string Section::choice(const std::string& key, const std::string& fallback,
                            const std::vector<std::string>& allowed) {
  const std::string value = string(key, fallback);
  if (std::find(allowed.begin(), allowed.end(), value) != allowed.end()) return value;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "\"" : ", \"") + a + "\"";
  const auto hint = nearest(value, allowed);
  fail(key, "must be one of " + list + (hint ? " (did you mean \"" + *hint + "\"?)" : ""));
}

std::array<double, 3> Section::vec3(const std::string& key, const std::array<double, 3>& fallback,
                                    const Range& range) {
  const toml::node* n = lookup(key);
  if (!n) return fallback;
  const toml::array* a = n->as_array();
  if (!a || a->size() != 3) fail(key, "expected an array of 3 numbers");
  std::array<double, 3> out{};
  for (size_t i = 0; i < 3; ++i) {
    const toml::node& e = *a->get(i);
    if (!e.is_number()) fail(key, "expected an array of 3 numbers");
    out[i] = e.value<double>().value();
    if (!range.contains(out[i])) fail(key, "each entry must be " + range.text());
  }
  return out;
}

Section& Section::table(const std::string& key) {
  for (auto& [k, child] : children_)
    if (k == key) return child;  // asked before: the same section, with what it has learnt
  const toml::node* n = lookup(key);
  if (n && !n->is_table()) fail(key, "expected a table [" + qualified(key) + "], got " + type_name(*n));
  children_.emplace_back(key, Section(n ? n->as_table() : nullptr, qualified(key), file_));
  children_.back().second.set_origins(origins_);
  return children_.back().second;
}

std::vector<Section*> Section::tables(const std::string& key) {
  const toml::node* n = lookup(key);
  std::vector<Section*> out;
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a || !a->is_array_of_tables()) fail(key, "expected tables [[" + qualified(key) + "]]");
  for (size_t i = 0; i < a->size(); ++i) {
    const std::string path = qualified(key) + "." + std::to_string(i + 1);
    children_.emplace_back(path, Section(a->get(i)->as_table(), path, file_));
    children_.back().second.set_origins(origins_);
    out.push_back(&children_.back().second);
  }
  return out;
}

bool Section::from_set(const std::string& key) const {
  if (origins_ && origins_->count(qualified(key))) return true;
  return !(table_ && table_->contains(key)) && fallback_ && fallback_->from_set(key);
}

void Section::applies_not(const std::string& key, const std::string& why) {
  inapplicable_.emplace(key, why);
  if (fallback_) fallback_->applies_not(key, why);
}

void Section::report_unused() const {
  if (!table_) return;
  std::vector<std::string> known(known_.begin(), known_.end());
  for (auto&& [k, node] : *table_) {
    const std::string key(k.str());
    if (known_.count(key)) continue;
    if (auto it = inapplicable_.find(key); it != inapplicable_.end()) fail(key, it->second);
    const auto hint = nearest(key, known);
    const std::string q = qualified(key);
    // A --set of the key, or of a key under it (--set bogus.key=1 makes the unknown table bogus).
    std::string where = describe(k.source(), file_);
    if (origins_)
      for (const auto& [set, origin] : *origins_)
        if (set == q || set.rfind(q + ".", 0) == 0) {
          where = origin;
          break;
        }
    throw SceneError(where + ": unknown key " + qualified(key) +
                     (hint ? " (did you mean " + qualified(*hint) + "?)"
                           : path_.empty() ? "" : " (not a key of [" + path_ + "])"));
  }
  for (const auto& [key, child] : children_) child.report_unused();
}

}  // namespace app
