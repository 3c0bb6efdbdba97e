#include "app/products/summary.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "io/data_file.h"
#include "io/hdf5.h"
#include "io/stats_tables.h"

namespace app {
namespace {

std::string fmt(double x) {
  char buf[32];
  if (std::isnan(x)) return "    -";
  std::snprintf(buf, sizeof buf, "%7.3f", x);
  return buf;
}

// A rough gas's line under a bin's: T_rot, its split, T_tr and R; and the axes for the whole run.
// Each line says its bin and window, so that one found by grep says where it belongs.
void print_rotation(const sim::StatsResult& r, int w, int c, const char* bin, bool whole, std::ostream& out) {
  const auto& p = r.profiles;
  auto at = [&](const char* name) { return fmt(p.at(name).at(w, c)); };
  const std::string where = std::string(bin) + ", " + (whole ? "whole run" : "window " + std::to_string(w + 1));
  char line[256];
  std::snprintf(line, sizeof line, "    T_rot %s  T_rot+ %s  T_rot- %s  T_tr %s  R %s  (%s)\n",
                at("T_rot").c_str(), at("T_rot_plus").c_str(), at("T_rot_minus").c_str(), at("T_tr").c_str(),
                at("R").c_str(), where.c_str());
  out << line;
  if (!whole) return;
  std::snprintf(line, sizeof line, "    Trot_x %s  Trot_y %s  Trot_z %s  (%s)\n", at("Trot_x").c_str(),
                at("Trot_y").c_str(), at("Trot_z").c_str(), where.c_str());
  out << line;
}

// The verdict the file holds (the same one the run's log and a sweep's manifest give).
void print_verdict(const sim::StatsResult& r, int windows, std::ostream& out) {
  char line[512];
  if (!r.verdict_known) {
    std::snprintf(line, sizeof line,
                  "convergence: %.3g (last two windows only: a file of an older vibrobox)\n"
                  "steady: unknown (the file holds no verdict; run it again to get one)\n",
                  r.convergence);
    out << line;
  } else if (!std::isfinite(r.convergence)) {
    out << "convergence: none (no bin had the balls in every window to compare them)\n"
        << sim::describe(r.verdict, r.criteria) << "\n";
  } else {
    std::snprintf(line, sizeof line,
                  "convergence: %.3g (the largest, over n, T+ and T-, of the RMS over bins of the "
                  "%d windows' scatter and trend against their errors)\n",
                  r.convergence, windows);
    out << line << sim::describe(r.verdict, r.criteria) << "\n";
  }
}

// The warm-up /run records: its collisions, and whether "auto" found the transient's end.
void print_warmup(hid_t file, std::ostream& out) {
  if (!h5::exists(file, "run")) return;
  h5::Handle g = h5::open_group(file, "run");
  if (!h5::has_attribute(g.id(), "warmup_collisions")) return;  // a file of an older vibrobox
  const auto collisions = static_cast<long long>(h5::read_double_attribute(g.id(), "warmup_collisions"));
  const bool automatic = h5::read_string_attribute(g.id(), "warmup") == "auto";
  const bool capped = automatic && h5::has_attribute(g.id(), "warmup_capped") &&
                      h5::read_double_attribute(g.id(), "warmup_capped") != 0.0;
  out << "warm-up: " << collisions << " collisions"
      << (!automatic ? " (run.warmup)\n"
          : capped   ? " (run.warmup = \"auto\": stopped at run.warmup_cap before the transient ended)\n"
                     : " (run.warmup = \"auto\": the start-up transient over, by MSER-5)\n");
}

}  // namespace

std::string pdf_overflow_line(const sim::StatsResult& r) {
  const char* names[3] = {"vz", "vx", "vy"};
  double worst = 0;
  int comp = 0, at = 0;
  for (int c = 0; c < 3; ++c) {
    const sim::PdfTable& p = r.pdf[c];
    for (int k = 0; k < p.positions && p.rows > 0; ++k)
      if (p.overflow_fraction(p.rows - 1, k) > worst)
        worst = p.overflow_fraction(p.rows - 1, k), comp = c, at = k;
  }
  if (worst == 0) return "";
  const sim::PdfTable& p = r.pdf[comp];
  const double vmax = p.v.back() + (p.v[1] - p.v[0]) / 2;
  char line[256];
  std::snprintf(
      line, sizeof line,
      "pdfs: %.3g%% of the balls at z = %g have |%s| beyond %g (counted in /stats/pdf_%s/overflow; "
      "stats.pdf_vmax widens the range)",
      100 * worst, p.z[at], names[comp], vmax, names[comp]);
  return line;
}

void print_stats_summary(const std::string& path, std::ostream& out) {
  h5::Handle file = io::open_data_file(path);
  io::StatsMeta meta;
  sim::StatsResult r;
  try {
    r = io::read_stats(file.id(), &meta);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  const int bins = static_cast<int>(r.z.size());
  if (bins < 3) throw std::runtime_error(path + ": /stats has fewer than 3 bins");
  // The bins next to each wall and the centre.
  const int where[3] = {0, bins / 2, bins - 1};
  const char* label[3] = {"lower wall", "centre", "upper wall"};
  char line[256];
  std::snprintf(line, sizeof line, "%s: %llu snapshots (sampling: %s, velocities: %s frame), V_e = %g\n",
                path.c_str(), static_cast<unsigned long long>(r.samples), meta.sampling.c_str(),
                meta.frame.c_str(), meta.v_e);
  out << line;
  const auto& np = r.profiles.at("N_plus");
  const auto& nm = r.profiles.at("N_minus");
  const auto& tp = r.profiles.at("T_plus");
  const auto& tm = r.profiles.at("T_minus");
  const int rows = np.rows;
  // A rough gas's file: the rotational temperature, its split and its ratio to T_tr as well.
  const bool rough = r.profiles.count("T_rot") > 0;
  for (int w = 0; w < rows; ++w) {
    const bool whole = w == rows - 1;
    if (whole)
      std::snprintf(line, sizeof line, "whole run:\n");
    else if (w + 1 < static_cast<int>(r.window_edges.size()))
      std::snprintf(line, sizeof line, "window %d (t = %.6g to %.6g):\n", w + 1, r.window_edges[w],
                    r.window_edges[w + 1]);
    else
      std::snprintf(line, sizeof line, "window %d:\n", w + 1);
    out << line;
    for (int k = 0; k < 3; ++k) {
      const int c = where[k];
      std::snprintf(line, sizeof line, "  %-10s z = %5.1f  N+ %s  N- %s  T+ %s  T- %s\n", label[k],
                    r.z[c], fmt(np.at(w, c)).c_str(), fmt(nm.at(w, c)).c_str(),
                    fmt(tp.at(w, c)).c_str(), fmt(tm.at(w, c)).c_str());
      out << line;
      if (rough) print_rotation(r, w, c, label[k], whole, out);
    }
  }
  if (rough)
    out << "rotation: T_rot = <I w^2> / 3 per ball (m = 1, I = q m (D/2)^2), T_rot+- over the balls "
           "moving up / down, R = T_rot / T_tr (in /stats: Trot_x, Trot_y, Trot_z, T_rot, "
           "T_rot_plus, T_rot_minus, T_tr, R, pdf_wx)\n";
  print_warmup(file.id(), out);
  print_verdict(r, rows - 1, out);
  if (const std::string overflow = pdf_overflow_line(r); !overflow.empty()) out << overflow << "\n";
}

}  // namespace app
