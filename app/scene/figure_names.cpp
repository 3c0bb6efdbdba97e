#include "app/scene/figure_names.h"

namespace app {
namespace {

struct FigureKind {
  const char* name;
  int runs;
};

// The still figures and the runs each compares.
const std::vector<FigureKind> kFigures = {{"fig3a", 1}, {"fig3b", 1}, {"fig3c", 1}, {"fig4a", 1},   {"fig4b", 1},
                                          {"fig4c", 1}, {"fig5", 2},  {"fig6", 2},  {"profiles", 1},
                                          {"rotation", 1}, {"pdf_wx", 1}};

}  // namespace

const std::vector<std::string>& figure_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const FigureKind& f : kFigures) out.push_back(f.name);
    return out;
  }();
  return names;
}

int figure_inputs(const std::string& name) {
  for (const FigureKind& f : kFigures)
    if (name == f.name) return f.runs;
  return 1;
}

bool figure_needs_rough(const std::string& name) { return name == "rotation" || name == "pdf_wx"; }

const std::vector<std::string>& animated_figure_names() {
  static const std::vector<std::string> names = {"phase_pdf_vz", "phase_profiles"};
  return names;
}

}  // namespace app
