#include "render/contact_sheet.h"

#include <cairo.h>

#include <algorithm>
#include <cstring>

#include "render/cairo_handle.h"
#include "render/markup.h"

namespace render {
namespace {

// The picture's pixels onto the sheet's surface (cairo's native ARGB) at (x, y).
void paste(unsigned char* data, int stride, const Image& img, int x, int y) {
  for (int r = 0; r < img.height; ++r) {
    uint32_t* row = reinterpret_cast<uint32_t*>(data + static_cast<size_t>(y + r) * stride) + x;
    for (int c = 0; c < img.width; ++c) {
      const uint8_t* p = img.pixel(c, r);
      row[c] = 0xff000000u | (uint32_t(p[0]) << 16) | (uint32_t(p[1]) << 8) | uint32_t(p[2]);
    }
  }
}

}  // namespace

Image contact_sheet(const std::vector<SheetTile>& tiles, int columns) {
  int tw = 16, th = 16;
  size_t lines = 0;
  for (const SheetTile& t : tiles) {
    tw = std::max(tw, t.image.width), th = std::max(th, t.image.height);
    lines = std::max(lines, t.caption.size());
  }
  const int cols = std::max(1, std::min<int>(columns, std::max<size_t>(1, tiles.size())));
  const int rows = std::max<int>(1, (static_cast<int>(tiles.size()) + cols - 1) / cols);
  // Caption text scales with the tile (13 px under a 320 px thumbnail), 10 to 24 px.
  const double font = std::clamp(13.0 * tw / 320.0, 10.0, 24.0), line = 1.3 * font;
  const int gap = static_cast<int>(font), cell_w = tw + gap, cell_h = th + static_cast<int>(line * lines + 0.8 * font);
  const int width = cols * cell_w + gap, height = rows * cell_h + gap;
  CairoSurface surface = CairoSurface::image(CAIRO_FORMAT_RGB24, width, height);
  {
    CairoContext cr(surface);
    cairo_set_source_rgb(cr.get(), 1, 1, 1);
    cairo_paint(cr.get());
    cr.check("drawing the contact sheet");
  }
  unsigned char* data = const_cast<unsigned char*>(surface.data());
  for (size_t k = 0; k < tiles.size(); ++k) {
    const Image& img = tiles[k].image;
    const int x = gap + static_cast<int>(k % cols) * cell_w + (tw - img.width) / 2;
    const int y = gap + static_cast<int>(k / cols) * cell_h + (th - img.height) / 2;
    paste(data, surface.stride(), img, x, y);
  }
  cairo_surface_mark_dirty(surface.get());
  {
    CairoContext cr(surface);
    cairo_set_source_rgb(cr.get(), 0.12, 0.12, 0.14);
    for (size_t k = 0; k < tiles.size(); ++k) {
      const double cx = gap + static_cast<double>(k % cols) * cell_w + tw / 2.0;
      double y = gap + static_cast<double>(k / cols) * cell_h + th + 1.1 * font;
      for (size_t l = 0; l < tiles[k].caption.size(); ++l, y += line) {
        cairo_select_font_face(cr.get(), "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                               l == 0 ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
        draw_markup(cr.get(), tiles[k].caption[l], cx, y, font, 0.5);
      }
    }
    cr.check("drawing the contact sheet's captions");
  }
  Image out;
  out.width = width, out.height = height;
  out.rgba.resize(static_cast<size_t>(width) * height * 4);
  const unsigned char* px = surface.data();
  for (int r = 0; r < height; ++r) {
    const uint32_t* row = reinterpret_cast<const uint32_t*>(px + static_cast<size_t>(r) * surface.stride());
    for (int c = 0; c < width; ++c) {
      uint8_t* o = &out.rgba[(static_cast<size_t>(r) * width + c) * 4];
      o[0] = (row[c] >> 16) & 0xff, o[1] = (row[c] >> 8) & 0xff, o[2] = row[c] & 0xff, o[3] = 255;
    }
  }
  return out;
}

}  // namespace render
