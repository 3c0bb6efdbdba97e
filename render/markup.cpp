#include "render/markup.h"

#include <cairo.h>

namespace render {
namespace {

// Walks s piece by piece: plain runs at size, scripts at 70% raised (^) or lowered (_).
// draw: whether to show the text or only to measure it. Returns the advance width.
double walk(cairo_t* cr, const std::string& s, double x, double y, double size, bool draw) {
  double pen = 0;
  auto run = [&](const std::string& piece, double sz, double rise) {
    cairo_set_font_size(cr, sz);
    cairo_text_extents_t e;
    cairo_text_extents(cr, piece.c_str(), &e);
    if (draw) {
      cairo_move_to(cr, x + pen, y - rise);
      cairo_show_text(cr, piece.c_str());
    }
    pen += e.x_advance;
  };
  std::string plain;
  size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if ((c == '_' || c == '^') && i + 1 < s.size()) {
      if (!plain.empty()) run(plain, size, 0), plain.clear();
      std::string piece;
      if (s[i + 1] == '{') {
        // A group: up to the closing brace (or the end).
        const size_t end = s.find('}', i + 2);
        piece = s.substr(i + 2, end == std::string::npos ? std::string::npos : end - i - 2);
        i = end == std::string::npos ? s.size() : end + 1;
      } else {
        // One character, with its UTF-8 continuation bytes.
        size_t len = 1;
        while (i + 1 + len < s.size() && (static_cast<unsigned char>(s[i + 1 + len]) & 0xC0) == 0x80) ++len;
        piece = s.substr(i + 1, len);
        i += 1 + len;
      }
      run(piece, size * 0.7, c == '^' ? size * 0.42 : -size * 0.22);
      continue;
    }
    plain += c;
    ++i;
  }
  if (!plain.empty()) run(plain, size, 0);
  cairo_set_font_size(cr, size);
  return pen;
}

}  // namespace

void draw_markup(cairo_t* cr, const std::string& s, double x, double y, double size, double align) {
  if (align != 0.0) x -= align * markup_width(cr, s, size);
  walk(cr, s, x, y, size, true);
}

double markup_width(cairo_t* cr, const std::string& s, double size) { return walk(cr, s, 0, 0, size, false); }

}  // namespace render
