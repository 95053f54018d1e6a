// Image outputs: PNG files (libdeflate, written atomically) and H.264 MP4 encoded in-process
// through FFmpeg's libraries (libavcodec + libx264, libavformat, libswscale).
#pragma once

#include "mot3d/scene/image.hpp"
#include "mot3d/media/temporary_file.hpp"

#include <atomic>
#include <memory>
#include <string>

namespace mot3d::viewer {

/// PNG encoding that keeps its compressor and buffers from one image to the next: a video's
/// frames then cost no allocation, zeroing or page faults (~2.7 MB each at 1280x720).
class PngEncoder {
 public:
  /// `level` is libdeflate's 0..12 (0 = stored).
  explicit PngEncoder(int level);
  ~PngEncoder();
  PngEncoder(const PngEncoder&) = delete;
  PngEncoder& operator=(const PngEncoder&) = delete;
  /// PNG bytes of an RGB image, valid until the next call.
  const std::string& encode(const Image& image);
  /// Writes a PNG atomically (temporary file, then rename).
  void write(const std::string& path, const Image& image);

 private:
  struct Buffers;
  std::unique_ptr<Buffers> b_;
};

/// PNG bytes of an RGB image. `level` is libdeflate's 0..12 (0 = stored).
std::string encode_png(const Image& image, int level);
/// Writes a PNG atomically (temporary file, then rename).
void write_png(const std::string& path, const Image& image, int level);

struct VideoOptions {
  double fps = 10;                  ///< frames per second, (0, 1000]
  std::string codec = "libx264";    ///< a libavcodec encoder name
  std::string preset = "superfast"; ///< encoder option `preset` (x264: ultrafast .. veryslow)
  int crf = 20;                     ///< encoder option `crf` (x264: 0 lossless .. 51)
  /// Where the MP4 is encoded before close() renames it onto the final path; empty:
  /// `<path>.tmp.<pid>`. Same file system as `path` (rename, not copy).
  std::string temporary;
  /// Polled before each frame and inside FFmpeg's I/O: once true, write()/close() throw
  /// "<path>: interrupted" and the temporary is removed. Set by a SIGINT/SIGTERM handler.
  const std::atomic<bool>* stop = nullptr;
};

/// H.264 MP4 (yuv420p, plays in browsers; `faststart`: the index is at the front) encoded
/// in-process with libavcodec/libavformat into a temporary file; close() renames it onto
/// `path`. Odd widths/heights are padded to even by repeating the last column/row. Every
/// error is one std::runtime_error "<path>: <what>: <FFmpeg's message>"; after an error, or
/// when destroyed without close(), the temporary is gone and `path` is untouched.
/// Not thread-safe: one thread at a time (FrameSink's worker).
class VideoWriter {
 public:
  VideoWriter(std::string path, int width, int height, const VideoOptions& options);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Encodes one RGB frame of the constructor's size.
  void write(const Image& frame);
  /// Flushes the encoder, finishes the MP4 and renames it onto path(). Idempotent once it
  /// succeeded; after an error (already thrown by write() or close()) it throws logic_error.
  void close();
  int frames_written() const { return frames_; }
  const std::string& path() const { return path_; }
  const std::string& temporary_path() const { return temp_.path(); }

 private:
  struct Encoder;  // FFmpeg state, kept out of this header
  std::string path_;
  TemporaryFile temp_;
  int width_, height_;
  int frames_ = 0;
  const std::atomic<bool>* stop_;
  std::unique_ptr<Encoder> enc_;
  [[noreturn]] void fail(const std::string& what, int av_error);
  void drain(bool flushing);
};

}  // namespace mot3d::viewer
