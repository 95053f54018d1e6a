// Image outputs: PNG files (libdeflate, written atomically) and H.264 MP4 through the ffmpeg
// program fed raw RGB frames on a pipe.
#pragma once

#include "mot3d/viewer/image.hpp"

#include <memory>
#include <string>
#include <sys/types.h>

namespace mot3d::viewer {

/// PNG bytes of an RGB image. `level` is libdeflate's 0..12 (0 = stored).
std::string encode_png(const Image& image, int level);
/// Writes a PNG atomically (temporary file, then rename).
void write_png(const std::string& path, const Image& image, int level);

struct VideoOptions {
  double fps = 10;
  std::string codec = "libx264";
  std::string preset = "veryfast";
  int crf = 20;
  std::string ffmpeg = "ffmpeg";  ///< program, looked up on PATH
};

/// Streams frames into `ffmpeg`, which writes an MP4 (yuv420p, plays in browsers) to a
/// temporary file; close() waits for ffmpeg and renames it onto `path`. Destroyed without
/// close(), ffmpeg is stopped and the temporary removed.
class VideoWriter {
 public:
  VideoWriter(const std::string& path, int width, int height, const VideoOptions& options);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  void write(const Image& frame);
  void close();
  int frames_written() const { return frames_; }

 private:
  std::string path_, temp_, log_;
  int width_, height_;
  int fd_ = -1;
  pid_t pid_ = -1;
  int frames_ = 0;
  void fail(const std::string& what);
};

}  // namespace mot3d::viewer
