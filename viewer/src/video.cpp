// MP4 output in-process: RGB frames -> libswscale (yuv420p) -> libavcodec (libx264) ->
// libavformat (MP4, faststart) -> a temporary file, renamed at close().
#include "mot3d/media/encode.hpp"

#include "ffmpeg_log.hpp"
#include "mot3d/strings.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace mot3d::viewer {

struct VideoWriter::Encoder {
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  SwsContext* sws = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  std::vector<std::uint8_t> scratch;  // the last rows (all of them for odd sizes), see to_yuv420p
  int even_w = 0, even_h = 0;

  ~Encoder() {
    av_packet_free(&packet);
    av_frame_free(&frame);
    sws_freeContext(sws);
    avcodec_free_context(&codec);
    if (format) avio_closep(&format->pb);
    avformat_free_context(format);
  }
};

namespace {

int on_interrupt(void* stop) {
  return stop && static_cast<const std::atomic<bool>*>(stop)->load() ? 1 : 0;
}

// Converts RGB rows into the yuv420p frame. swscale's SIMD converters read a little past
// the end of each row, so the last two rows (one chroma row) come from `scratch`, which
// has slack, never from the end of the caller's buffer. Odd sizes are padded in scratch by
// repeating the last column/row.
// Returns false if swscale refused a slice.
bool to_yuv420p(SwsContext* sws, const Image& in, int even_w, int even_h, std::vector<std::uint8_t>& scratch,
                AVFrame* out) {
  constexpr std::size_t kSlack = 64;  // bytes, as FFmpeg's own input buffers
  const std::size_t row = static_cast<std::size_t>(in.width) * 3, even_row = static_cast<std::size_t>(even_w) * 3;
  const int stride[1] = {static_cast<int>(even_row)};
  int first = 0;  // first row taken from scratch
  if (in.width == even_w && in.height == even_h) {
    first = even_h - 2;
    const std::uint8_t* src[1] = {in.rgb.data()};
    if (first > 0 && sws_scale(sws, src, stride, 0, first, out->data, out->linesize) <= 0) return false;
  }
  scratch.resize(even_row * static_cast<std::size_t>(even_h - first) + kSlack);
  for (int y = first; y < even_h; ++y) {
    const std::uint8_t* src = in.rgb.data() + row * static_cast<std::size_t>(std::min(y, in.height - 1));
    std::uint8_t* dst = scratch.data() + even_row * static_cast<std::size_t>(y - first);
    std::memcpy(dst, src, row);
    if (even_w != in.width) std::memcpy(dst + row, src + row - 3, 3);
  }
  const std::uint8_t* tail[1] = {scratch.data()};
  return sws_scale(sws, tail, stride, first, even_h - first, out->data, out->linesize) > 0;
}

}  // namespace

void VideoWriter::fail(const std::string& what, int av_error) {
  std::string msg = path_ + ": " + what;
  if (av_error < 0) msg += ": " + ffmpeg::error_text(av_error);
  const std::string said = ffmpeg::take_last_error();
  if (!said.empty() && msg.find(said) == std::string::npos) msg += " (FFmpeg: " + said + ")";
  enc_.reset();  // closes the temporary before it is removed
  temp_.discard();
  if (stop_ && stop_->load()) throw std::runtime_error(path_ + ": interrupted");
  throw std::runtime_error(msg);
}

VideoWriter::VideoWriter(std::string path, int width, int height, const VideoOptions& o)
    : path_(std::move(path)), temp_(path_, o.temporary), width_(width), height_(height), stop_(o.stop) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
    throw std::invalid_argument(path_ + ": video size must be 1..16384 pixels, got " + std::to_string(width) + "x" +
                                std::to_string(height));
  if (!(o.fps > 0) || o.fps > 1000) throw std::invalid_argument(path_ + ": video frame rate must be in (0, 1000]");
  ffmpeg::install_log_capture();
  ffmpeg::take_last_error();
  enc_ = std::make_unique<Encoder>();
  Encoder& e = *enc_;
  e.even_w = width + (width & 1);  // yuv420p has one chroma sample per 2x2 pixels
  e.even_h = height + (height & 1);
  const AVRational rate = av_d2q(o.fps, 100000);

  const AVCodec* codec = avcodec_find_encoder_by_name(o.codec.c_str());
  if (!codec) fail("encoder " + quoted_value(o.codec) + " is not in this libavcodec (Debian's has libx264)", 0);
  if (codec->type != AVMEDIA_TYPE_VIDEO) fail(quoted_value(o.codec) + " is not a video encoder", 0);
  bool yuv420 = !codec->pix_fmts;
  for (const AVPixelFormat* f = codec->pix_fmts; f && *f != AV_PIX_FMT_NONE; ++f) yuv420 |= *f == AV_PIX_FMT_YUV420P;
  if (!yuv420) fail("encoder " + quoted_value(o.codec) + " cannot encode yuv420p", 0);

  int rc = avformat_alloc_output_context2(&e.format, nullptr, "mp4", temp_.path().c_str());
  if (rc < 0) fail("cannot set up the MP4 muxer", rc);
  e.format->interrupt_callback.callback = on_interrupt;
  e.format->interrupt_callback.opaque = const_cast<std::atomic<bool>*>(stop_);

  e.codec = avcodec_alloc_context3(codec);  // applies the encoder's own defaults, as ffmpeg does
  if (!e.codec) fail("out of memory", AVERROR(ENOMEM));
  e.codec->width = e.even_w;
  e.codec->height = e.even_h;
  e.codec->pix_fmt = AV_PIX_FMT_YUV420P;
  e.codec->time_base = av_inv_q(rate);
  e.codec->framerate = rate;
  e.codec->thread_count = 0;  // automatic, like the ffmpeg program (libavcodec's default is 1)
  if (e.format->oformat->flags & AVFMT_GLOBALHEADER) e.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  AVDictionary* codec_opts = nullptr;
  av_dict_set(&codec_opts, "preset", o.preset.c_str(), 0);
  av_dict_set(&codec_opts, "crf", std::to_string(o.crf).c_str(), 0);
  rc = avcodec_open2(e.codec, codec, &codec_opts);
  const AVDictionaryEntry* unused = av_dict_get(codec_opts, "", nullptr, AV_DICT_IGNORE_SUFFIX);
  const std::string unused_key = unused ? unused->key : "";
  av_dict_free(&codec_opts);
  if (rc < 0)
    fail("cannot open encoder " + bounded_message(o.codec, kQuotedValueMax) + " (preset " + quoted_value(o.preset) + ", crf " + std::to_string(o.crf) + ")", rc);
  if (!unused_key.empty()) fail("encoder " + quoted_value(o.codec) + " has no option " + quoted_value(unused_key), 0);

  e.stream = avformat_new_stream(e.format, nullptr);
  if (!e.stream) fail("out of memory", AVERROR(ENOMEM));
  e.stream->time_base = e.codec->time_base;
  e.stream->avg_frame_rate = rate;
  rc = avcodec_parameters_from_context(e.stream->codecpar, e.codec);
  if (rc < 0) fail("cannot describe the video stream", rc);

  rc = avio_open2(&e.format->pb, temp_.path().c_str(), AVIO_FLAG_WRITE, &e.format->interrupt_callback, nullptr);
  if (rc < 0) fail("cannot create " + temp_.path(), rc);
  AVDictionary* mux_opts = nullptr;
  av_dict_set(&mux_opts, "movflags", "+faststart", 0);  // the index first: plays while downloading
  rc = avformat_write_header(e.format, &mux_opts);
  av_dict_free(&mux_opts);
  if (rc < 0) fail("cannot write the MP4 header", rc);

  e.sws = sws_getContext(e.even_w, e.even_h, AV_PIX_FMT_RGB24, e.even_w, e.even_h, AV_PIX_FMT_YUV420P, SWS_BICUBIC,
                         nullptr, nullptr, nullptr);
  e.frame = av_frame_alloc();
  e.packet = av_packet_alloc();
  if (!e.sws || !e.frame || !e.packet) fail("out of memory", AVERROR(ENOMEM));
  e.frame->format = AV_PIX_FMT_YUV420P;
  e.frame->width = e.even_w;
  e.frame->height = e.even_h;
  rc = av_frame_get_buffer(e.frame, 0);
  if (rc < 0) fail("cannot allocate a frame", rc);
}

VideoWriter::~VideoWriter() = default;  // enc_ closes the file, then temp_ removes it unless committed

// Moves every packet the encoder has ready into the file.
void VideoWriter::drain(bool flushing) {
  Encoder& e = *enc_;
  for (;;) {
    int rc = avcodec_receive_packet(e.codec, e.packet);
    if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return;
    if (rc < 0) fail(flushing ? "encoding the last frames" : "encoding frame " + std::to_string(frames_), rc);
    av_packet_rescale_ts(e.packet, e.codec->time_base, e.stream->time_base);
    e.packet->stream_index = e.stream->index;
    rc = av_interleaved_write_frame(e.format, e.packet);  // takes the packet's data
    if (rc < 0) fail("writing " + temp_.path(), rc);
  }
}

void VideoWriter::write(const Image& frame) {
  if (!enc_) throw std::logic_error(path_ + ": VideoWriter::write after close() or an error");
  if (frame.width != width_ || frame.height != height_)
    throw std::invalid_argument(path_ + ": frame size " + std::to_string(frame.width) + "x" +
                                std::to_string(frame.height) + " differs from the video's " + std::to_string(width_) +
                                "x" + std::to_string(height_));
  if (frame.rgb.size() != static_cast<std::size_t>(width_) * height_ * 3)
    throw std::invalid_argument(path_ + ": image size and pixel buffer disagree");
  if (stop_ && stop_->load()) fail("interrupted", 0);
  Encoder& e = *enc_;
  int rc = av_frame_make_writable(e.frame);  // the encoder may still hold the previous one
  if (rc < 0) fail("cannot allocate a frame", rc);
  if (!to_yuv420p(e.sws, frame, e.even_w, e.even_h, e.scratch, e.frame))
    fail("converting frame " + std::to_string(frames_) + " to yuv420p", 0);
  e.frame->pts = frames_;
  rc = avcodec_send_frame(e.codec, e.frame);
  if (rc < 0) fail("encoding frame " + std::to_string(frames_), rc);
  drain(false);
  ++frames_;
}

void VideoWriter::close() {
  if (temp_.committed()) return;
  if (!enc_) throw std::logic_error(path_ + ": VideoWriter::close after an error");
  if (stop_ && stop_->load()) fail("interrupted", 0);
  if (frames_ == 0) fail("no frames were written", 0);
  Encoder& e = *enc_;
  int rc = avcodec_send_frame(e.codec, nullptr);
  if (rc < 0) fail("encoding the last frames", rc);
  drain(true);
  rc = av_write_trailer(e.format);  // with faststart, also moves the index to the front
  if (rc < 0) fail("finishing " + temp_.path(), rc);
  rc = avio_closep(&e.format->pb);
  if (rc < 0) fail("closing " + temp_.path(), rc);
  enc_.reset();
  temp_.commit();
}

}  // namespace mot3d::viewer
