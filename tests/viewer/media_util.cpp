#include "media_util.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <memory>

namespace mot3d::test {

namespace {

std::string av_text(int rc) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(rc, buf, sizeof buf);
  return buf;
}

struct Decoder {
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVFrame* frame = av_frame_alloc();
  AVPacket* packet = av_packet_alloc();
  SwsContext* sws = nullptr;
  ~Decoder() {
    sws_freeContext(sws);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    avformat_close_input(&format);
  }
};

// Moves every decoded frame out of the decoder, as RGB24.
int receive_all(Decoder& d, DecodedMedia& out) {
  for (;;) {
    const int rc = avcodec_receive_frame(d.codec, d.frame);
    if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return 0;
    if (rc < 0) return rc;
    const auto fmt = static_cast<AVPixelFormat>(d.frame->format);
    out.pix_fmt = av_get_pix_fmt_name(fmt);
    d.sws = sws_getCachedContext(d.sws, d.frame->width, d.frame->height, fmt, d.frame->width, d.frame->height,
                                 AV_PIX_FMT_RGB24, SWS_POINT, nullptr, nullptr, nullptr);
    if (!d.sws) return AVERROR(EINVAL);
    // Into a frame FFmpeg allocates: its SIMD converters need its stride and padding.
    std::unique_ptr<AVFrame, void (*)(AVFrame*)> conv(av_frame_alloc(), [](AVFrame* f) { av_frame_free(&f); });
    conv->format = AV_PIX_FMT_RGB24;
    conv->width = d.frame->width;
    conv->height = d.frame->height;
    if (const int rc = av_frame_get_buffer(conv.get(), 0); rc < 0) return rc;
    sws_scale(d.sws, d.frame->data, d.frame->linesize, 0, d.frame->height, conv->data, conv->linesize);
    const std::size_t row = static_cast<std::size_t>(d.frame->width) * 3;
    std::vector<std::uint8_t> rgb(row * static_cast<std::size_t>(d.frame->height));
    for (int y = 0; y < d.frame->height; ++y)
      std::copy_n(conv->data[0] + static_cast<std::ptrdiff_t>(conv->linesize[0]) * y, row,
                  rgb.data() + row * static_cast<std::size_t>(y));
    out.frames.push_back(std::move(rgb));
    av_frame_unref(d.frame);
  }
}

}  // namespace

DecodedMedia decode_media(const std::string& path) {
  DecodedMedia out;
  Decoder d;
  av_log_set_level(AV_LOG_QUIET);
  int rc = avformat_open_input(&d.format, path.c_str(), nullptr, nullptr);
  if (rc < 0) return out.error = path + ": " + av_text(rc), out;
  if ((rc = avformat_find_stream_info(d.format, nullptr)) < 0) return out.error = path + ": " + av_text(rc), out;
  const AVCodec* codec = nullptr;
  const int stream = av_find_best_stream(d.format, AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
  if (stream < 0) return out.error = path + ": no video stream", out;
  const AVStream* st = d.format->streams[stream];
  out.container = d.format->iformat->name;
  out.codec = avcodec_get_name(st->codecpar->codec_id);
  out.width = st->codecpar->width;
  out.height = st->codecpar->height;
  out.frame_rate_num = st->avg_frame_rate.num;
  out.frame_rate_den = st->avg_frame_rate.den;
  d.codec = avcodec_alloc_context3(codec);
  avcodec_parameters_to_context(d.codec, st->codecpar);
  if ((rc = avcodec_open2(d.codec, codec, nullptr)) < 0) return out.error = path + ": " + av_text(rc), out;
  while (av_read_frame(d.format, d.packet) >= 0) {
    if (d.packet->stream_index == stream) {
      rc = avcodec_send_packet(d.codec, d.packet);
      if (rc < 0 || (rc = receive_all(d, out)) < 0) return out.error = path + ": " + av_text(rc), out;
    }
    av_packet_unref(d.packet);
  }
  avcodec_send_packet(d.codec, nullptr);
  if ((rc = receive_all(d, out)) < 0) out.error = path + ": " + av_text(rc);
  return out;
}

std::string probe_video(const std::string& path) {
  const DecodedMedia m = decode_media(path);
  if (!m.error.empty()) return m.error;
  return m.codec + "," + std::to_string(m.width) + "," + std::to_string(m.height) + "," + m.pix_fmt + "," +
         std::to_string(m.frames.size());
}

std::string decode_png_rgb(const std::string& path) {
  const DecodedMedia m = decode_media(path);
  if (!m.error.empty() || m.frames.size() != 1 || m.codec != "png") return "";
  return std::string(m.frames[0].begin(), m.frames[0].end());
}

}  // namespace mot3d::test
