// An 8-bit RGBA image, rows from the top.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace render {

struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;  // width * height * 4
  const uint8_t* pixel(int x, int y) const { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
};

using TextChunks = std::vector<std::pair<std::string, std::string>>;

// PNG through libpng: RGB, no time stamp (the same image gives the same bytes), text chunks
// (tEXt) for the scene and seed. compression: zlib level 0-9 (1 is fast, 6 zlib's default).
void write_png(const std::string& path, const Image& image, const TextChunks& text,
               int compression = 3);
Image read_png(const std::string& path, TextChunks* text = nullptr);
// The same from cairo's native RGB24 rows (B, G, R, unused bytes on little-endian machines),
// without a conversion pass.
void write_png_cairo(const std::string& path, const unsigned char* data, int width, int height,
                     int stride, const TextChunks& text, int compression = 1);

}  // namespace render
