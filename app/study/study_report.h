// What a sweep leaves besides its cases: summary figures across the cases (T+/T- and N+/N- next
// to the lower wall against the first varied key, one curve per group), manifest.json (every
// case, its parameters, convergence number, steady verdict and files) and index.html (a contact
// sheet of thumbnails grouped by drive and e, each linking to its figures and data, the cases
// that are not steady marked; works offline).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace app {

struct Sweep;

struct CaseStatus {
  std::filesystem::path dir;
  std::string state = "pending";  // "done", "cached", "failed"
  std::string message;
};

// The figures every case of a study draws, as PNG and PDF; the contact sheet links the PNGs.
const std::vector<std::string>& study_figures();
// What a rough case adds to it: rotation and pdf_wx.
const std::vector<std::string>& study_rough_figures();
// What a case under gravity adds to it: density (N along z, log scale).
const std::vector<std::string>& study_gravity_figures();

void write_study_report(const Sweep& sweep, const std::vector<CaseStatus>& status,
                        const std::filesystem::path& out, bool quiet);

}  // namespace app
