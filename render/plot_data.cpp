#include "render/plot_data.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace render {
namespace {

std::string number(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

// #rrggbb of a colour in [0, 1] per channel.
std::string hex(const Rgb& c) {
  char b[8];
  auto byte = [](float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)); };
  std::snprintf(b, sizeof b, "#%02x%02x%02x", byte(c[0]), byte(c[1]), byte(c[2]));
  return b;
}

std::string dashes(const std::vector<double>& dash) {
  std::string out;
  for (size_t i = 0; i < dash.size(); ++i) out += (i ? " " : "") + number(dash[i]);
  return out;
}

}  // namespace

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

void write_figure_csv(const Figure& f, std::ostream& out) {
  out << "panel,tag,title,x_label,y_label,series,colour,dash,x,y,err\n";
  for (size_t i = 0; i < f.panels.size(); ++i) {
    const Panel& p = f.panels[i];
    // What every row of this panel starts with.
    const std::string head = std::to_string(i) + "," + csv_field(p.tag) + "," + csv_field(p.title) + "," +
                             csv_field(p.x.label) + "," + csv_field(p.y.label) + ",";
    for (const Series& s : p.series) {
      const std::string series = head + csv_field(s.label) + "," + hex(s.color) + "," + dashes(s.dash) + ",";
      for (size_t k = 0; k < s.x.size(); ++k)
        out << series << number(s.x[k]) << "," << number(k < s.y.size() ? s.y[k] : NAN) << ","
            << (k < s.err.size() ? number(s.err[k]) : "") << "\n";
    }
  }
}

}  // namespace render
