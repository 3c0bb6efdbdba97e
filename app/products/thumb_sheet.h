// What a batch of thumbnails is called and how it is shown together: file names derived from each
// input's whole path (so that inputs never collide), captions (file, drive, N, e, moment), and a
// contact sheet as PNG and as HTML beside it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "render/image.h"

namespace app {

// "out/fig4/fig4.h5" -> "out-fig4-fig4.h5.png": the path's folders and file joined by '-', with
// its root and "." dropped and ".." said "up". Names still equal (the same input twice) get -2, -3.
std::vector<std::string> thumb_names(const std::vector<std::string>& inputs);

// A caption's plot markup as HTML, every other character escaped: V_e -> V<sub>e</sub>,
// T_{+} -> T<sub>+</sub>, x^2 -> x<sup>2</sup>; a '_' or '^' at the end stays as it is.
std::string html_markup(const std::string& s);

struct Thumb {
  std::string input;
  std::filesystem::path file;         // the thumbnail written
  std::vector<std::string> caption;   // file, drive with N and e, moment
  render::Image image;
};

// sheet: FILE.png; FILE.html is written beside it, linking each thumbnail by a relative path.
// Existing files are kept unless force. Throws on a file that cannot be written.
void write_sheet(const std::vector<Thumb>& thumbs, const std::filesystem::path& sheet, bool force);

}  // namespace app
