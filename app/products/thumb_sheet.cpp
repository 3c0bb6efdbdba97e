#include "app/products/thumb_sheet.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

#include "app/scene/text.h"
#include "io/output_file.h"
#include "render/contact_sheet.h"
#include "vibrobox/version.h"

namespace app {
namespace {

namespace fs = std::filesystem;

std::string escaped(const std::string& s) { return html_escaped(s); }


std::string sheet_html(const std::vector<Thumb>& thumbs, const fs::path& sheet) {
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" + escaped(sheet.stem().string()) +
                  "</title>\n<style>body{font-family:sans-serif;margin:1em}main{display:flex;flex-wrap:wrap;gap:1em}"
                  "figure{margin:0;text-align:center}figcaption{font-size:0.85em;line-height:1.35}"
                  "figcaption b{display:block}img{border:1px solid #ccc}</style></head>\n<body>\n<h1>" +
                  escaped(sheet.stem().string()) + "</h1>\n<p>" + std::to_string(thumbs.size()) + " thumbnails, " +
                  escaped(vibrobox::kSoftware) + "; the picture <a href=\"" + escaped(sheet.filename().string()) +
                  "\">" + escaped(sheet.filename().string()) + "</a>.</p>\n<main>\n";
  const fs::path dir = sheet.parent_path().empty() ? fs::path(".") : sheet.parent_path();
  for (const Thumb& t : thumbs) {
    const std::string src = fs::relative(fs::absolute(t.file), fs::absolute(dir)).generic_string();
    h += "<figure><a href=\"" + escaped(src) + "\"><img src=\"" + escaped(src) + "\" width=\"" +
         std::to_string(t.image.width) + "\" height=\"" + std::to_string(t.image.height) + "\" alt=\"" +
         escaped(t.input) + "\"></a>\n<figcaption>";
    for (size_t l = 0; l < t.caption.size(); ++l)
      h += (l == 0 ? "<b>" + html_markup(t.caption[l]) + "</b>" : (l > 1 ? "<br>" : "") + html_markup(t.caption[l]));
    h += "</figcaption></figure>\n";
  }
  return h + "</main>\n</body></html>\n";
}

}  // namespace

std::string html_markup(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if ((s[i] == '_' || s[i] == '^') && i + 1 < s.size()) {
      const char* tag = s[i] == '_' ? "sub" : "sup";
      std::string piece;
      if (s[i + 1] == '{') {
        const size_t end = s.find('}', i + 2);
        piece = s.substr(i + 2, end - i - 2);
        i = end == std::string::npos ? s.size() : end;
      } else {
        piece = s.substr(i + 1, 1);
        ++i;
      }
      out += std::string("<") + tag + ">" + escaped(piece) + "</" + tag + ">";
    } else {
      out += escaped(std::string(1, s[i]));
    }
  }
  return out;
}

std::vector<std::string> thumb_names(const std::vector<std::string>& inputs) {
  std::vector<std::string> names;
  std::map<std::string, int> seen;
  for (const auto& input : inputs) {
    std::string name;
    for (const auto& part : fs::path(input).lexically_normal().relative_path()) {
      const std::string s = part.string();
      if (s.empty() || s == ".") continue;
      if (!name.empty()) name += '-';
      name += s == ".." ? std::string("up") : s;
    }
    if (name.empty()) name = "input";
    const int k = ++seen[name];
    if (k > 1) name += '-' + std::to_string(k);
    names.push_back(name + ".png");
  }
  return names;
}

void write_sheet(const std::vector<Thumb>& thumbs, const fs::path& sheet, bool force) {
  std::vector<render::SheetTile> tiles;
  for (const Thumb& t : thumbs) tiles.push_back({t.image, t.caption});
  // About as many columns as rows make a landscape sheet of landscape tiles; 8 at most.
  const int n = static_cast<int>(thumbs.size());
  const int cols = std::clamp(static_cast<int>(std::ceil(std::sqrt(1.5 * n))), 1, 8);
  if (!sheet.parent_path().empty()) fs::create_directories(sheet.parent_path());
  io::OutputFile png(sheet, force);
  fs::path html_path = sheet;
  html_path.replace_extension(".html");
  io::OutputFile html(html_path, force);
  render::write_png(png.temp_path().string(), render::contact_sheet(tiles, cols), {{"Software", vibrobox::kSoftware}}, 1);
  {
    std::ofstream out(html.temp_path());
    out << sheet_html(thumbs, sheet);
    if (!out) throw std::runtime_error("cannot write " + html_path.string());
  }
  png.commit();
  html.commit();
}

}  // namespace app
