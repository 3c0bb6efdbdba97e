// One number through a printf format ("%.2f", "%g"), as a string: for labels and messages.
#pragma once

#include <cstdio>
#include <string>

namespace app {

inline std::string fmt(const char* format, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

}  // namespace app
