// One number through a printf format ("%.2f", "%g"), as a string: for labels and messages; a
// movie's moment read from text; names joined; text made safe for HTML.
#pragma once

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

namespace app {

inline std::string fmt(const char* format, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

// The names with the separator between them: join({"a", "b"}, ", ") is "a, b".
// A moment as a movie's from / to give it: a simulated time >= 0 ("40.5"), or drive periods
// ("10T", times period); nullopt for anything else (a sign, a space, a unit other than T).
inline std::optional<double> parse_instant(const std::string& text, double period) {
  const bool periods = !text.empty() && text.back() == 'T';
  const std::string number = periods ? text.substr(0, text.size() - 1) : text;
  char* end = nullptr;
  const double v = std::strtod(number.c_str(), &end);
  if (number.empty() || std::isspace(static_cast<unsigned char>(number[0])) || *end || !std::isfinite(v) || v < 0)
    return std::nullopt;
  return periods ? v * period : v;
}

inline std::string join(const std::vector<std::string>& names, const std::string& separator) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) out += (i ? separator : "") + names[i];
  return out;
}

// The characters HTML gives a meaning escaped: & < > " '.
inline std::string html_escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else if (c == '\'') out += "&#39;";
    else out += c;
  }
  return out;
}

}  // namespace app
