#include "render/video.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include "render/av_check.h"

namespace render {

struct VideoEncoder::State {
  VideoSettings settings;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  int64_t count = 0;
  bool header = false, finished = false;

  void drain(bool flush) {
    if (flush) av_check(avcodec_send_frame(codec, nullptr), "flush the encoder");
    while (true) {
      const int err = avcodec_receive_packet(codec, packet);
      if (err == AVERROR(EAGAIN) || err == AVERROR_EOF) return;
      av_check(err, "encode");
      if (packet->duration == 0) packet->duration = 1;  // one frame, so the last one counts too
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      av_check(av_interleaved_write_frame(format, packet), "write a packet");
    }
  }

  void close() {
    if (header && !finished) {
      finished = true;
      drain(true);
      av_check(av_write_trailer(format), "write the trailer");
    }
  }

  ~State() {
    try {
      close();
    } catch (const RenderError&) {
      // Destruction must not throw; the file may then be incomplete.
    }
    sws_freeContext(sws);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    if (format) {
      if (format->pb) avio_closep(&format->pb);
      avformat_free_context(format);
    }
  }
};

VideoEncoder::VideoEncoder(const std::string& path, const VideoSettings& settings)
    : s_(std::make_unique<State>()) {
  State& s = *s_;
  s.settings = settings;
  if (settings.width % 2 || settings.height % 2 || settings.width < 2 || settings.height < 2)
    throw RenderError("video: H.264 with yuv420p needs an even width and height, not " +
                      std::to_string(settings.width) + "x" + std::to_string(settings.height));
  av_log_set_level(AV_LOG_ERROR);
  av_check(avformat_alloc_output_context2(&s.format, nullptr, "mp4", path.c_str()), "set up MP4 output");
  const AVCodec* h264 = avcodec_find_encoder_by_name("libx264");
  if (!h264) throw RenderError("video: this FFmpeg has no libx264 encoder (Debian: libavcodec59 with libx264)");
  s.stream = avformat_new_stream(s.format, nullptr);
  s.codec = avcodec_alloc_context3(h264);
  if (!s.stream || !s.codec) throw RenderError("video: out of memory");
  s.codec->width = settings.width;
  s.codec->height = settings.height;
  s.codec->time_base = AVRational{1, settings.fps};
  s.codec->framerate = AVRational{settings.fps, 1};
  s.codec->pix_fmt = AV_PIX_FMT_YUV420P;
  s.codec->gop_size = 2 * settings.fps;
  if (s.format->oformat->flags & AVFMT_GLOBALHEADER) s.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  av_check(av_opt_set(s.codec->priv_data, "preset", settings.preset.c_str(), 0), "set preset " + settings.preset);
  av_check(av_opt_set(s.codec->priv_data, "crf", std::to_string(settings.crf).c_str(), 0), "set crf");
  av_check(avcodec_open2(s.codec, h264, nullptr), "open libx264");
  av_check(avcodec_parameters_from_context(s.stream->codecpar, s.codec), "copy codec parameters");
  s.stream->time_base = s.codec->time_base;
  write_mp4_header(s.format, path);
  s.header = true;
  s.frame = av_frame_alloc();
  s.packet = av_packet_alloc();
  s.frame->format = AV_PIX_FMT_YUV420P;
  s.frame->width = settings.width;
  s.frame->height = settings.height;
  av_check(av_frame_get_buffer(s.frame, 0), "allocate a frame");
  s.sws = sws_getContext(settings.width, settings.height, AV_PIX_FMT_RGBA, settings.width, settings.height,
                         AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr, nullptr, nullptr);
  if (!s.sws) throw RenderError("video: cannot convert RGBA to yuv420p");
}

VideoEncoder::~VideoEncoder() = default;

void VideoEncoder::add(const Image& img) {
  State& s = *s_;
  if (img.width != s.settings.width || img.height != s.settings.height)
    throw RenderError("video: frame is " + std::to_string(img.width) + "x" + std::to_string(img.height) +
                      ", the movie " + std::to_string(s.settings.width) + "x" + std::to_string(s.settings.height));
  av_check(av_frame_make_writable(s.frame), "make the frame writable");
  const uint8_t* src[1] = {img.rgba.data()};
  const int stride[1] = {img.width * 4};
  sws_scale(s.sws, src, stride, 0, img.height, s.frame->data, s.frame->linesize);
  s.frame->pts = s.count++;
  av_check(avcodec_send_frame(s.codec, s.frame), "encode a frame");
  s.drain(false);
}

void VideoEncoder::finish() { s_->close(); }

int64_t VideoEncoder::frames() const { return s_->count; }

}  // namespace render
