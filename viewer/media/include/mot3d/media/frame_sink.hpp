// Frame output: frames pushed here are written as PNG (atomically) and/or fed to a video
// encoder (VideoWriter::write). Asynchronous, a worker thread encodes frame N while N+1 renders (on the
// idle 2-core machine 50 ms instead of 57 ms per frame, bench/render_bench.cpp);
// synchronous, push() encodes on the caller's thread (simpler to reason about when the
// machine is busy with other work, where the extra thread competes with llvmpipe's).
#pragma once

#include "mot3d/media/encode.hpp"
#include "mot3d/scene/image.hpp"

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace mot3d::viewer {

class FrameSink {
 public:
  /// Receives each frame in order on the encoding thread (e.g. VideoWriter::write).
  using VideoInput = std::function<void(const Image&)>;
  /// frames_dir empty: no PNG files; video empty: no video. PNGs are DIR/NNNNNN.png.
  FrameSink(std::string frames_dir, int png_level, VideoInput video, bool async, std::size_t max_queued = 2);
  /// Convenience: frames go to `video` (null: none), which must outlive the sink.
  FrameSink(std::string frames_dir, int png_level, VideoWriter* video, bool async, std::size_t max_queued = 2);
  ~FrameSink();
  FrameSink(const FrameSink&) = delete;
  FrameSink& operator=(const FrameSink&) = delete;

  /// Queues a frame; blocks while max_queued frames wait. Rethrows a worker error.
  void push(std::int64_t frame, Image image);
  /// An image that a written frame left behind (empty at first): filling it and pushing it
  /// back reuses its memory instead of allocating and zeroing a new frame each time.
  Image spare();
  /// Waits until everything queued is written; rethrows the worker's first error.
  void finish();
  /// Milliseconds the worker spent on each frame (PNG + video write), in order.
  std::vector<double> encode_ms() const;

 private:
  void run();
  void encode(std::int64_t frame, const Image& image);
  void keep_spare(Image image);

  std::string dir_;
  PngEncoder png_;  // used by one thread at a time: the worker, or push() when synchronous
  VideoInput video_;
  std::size_t max_queued_;
  mutable std::mutex m_;
  std::condition_variable cv_;
  std::deque<std::pair<std::int64_t, Image>> queue_;
  std::vector<Image> spares_;
  std::vector<double> encode_ms_;
  bool async_;
  bool done_ = false, busy_ = false;
  std::exception_ptr error_;
  std::thread worker_;  // last: started (when async) once the members it uses exist
};

/// "000123.png" for frame 123.
std::string frame_file_name(std::int64_t frame, const char* extension);

}  // namespace mot3d::viewer
