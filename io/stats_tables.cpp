#include "io/stats_tables.h"

#include <cmath>

namespace io {

using sim::ConvergenceCriteria;
using sim::PdfTable;
using sim::StatsResult;
using sim::SteadyVerdict;
using sim::Table;
using sim::profile_names;
namespace {

void write_table(hid_t loc, const std::string& name, const Table& t) {
  const std::vector<hsize_t> shape{static_cast<hsize_t>(t.rows), static_cast<hsize_t>(t.cols)};
  h5::write_dataset(loc, name, shape, t.value.data());
  h5::write_dataset(loc, name + "_err", shape, t.error.data());
}

void write_pdf(hid_t loc, const std::string& name, const PdfTable& p) {
  h5::Handle g = h5::create_group(loc, name);
  h5::write_dataset(g.id(), "z", {p.z.size()}, p.z.data());
  h5::write_dataset(g.id(), "v", {p.v.size()}, p.v.data());
  const std::vector<hsize_t> shape{static_cast<hsize_t>(p.rows), static_cast<hsize_t>(p.positions),
                                   static_cast<hsize_t>(p.bins)};
  h5::write_dataset(g.id(), "value", shape, p.value.data());
  h5::write_dataset(g.id(), "count", shape, p.count.data());
  h5::write_dataset(g.id(), "overflow", {shape[0], shape[1], 2}, p.overflow.data());
}

Table read_table(hid_t loc, const std::string& name) {
  std::vector<hsize_t> shape;
  Table t;
  t.value = h5::read_doubles(loc, name, &shape);
  if (shape.size() != 2) throw h5::Error("HDF5: /stats/" + name + " is not a 2-d table");
  t.rows = static_cast<int>(shape[0]);
  t.cols = static_cast<int>(shape[1]);
  std::vector<hsize_t> eshape;
  t.error = h5::read_doubles(loc, name + "_err", &eshape);
  if (eshape != shape) throw h5::Error("HDF5: /stats/" + name + "_err has the wrong shape");
  return t;
}

PdfTable read_pdf(hid_t loc, const std::string& name) {
  PdfTable p;
  std::vector<hsize_t> shape;
  p.z = h5::read_doubles(loc, name + "/z", nullptr);
  p.v = h5::read_doubles(loc, name + "/v", nullptr);
  p.value = h5::read_doubles(loc, name + "/value", &shape);
  p.count = h5::read_doubles(loc, name + "/count", nullptr);
  if (shape.size() != 3 || shape[1] != p.z.size() || shape[2] != p.v.size() ||
      p.count.size() != p.value.size() || p.v.size() < 2)
    throw h5::Error("HDF5: /stats/" + name + " has inconsistent shapes");
  for (size_t i = 0; i < p.v.size(); ++i)
    if (!std::isfinite(p.v[i]) || (i && !(p.v[i] > p.v[i - 1])))
      throw h5::Error("HDF5: /stats/" + name + "/v is not a finite increasing axis");
  for (double c : p.count)
    if (!(c >= 0.0) || !std::isfinite(c)) throw h5::Error("HDF5: /stats/" + name + "/count holds a negative or non-finite count");
  // The balls outside the speed range [rows][positions][2]; none in files from before it was kept.
  if (h5::exists(loc, name + "/overflow")) {
    std::vector<hsize_t> oshape;
    p.overflow = h5::read_doubles(loc, name + "/overflow", &oshape);
    if (oshape != std::vector<hsize_t>{shape[0], shape[1], 2})
      throw h5::Error("HDF5: /stats/" + name + "/overflow is not [rows][positions][2]");
    for (double c : p.overflow)
      if (!(c >= 0.0) || !std::isfinite(c))
        throw h5::Error("HDF5: /stats/" + name + "/overflow holds a negative or non-finite count");
  } else {
    p.overflow.assign(shape[0] * shape[1] * 2, 0.0);
  }
  p.rows = static_cast<int>(shape[0]);
  p.positions = static_cast<int>(shape[1]);
  p.bins = static_cast<int>(shape[2]);
  return p;
}

}  // namespace

void write_stats(hid_t file, const StatsResult& r, const StatsMeta& meta) {
  h5::Handle g = h5::create_group(file, "stats");
  const hid_t s = g.id();
  h5::write_attribute(s, "V_e", meta.v_e);
  h5::write_attribute(s, "sampling", meta.sampling);
  h5::write_attribute(s, "frame", meta.frame);
  h5::write_attribute(s, "samples", static_cast<int64_t>(r.samples));
  h5::write_attribute(s, "convergence", r.convergence);
  // The steady verdict (sim/convergence.h) and what it asked for: every reader says what it says.
  const SteadyVerdict& v = r.verdict;
  const ConvergenceCriteria& c = r.criteria;
  h5::write_attribute(s, "steady", static_cast<int64_t>(v.steady ? 1 : 0));
  h5::write_attribute(s, "convergence_from", v.whole.worst);
  h5::write_attribute(s, "effective_samples", v.whole.effective_samples);
  h5::write_attribute(s, "effective_unresolved", v.whole.unresolved);
  h5::write_attribute(s, "tau_int", v.whole.tau_int);  // snapshots
  h5::write_attribute(s, "tau_int_collisions_per_ball", tau_in_collisions_per_ball(v.whole));
  if (!v.steady)
    h5::write_attribute(s, "steady_suggested_collisions_per_ball", v.suggested_collisions_per_ball);
  h5::write_attribute(s, "collisions_per_ball", v.whole.collisions_per_ball);
  h5::write_attribute(s, "steady_checks_held", static_cast<int64_t>(v.held));
  h5::write_attribute(s, "steady_threshold", c.threshold);
  h5::write_attribute(s, "steady_min_effective_samples", c.min_effective_samples);
  h5::write_attribute(s, "steady_min_collisions_per_ball", c.min_collisions_per_ball);
  h5::write_attribute(s, "steady_checks", static_cast<int64_t>(c.checks));
  h5::write_dataset(s, "z", {r.z.size()}, r.z.data());
  h5::write_dataset(s, "z_pair", {r.z_pair.size()}, r.z_pair.data());
  h5::write_dataset(s, "window_edges", {r.window_edges.size()}, r.window_edges.data());
  for (const auto& [name, t] : r.profiles) write_table(s, name, t);
  for (const auto& [name, t] : r.pairs) write_table(s, name + "_pair", t);
  const char* pdf_names[3] = {"pdf_vz", "pdf_vx", "pdf_vy"};
  for (int c = 0; c < 3; ++c)
    if (r.pdf[c].positions > 0) write_pdf(s, pdf_names[c], r.pdf[c]);
  if (r.pdf_wx.positions > 0) write_pdf(s, "pdf_wx", r.pdf_wx);
  if (!r.phase.empty()) {
    h5::Handle ph = h5::create_group(s, "phase");
    h5::write_dataset(ph.id(), "phase", {r.phase.size()}, r.phase.data());
    for (const auto& [name, t] : r.phase_profiles) write_table(ph.id(), name, t);
    if (r.phase_pdf_vz.positions > 0) write_pdf(ph.id(), "pdf_vz", r.phase_pdf_vz);
  }
}

StatsResult read_stats(hid_t file, StatsMeta* meta) {
  if (!h5::exists(file, "stats")) throw h5::Error("HDF5: no /stats group (was data.stats false?)");
  h5::Handle g = h5::open_group(file, "stats");
  const hid_t s = g.id();
  StatsResult r;
  if (meta) {
    meta->v_e = h5::read_double_attribute(s, "V_e");
    meta->sampling = h5::read_string_attribute(s, "sampling");
    meta->frame = h5::read_string_attribute(s, "frame");
  }
  r.samples = static_cast<uint64_t>(h5::read_double_attribute(s, "samples"));
  r.convergence = h5::read_double_attribute(s, "convergence");
  // The verdict; a file of an older vibrobox has none (its convergence number compared the last
  // two windows only): unknown, not recomputed (its snapshots' series are not in the file).
  r.verdict_known = h5::has_attribute(s, "steady");
  if (r.verdict_known) {
    SteadyVerdict& v = r.verdict;
    ConvergenceCriteria& c = r.criteria;
    const double steady = h5::read_double_attribute(s, "steady");
    if (steady != 0.0 && steady != 1.0)
      throw h5::Error("HDF5: /stats attribute steady is neither 0 nor 1");
    v.steady = steady == 1.0;
    v.whole.number = r.convergence;
    if (h5::has_attribute(s, "convergence_from"))
      v.whole.worst = h5::read_string_attribute(s, "convergence_from");
    v.whole.samples = static_cast<int64_t>(r.samples);
    v.whole.effective_samples = h5::read_double_attribute(s, "effective_samples");
    // Files of vibrobox 0.x before the tau_int estimate have none of these: unknown.
    auto optional = [&](const char* name) {
      return h5::has_attribute(s, name) ? h5::read_double_attribute(s, name) : NAN;
    };
    v.whole.unresolved = optional("effective_unresolved");
    v.whole.tau_int = optional("tau_int");
    v.suggested_collisions_per_ball = optional("steady_suggested_collisions_per_ball");
    v.whole.collisions_per_ball = h5::read_double_attribute(s, "collisions_per_ball");
    // Counts from a file: whole numbers in a range, before they become integers.
    auto count = [&](const char* name) {
      const double x = h5::read_double_attribute(s, name);
      if (!(x >= 0.0 && x <= 1000.0) || x != std::floor(x))
        throw h5::Error(std::string("HDF5: /stats attribute ") + name +
                        " is not a count in [0, 1000]");
      return static_cast<int>(x);
    };
    v.held = count("steady_checks_held");
    c.threshold = h5::read_double_attribute(s, "steady_threshold");
    c.min_effective_samples = h5::read_double_attribute(s, "steady_min_effective_samples");
    c.min_collisions_per_ball = h5::read_double_attribute(s, "steady_min_collisions_per_ball");
    c.checks = count("steady_checks");
  }
  r.z = h5::read_doubles(s, "z", nullptr);
  r.z_pair = h5::read_doubles(s, "z_pair", nullptr);
  r.window_edges = h5::read_doubles(s, "window_edges", nullptr);
  // Axes must be finite and increasing (values may hold NaN where undefined; axes never do).
  auto check_axis = [](const std::vector<double>& a, const char* name) {
    for (size_t i = 0; i < a.size(); ++i)
      if (!std::isfinite(a[i]) || (i && !(a[i] > a[i - 1])))
        throw h5::Error(std::string("HDF5: /stats/") + name + " is not a finite increasing axis");
  };
  check_axis(r.z, "z");
  check_axis(r.z_pair, "z_pair");
  check_axis(r.window_edges, "window_edges");
  if (r.z.size() < 2 || r.z_pair.size() + 1 != r.z.size()) throw h5::Error("HDF5: /stats/z and z_pair do not match");
  // A rough gas's file also has the rotational profiles (all of them, or it is not one).
  std::vector<std::string> names = profile_names();
  if (h5::exists(s, "T_rot"))
    names.insert(names.end(), sim::rough_profile_names().begin(), sim::rough_profile_names().end());
  for (const auto& name : names) {
    r.profiles[name] = read_table(s, name);
    r.pairs[name] = read_table(s, name + "_pair");
    if (r.profiles[name].cols != static_cast<int>(r.z.size()))
      throw h5::Error("HDF5: /stats/" + name + " does not match /stats/z");
  }
  // The windows' edges: one more than the windows (a profile's rows less its whole-run row).
  if (!r.window_edges.empty() && static_cast<int>(r.window_edges.size()) != r.profiles.at("n").rows)
    throw h5::Error("HDF5: /stats/window_edges does not match the profiles' windows");
  size_t c = 0;  // r.pdf's order: v_z, v_x, v_y
  for (const char* name : {"pdf_vz", "pdf_vx", "pdf_vy"}) {
    if (h5::exists(s, name)) r.pdf.at(c) = read_pdf(s, name);
    ++c;
  }
  if (h5::exists(s, "pdf_wx")) r.pdf_wx = read_pdf(s, "pdf_wx");
  if (h5::exists(s, "phase")) {
    h5::Handle ph = h5::open_group(s, "phase");
    r.phase = h5::read_doubles(ph.id(), "phase", nullptr);
    for (const auto& name : names) {
      r.phase_profiles[name] = read_table(ph.id(), name);
      if (r.phase_profiles[name].rows != static_cast<int>(r.phase.size()))
        throw h5::Error("HDF5: /stats/phase/" + name + " does not match /stats/phase/phase");
    }
    if (h5::exists(ph.id(), "pdf_vz")) r.phase_pdf_vz = read_pdf(ph.id(), "pdf_vz");
  }
  return r;
}

}  // namespace io
