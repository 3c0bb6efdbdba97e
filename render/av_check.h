// Every libav error becomes a RenderError with its text, and the MP4 file's opening, shared by
// the video encoder and the joiner.
#pragma once

extern "C" {
#include <libavformat/avformat.h>
#include <libavutil/error.h>
}

#include <string>

#include "render/render_error.h"

namespace render {

inline void av_check(int err, const std::string& what) {
  if (err >= 0) return;
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(err, buf, sizeof buf);
  throw RenderError("video: " + what + ": " + buf);
}

// Opens path for the muxer and writes the MP4 header, its index moved to the front when the file
// is finished (+faststart: a browser plays it while it loads). The streams must be set up.
inline void write_mp4_header(AVFormatContext* format, const std::string& path) {
  av_check(avio_open(&format->pb, path.c_str(), AVIO_FLAG_WRITE), "open " + path);
  AVDictionary* options = nullptr;
  av_dict_set(&options, "movflags", "+faststart", 0);
  const int err = avformat_write_header(format, &options);
  av_dict_free(&options);
  av_check(err, "write the MP4 header");
}

}  // namespace render
