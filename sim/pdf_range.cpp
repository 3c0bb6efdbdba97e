#include "sim/pdf_range.h"

#include <algorithm>
#include <cmath>

namespace sim {

double default_pdf_vmax(const DriveParams& d, double t_init) {
  // The largest temperature the scene names: the initial one, and the thermal walls'.
  double t_max = t_init;
  if (d.law == Law::Thermal) t_max = std::max({t_max, d.t_lower, d.t_upper});
  // A ball off the fastest wall, plus the gas's 5-sigma speed; never below 5 V_e.
  const double off_wall = (1.0 + d.e_wall) * max_wall_speed(d) + 5.0 * std::sqrt(t_max);
  return std::max(5.0 * d.v_scale(), off_wall);
}

int default_pdf_bins(double vmax, double v_e) {
  const double width = 0.1 * v_e;
  if (!(width > 0.0)) return 100;
  const double bins = std::round(2.0 * vmax / width);
  return static_cast<int>(std::clamp(bins, 100.0, 2000.0));
}

}  // namespace sim
