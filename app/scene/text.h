// One number through a printf format ("%.2f", "%g"), as a string: for labels and messages; names
// joined; text made safe for HTML.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace app {

inline std::string fmt(const char* format, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

// The names with the separator between them: join({"a", "b"}, ", ") is "a, b".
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
