// MP4 movies through FFmpeg's libavcodec and libavformat: H.264 (libx264), yuv420p, +faststart,
// frames given as RGBA images and converted with libswscale. No intermediate image files.
// finish() writes the trailer; a movie that is not finished (an exception, Ctrl-C) is still
// closed as a valid MP4 holding the frames encoded so far when the encoder is destroyed.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "render/image.h"

namespace render {

struct VideoSettings {
  int width = 1280, height = 720;  // even
  int fps = 30;
  int crf = 23;                     // x264 quality: 0 lossless .. 51 worst
  std::string preset = "veryfast";  // x264 speed preset
};

class VideoEncoder {
 public:
  // Throws RenderError (odd size, no libx264, cannot open the file).
  VideoEncoder(const std::string& path, const VideoSettings& settings);
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  void add(const Image& frame);  // the image must have the movie's size
  void finish();
  int64_t frames() const;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace render
