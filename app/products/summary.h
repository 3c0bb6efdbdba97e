// `vibrobox stats FILE.h5`: a short text summary of the statistics in a data file.
#pragma once

#include <ostream>
#include <string>

#include "sim/stats.h"

namespace app {

// Where the pdfs of the whole run lose the most balls beyond their speed range: one line naming
// the component, the position, the fraction and the range; "" when none is lost.
std::string pdf_overflow_line(const sim::StatsResult& r);

// Throws std::runtime_error (h5::Error) with a clear message for a missing or broken file.
void print_stats_summary(const std::string& path, std::ostream& out);

}  // namespace app
