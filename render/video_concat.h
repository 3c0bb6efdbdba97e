// Joins MP4 movies made by VideoEncoder with the same settings (the segments of a movie made
// across checkpoints) into one, without decoding: packets copied, times shifted.
#pragma once

#include <string>
#include <vector>

namespace render {

// Throws RenderError when a part cannot be read or differs from the first (codec, size).
void concat_mp4(const std::vector<std::string>& parts, const std::string& path);

}  // namespace render
