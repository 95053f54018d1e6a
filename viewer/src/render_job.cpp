// The render loop: frames are drawn on this thread while a worker thread encodes the
// previous frame (PNG and/or the ffmpeg pipe), so encoding overlaps rendering.
#include "mot3d/viewer/render_job.hpp"

#include "mot3d/viewer/encode.hpp"
#include "mot3d/viewer/renderer.hpp"
#include "mot3d/viewer/svg.hpp"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>

namespace fs = std::filesystem;

namespace mot3d::viewer {

namespace {

std::string frame_name(std::int64_t frame, const char* ext) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%06lld%s", static_cast<long long>(frame), ext);
  return buf;
}

// One-slot-deep encoder thread: push() blocks while two frames are waiting.
class FrameSink {
 public:
  FrameSink(std::string frames_dir, int png_level, VideoWriter* video)
      : dir_(std::move(frames_dir)), level_(png_level), video_(video), worker_([this] { run(); }) {}
  ~FrameSink() {
    {
      std::lock_guard<std::mutex> lk(m_);
      done_ = true;
    }
    cv_.notify_all();
    worker_.join();
  }

  void push(std::int64_t frame, Image img) {
    std::unique_lock<std::mutex> lk(m_);
    cv_.wait(lk, [&] { return queue_.size() < 2 || error_; });
    if (error_) std::rethrow_exception(error_);
    queue_.push_back({frame, std::move(img)});
    cv_.notify_all();
  }

  // Waits until everything pushed is written; rethrows the worker's first error.
  void finish() {
    std::unique_lock<std::mutex> lk(m_);
    cv_.wait(lk, [&] { return (queue_.empty() && !busy_) || error_; });
    if (error_) std::rethrow_exception(error_);
  }

 private:
  void run() {
    for (;;) {
      std::pair<std::int64_t, Image> item;
      {
        std::unique_lock<std::mutex> lk(m_);
        cv_.wait(lk, [&] { return !queue_.empty() || done_; });
        if (queue_.empty()) return;
        item = std::move(queue_.front());
        queue_.pop_front();
        busy_ = true;
      }
      try {
        if (!dir_.empty()) write_png(dir_ + "/" + frame_name(item.first, ".png"), item.second, level_);
        if (video_) video_->write(item.second);
      } catch (...) {
        std::lock_guard<std::mutex> lk(m_);
        if (!error_) error_ = std::current_exception();
      }
      {
        std::lock_guard<std::mutex> lk(m_);
        busy_ = false;
      }
      cv_.notify_all();
    }
  }

  std::string dir_;
  int level_;
  VideoWriter* video_;
  std::mutex m_;
  std::condition_variable cv_;
  std::deque<std::pair<std::int64_t, Image>> queue_;
  bool done_ = false, busy_ = false;
  std::exception_ptr error_;
  std::thread worker_;  // last: starts after the members it uses exist
};

}  // namespace

RenderStats run_render(const RenderJob& job, const RenderProgress& progress) {
  if (job.output_dir.empty()) throw std::invalid_argument("an output folder is required");
  if (job.width < 16 || job.height < 16 || job.width > 16384 || job.height > 16384)
    throw std::invalid_argument("--size must be between 16x16 and 16384x16384 pixels");
  Style style = job.style_file.empty() ? Style{} : load_style(job.style_file);
  if (job.view) style.view = *job.view;

  Sequence seq = load_sequence(job.sources);
  const std::size_t total = seq.frames.size() - seq.begin;
  const double fps = job.fps.value_or(seq.fps);

  std::shared_ptr<const io::PointCloud> first_cloud;
  if (!seq.point_files.empty()) first_cloud = load_frame_points(seq, seq.frames[seq.begin], style.points);
  const double ground_z = style.ground_z_m.value_or(estimate_ground_z(seq.frames, first_cloud.get()));

  fs::create_directories(job.output_dir);
  const std::string frames_dir = job.write_frames ? job.output_dir + "/frames" : "";
  if (!frames_dir.empty()) fs::create_directories(frames_dir);
  if (job.write_svg) fs::create_directories(job.output_dir + "/svg");
  if (!job.video.empty() && fs::path(job.video).has_parent_path()) fs::create_directories(fs::path(job.video).parent_path());

  Renderer renderer(job.width, job.height);
  RenderStats stats;
  stats.context = renderer.context_description();
  stats.fps = fps;

  std::unique_ptr<VideoWriter> video;
  if (!job.video.empty()) {
    VideoOptions vo;
    vo.fps = fps;
    vo.codec = style.encode.video_codec;
    vo.preset = style.encode.video_preset;
    vo.crf = style.encode.video_crf;
    video = std::make_unique<VideoWriter>(job.video, job.width, job.height, vo);
  }

  TrailBook trails(style.tracks.trail_frames);
  CameraRig rig;
  std::vector<double> frame_ms;
  {
    FrameSink sink(frames_dir, style.encode.png_compression, video.get());
    for (std::size_t i = 0; i < seq.frames.size(); ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      FrameInput& in = seq.frames[i];
      trails.update(in, style);
      rig.update(in.ego, in.time, style.camera);
      if (i < seq.begin) continue;
      in.points = (i == seq.begin && first_cloud) ? first_cloud : load_frame_points(seq, in, style.points);
      const FrameDrawing drawing = build_frame(in, trails, rig.framing(), ground_z, style, job.width, job.height);
      in.points.reset();  // keep memory flat over long sequences
      renderer.draw(drawing);
      if (job.write_svg) write_svg(job.output_dir + "/svg/" + frame_name(in.frame, ".svg"), drawing);
      if (!frames_dir.empty() || video) sink.push(in.frame, renderer.read_back());
      frame_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      ++stats.frames;
      if (progress) progress(stats.frames, static_cast<int>(total));
    }
    sink.finish();
  }
  if (video) video->close();

  if (job.trajectories) {
    const std::vector<FrameInput> range(seq.frames.begin() + static_cast<std::ptrdiff_t>(seq.begin), seq.frames.end());
    const FrameDrawing fig = build_trajectories(range, ground_z, style, job.width, job.height);
    write_png(job.output_dir + "/trajectories.png", renderer.render(fig), style.encode.png_compression);
    write_svg(job.output_dir + "/trajectories.svg", fig);
  }
  if (!frame_ms.empty()) {
    std::nth_element(frame_ms.begin(), frame_ms.begin() + frame_ms.size() / 2, frame_ms.end());
    stats.median_frame_ms = frame_ms[frame_ms.size() / 2];
  }
  return stats;
}

}  // namespace mot3d::viewer
