// `vibrobox stats FILE.h5`: a short text summary of the statistics in a data file.
#pragma once

#include <ostream>
#include <string>

namespace app {

// Throws std::runtime_error (h5::Error) with a clear message for a missing or broken file.
void print_stats_summary(const std::string& path, std::ostream& out);

}  // namespace app
