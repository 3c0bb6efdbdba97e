#include "app/scene/kernel_setup.h"

#include "sim/drive.h"

namespace app {

sim::StatsConfig stats_config(const CellScene& cell) {
  const StatsSettings& st = cell.stats;
  sim::StatsConfig c;
  c.height = cell.gas.box.z();
  c.bins = st.bins;
  c.pdf_z = st.pdf_z;
  c.pdf_bins = st.pdf_bins;
  c.pdf_vmax = st.pdf_vmax;
  c.cell_frame = st.frame == VelocityFrame::Cell;
  c.blocks = st.blocks;
  c.phase_bins = st.phase_bins;
  // Snapshots in time: the flux's error from the sums it is the time derivative of.
  c.time_sampling = cell.run.sampling == Sampling::Time;
  // A rough gas's statistics add its rotational temperatures.
  if (cell.gas.rough.any()) c.inertia = cell.gas.rough.inertia();
  // The steady verdict's threshold: the cell's run.until_converged, so that a run that stopped
  // converged is called steady by every reader of its file.
  if (cell.run.until_converged) c.convergence.threshold = *cell.run.until_converged;
  return c;
}

sim::Kernel make_kernel(const CellScene& cell) {
  return sim::Kernel(cell.gas, sim::make_wall_law(cell.drive, cell.gas.box.z()));
}

}  // namespace app
