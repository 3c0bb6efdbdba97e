#include "render/video_concat.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include <algorithm>
#include <memory>

#include "render/av_check.h"

namespace render {
namespace {

struct Input {
  AVFormatContext* ctx = nullptr;
  explicit Input(const std::string& path) {
    av_check(avformat_open_input(&ctx, path.c_str(), nullptr, nullptr), "open " + path);
    try {
      av_check(avformat_find_stream_info(ctx, nullptr), "read " + path);
      if (ctx->nb_streams != 1 || ctx->streams[0]->codecpar->codec_id != AV_CODEC_ID_H264)
        throw RenderError("video: " + path + " is not a movie of vibrobox (one H.264 stream)");
    } catch (...) {
      avformat_close_input(&ctx);  // the destructor does not run for a constructor that throws
      throw;
    }
  }
  ~Input() { avformat_close_input(&ctx); }
  AVStream* stream() const { return ctx->streams[0]; }
};

struct Output {
  AVFormatContext* ctx = nullptr;
  bool header = false;
  ~Output() {
    if (!ctx) return;
    if (ctx->pb) avio_closep(&ctx->pb);
    avformat_free_context(ctx);
  }
};

struct Packet {
  AVPacket* p = av_packet_alloc();
  ~Packet() { av_packet_free(&p); }
};

}  // namespace

void concat_mp4(const std::vector<std::string>& parts, const std::string& path) {
  if (parts.empty()) throw RenderError("video: no parts to join into " + path);
  av_log_set_level(AV_LOG_ERROR);
  Output out;
  AVStream* os = nullptr;
  int64_t offset = 0;  // where the next part begins, in the output's time base
  Packet pkt;
  for (const std::string& part : parts) {
    Input in(part);
    const AVCodecParameters* par = in.stream()->codecpar;
    if (!out.ctx) {
      // The output takes the first part's stream as it is.
      av_check(avformat_alloc_output_context2(&out.ctx, nullptr, "mp4", path.c_str()), "set up MP4 output");
      os = avformat_new_stream(out.ctx, nullptr);
      if (!os) throw RenderError("video: out of memory");
      av_check(avcodec_parameters_copy(os->codecpar, par), "copy codec parameters");
      os->codecpar->codec_tag = 0;
      os->time_base = in.stream()->time_base;
      os->avg_frame_rate = in.stream()->avg_frame_rate;
      write_mp4_header(out.ctx, path);
    } else if (par->width != os->codecpar->width || par->height != os->codecpar->height) {
      throw RenderError("video: " + part + " is not of the size of the movie's first part");
    }
    int64_t end = offset;
    while (true) {
      const int err = av_read_frame(in.ctx, pkt.p);
      if (err == AVERROR_EOF) break;
      av_check(err, "read " + part);
      // Into the output's time base, shifted to follow the previous parts.
      av_packet_rescale_ts(pkt.p, in.stream()->time_base, os->time_base);
      if (pkt.p->pts != AV_NOPTS_VALUE) pkt.p->pts += offset;
      if (pkt.p->dts != AV_NOPTS_VALUE) pkt.p->dts += offset;
      end = std::max(end, pkt.p->pts + pkt.p->duration);
      pkt.p->stream_index = 0;
      pkt.p->pos = -1;
      av_check(av_interleaved_write_frame(out.ctx, pkt.p), "write a packet to " + path);
    }
    offset = end;
  }
  av_check(av_write_trailer(out.ctx), "write the trailer of " + path);
}

}  // namespace render
