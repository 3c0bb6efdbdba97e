// The speed range of the local pdfs by default: what the drive can give a ball. A ball meeting a
// wall that moves at W, at speed u towards it, leaves at (1 + e_w) W + e_w u (vz' = W − e_w (vz −
// W)); the gas's own speeds u stay within 5 √T of 0 (a Gaussian's 5σ: 6e-7 of the balls beyond) for
// the largest temperature the scene names (T_init; the thermal walls' T0 and T1). So
//   vmax = max(5 V_e, (1 + e_w) W_max + 5 √T_max),
// with W_max the fastest wall speed (sim::max_wall_speed) and 5 V_e the range of old. Cell-frame
// speeds are within it too: u + W_max in the bulk, e_w (u + W) off a wall. Balls beyond ±vmax
// (a gas hotter than T_max: dilute and nearly elastic) are counted apart, as overflow.
#pragma once

#include "sim/drive.h"

namespace sim {

// vmax above, for a gas started at temperature t_init.
double default_pdf_vmax(const DriveParams& drive, double t_init);

// Speed bins over [-vmax, vmax] by default: bins of 0.1 V_e (the width of old, 100 bins over
// ±5 V_e), at least 100 and at most 2000.
int default_pdf_bins(double vmax, double v_e);

}  // namespace sim
