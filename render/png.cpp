#include <png.h>

// libpng reports errors with longjmp; every object live across the setjmp below is only destroyed
// after it, never used, so the clobbering gcc warns of cannot happen.
#pragma GCC diagnostic ignored "-Wclobbered"

#include <csetjmp>
#include <cstdio>
#include <memory>

#include "render/render_error.h"
#include "render/image.h"

namespace render {
namespace {

struct File {
  FILE* f;
  ~File() {
    if (f) std::fclose(f);
  }
};

// libpng reports errors by longjmp to the setjmp in the calling function (the default handler);
// the message is kept here and turned into an exception there.
thread_local std::string png_message;
void png_error_message(png_structp png, png_const_charp message) {
  png_message = message;
  png_longjmp(png, 1);
}

}  // namespace

namespace {

// Writes rows given by row(y) (bytes as set up by setup) with the common settings.
template <class Setup, class Row>
void write_rows(const std::string& path, int width, int height, const TextChunks& text, int compression,
                Setup setup, Row row) {
  File file{std::fopen(path.c_str(), "wb")};
  if (!file.f) throw RenderError("cannot write " + path);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, png_error_message, nullptr);
  png_infop info = png_create_info_struct(png);
  struct Guard {
    png_structp* p;
    png_infop* i;
    ~Guard() { png_destroy_write_struct(p, i); }
  } guard{&png, &info};
  std::vector<png_text> chunks(text.size());
  if (setjmp(png_jmpbuf(png))) throw RenderError("PNG: " + png_message + " (" + path + ")");
  png_init_io(png, file.f);
  png_set_compression_level(png, compression);
  // Fast settings leave the rows unfiltered: zlib alone does well on flat backgrounds.
  png_set_filter(png, 0, compression <= 1 ? PNG_FILTER_NONE : PNG_ALL_FILTERS);
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  for (size_t i = 0; i < text.size(); ++i) {
    chunks[i].compression = PNG_TEXT_COMPRESSION_NONE;
    chunks[i].key = const_cast<char*>(text[i].first.c_str());
    chunks[i].text = const_cast<char*>(text[i].second.c_str());
    chunks[i].text_length = text[i].second.size();
  }
  if (!chunks.empty()) png_set_text(png, info, chunks.data(), static_cast<int>(chunks.size()));
  png_write_info(png, info);
  setup(png);
  for (int y = 0; y < height; ++y) png_write_row(png, row(y));
  png_write_end(png, nullptr);
}

}  // namespace

void write_png(const std::string& path, const Image& image, const TextChunks& text, int compression) {
  // RGBA rows: libpng drops the fourth byte.
  write_rows(path, image.width, image.height, text, compression,
             [](png_structp png) { png_set_filler(png, 0, PNG_FILLER_AFTER); },
             [&](int y) { return const_cast<uint8_t*>(image.pixel(0, y)); });
}

void write_png_cairo(const std::string& path, const unsigned char* data, int width, int height,
                     int stride, const TextChunks& text, int compression) {
  write_rows(path, width, height, text, compression,
             [](png_structp png) {
               png_set_filler(png, 0, PNG_FILLER_AFTER);
               png_set_bgr(png);
             },
             [&](int y) { return const_cast<unsigned char*>(data + static_cast<size_t>(y) * stride); });
}

Image read_png(const std::string& path, TextChunks* text) {
  File file{std::fopen(path.c_str(), "rb")};
  if (!file.f) throw RenderError("cannot read " + path);
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, png_error_message, nullptr);
  png_infop info = png_create_info_struct(png);
  struct Guard {
    png_structp* p;
    png_infop* i;
    ~Guard() { png_destroy_read_struct(p, i, nullptr); }
  } guard{&png, &info};
  Image img;
  if (setjmp(png_jmpbuf(png))) throw RenderError("PNG: " + png_message + " (" + path + ")");
  png_init_io(png, file.f);
  png_read_info(png, info);
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
  png_read_update_info(png, info);
  img.width = static_cast<int>(png_get_image_width(png, info));
  img.height = static_cast<int>(png_get_image_height(png, info));
  img.rgba.resize(static_cast<size_t>(img.width) * img.height * 4);
  for (int y = 0; y < img.height; ++y) png_read_row(png, &img.rgba[static_cast<size_t>(y) * img.width * 4], nullptr);
  if (text) {
    png_textp chunks = nullptr;
    int n = 0;
    png_get_text(png, info, &chunks, &n);
    for (int i = 0; i < n; ++i) text->emplace_back(chunks[i].key, chunks[i].text);
  }
  return img;
}

}  // namespace render
