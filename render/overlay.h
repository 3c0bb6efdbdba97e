// Overlays drawn with cairo onto a rendered image: cell labels with motion arrows, the colour
// legend, and lines of text (time, phase, N, e, drive). Real fonts through FreeType.
#pragma once

#include "render/image.h"
#include "render/renderer.h"

namespace render {

void draw_overlays(Image& image, const Picture& picture);

}  // namespace render
