// Every libav error becomes a RenderError with its text (for the video encoder and the joiner).
#pragma once

extern "C" {
#include <libavutil/error.h>
}

#include <string>

#include "render/gl_functions.h"

namespace render {

inline void av_check(int err, const std::string& what) {
  if (err >= 0) return;
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(err, buf, sizeof buf);
  throw RenderError("video: " + what + ": " + buf);
}

}  // namespace render
