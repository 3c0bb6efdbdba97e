#include "app/scene/figure_names.h"

namespace app {
namespace {

enum class YAxis { Linear, Log, Several };  // Several: its panels plot different quantities

struct FigureKind {
  const char* name;
  int runs;
  YAxis y;
};

// The still figures, the runs each compares, and what their y axes are.
const std::vector<FigureKind> kFigures = {
    {"fig3a", 1, YAxis::Linear},    {"fig3b", 1, YAxis::Linear},       {"fig3c", 1, YAxis::Linear},
    {"fig4a", 1, YAxis::Log},       {"fig4b", 1, YAxis::Linear},       {"fig4c", 1, YAxis::Linear},
    {"fig5", 2, YAxis::Log},        {"fig6", 2, YAxis::Several},       {"profiles", 1, YAxis::Several},
    {"rotation", 1, YAxis::Several}, {"pdf_wx", 1, YAxis::Log},        {"phase_pdf_vz", 1, YAxis::Log},
    {"phase_profiles", 1, YAxis::Linear}, {"density", 1, YAxis::Log}};

const FigureKind* kind_of(const std::string& name) {
  for (const FigureKind& f : kFigures)
    if (name == f.name) return &f;
  return nullptr;
}

}  // namespace

const std::vector<std::string>& figure_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const FigureKind& f : kFigures)
      if (!std::string(f.name).starts_with("phase_")) out.push_back(f.name);
    return out;
  }();
  return names;
}

int figure_inputs(const std::string& name) {
  const FigureKind* f = kind_of(name);
  return f ? f->runs : 1;
}

bool figure_log_y(const std::string& name) {
  const FigureKind* f = kind_of(name);
  return f && f->y == YAxis::Log;
}

bool figure_one_y_quantity(const std::string& name) {
  const FigureKind* f = kind_of(name);
  return !f || f->y != YAxis::Several;
}

bool figure_needs_rough(const std::string& name) { return name == "rotation" || name == "pdf_wx"; }

const std::vector<std::string>& animated_figure_names() {
  static const std::vector<std::string> names = {"phase_pdf_vz", "phase_profiles"};
  return names;
}

}  // namespace app
