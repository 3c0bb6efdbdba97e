// One number through a printf format ("%.2f", "%g"), as a string: for labels and messages; text
// made safe for HTML.
#pragma once

#include <cstdio>
#include <string>

namespace app {

inline std::string fmt(const char* format, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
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
