// The render loop. Three things overlap: the next frame's point cloud is read on a
// std::async task, this thread builds and draws the current frame, and FrameSink's worker
// encodes the previous one (PNG and/or the MP4 encoder).
#include "mot3d/viewer/render_job.hpp"

#include "mot3d/media/encode.hpp"
#include "mot3d/scene/events.hpp"
#include "mot3d/media/frame_sink.hpp"
#include "mot3d/viewer/renderer.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <future>
#include <thread>

namespace fs = std::filesystem;

namespace mot3d::viewer {

namespace {

// The job's checks and its style with the job's overrides.
Style job_style(const RenderJob& job) {
  if (job.output_dir.empty()) throw std::invalid_argument("an output folder is required");
  if (job.width < 16 || job.height < 16 || job.width > 16384 || job.height > 16384)
    throw std::invalid_argument("--size must be between 16x16 and 16384x16384 pixels");
  Style style = job.style_file.empty() ? Style{} : load_style(job.style_file);
  if (job.view) style.view = *job.view;
  if (job.dpi) style.dpi = job.dpi;
  if (job.camera_smoothing_s) style.camera.smoothing_s = *job.camera_smoothing_s;
  return style;
}

double median_of(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// The part of a render every frame goes through, whether the frames come from files
// (run_render) or one at a time (FrameStream): trails and camera, drawing, PNG/MP4 and
// vector output, timing.
class FrameDrawer {
 public:
  FrameDrawer(const RenderJob& job, const Style& style, double fps, double ground_z)
      : job_(job), style_(style), ground_z_(ground_z), renderer_(job.width, job.height),
        trails_(style.tracks.trail_frames) {
    // With a DPI the PDF page gets its printed size: W x H pixels are W x 72 / dpi points.
    vector_ = job.vector;
    if (style.dpi && vector_.pdf.page_width_points <= 0) {
      vector_.pdf.page_width_points = pixels_to_points(job.width, *style.dpi);
      vector_.pdf.page_height_points = pixels_to_points(job.height, *style.dpi);
    }
    fs::create_directories(job.output_dir);
    frames_dir_ = job.write_frames ? job.output_dir + "/frames" : "";
    if (!frames_dir_.empty()) fs::create_directories(frames_dir_);
    for (VectorFormat f : job.vector_formats) fs::create_directories(job.output_dir + "/" + (extension(f) + 1));
    if (!job.video.empty() && fs::path(job.video).has_parent_path()) fs::create_directories(fs::path(job.video).parent_path());
    stats_.context = renderer_.context_description();
    stats_.fps = fps;
    if (!job.video.empty()) {
      VideoOptions vo;
      vo.fps = fps;
      vo.codec = style.encode.video_codec;
      vo.preset = style.encode.video_preset;
      vo.crf = style.encode.video_crf;
      vo.stop = job.stop;
      video_ = std::make_unique<VideoWriter>(job.video, job.width, job.height, vo);
    }
    const bool overlap = job.overlap.value_or(std::thread::hardware_concurrency() >= 2);
    stats_.overlapped = overlap;
    sink_ = std::make_unique<FrameSink>(frames_dir_, style.encode.png_compression, video_.get(), overlap);
  }

  /// Every frame in order, drawn or not: trails and camera follow all of them.
  void advance(const FrameInput& in) {
    trails_.update(in, style_);
    rig_.update(in.ego, in.time, style_.camera);
  }

  void draw(FrameInput& in, const std::vector<EventMark>* marks, std::chrono::steady_clock::time_point t0) {
    if (job_.stop && job_.stop->load()) throw std::runtime_error(job_.output_dir + ": interrupted");
    FrameDrawing drawing = build_frame(in, trails_, rig_.framing(), ground_z_, style_, job_.width, job_.height);
    if (marks) draw_event_marks(drawing, in, *marks, ground_z_);
    if (in.points) ++stats_.frames_with_points;
    in.points.reset();  // keep memory flat over long sequences
    renderer_.draw(drawing);
    if (!frames_dir_.empty() || video_) sink_->push(in.frame, renderer_.read_back());
    for (VectorFormat f : job_.vector_formats)  // after the read-back: exporting renders again
      renderer_.export_vector(job_.output_dir + "/" + (extension(f) + 1) + "/" + frame_file_name(in.frame, extension(f)),
                              f, vector_);
    stats_.frame_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    ++stats_.frames;
  }

  /// Waits for the encoder and closes the video.
  RenderStats finish() {
    sink_->finish();
    stats_.median_encode_ms = median_of(sink_->encode_ms());
    sink_.reset();
    if (video_) video_->close();
    stats_.median_frame_ms = median_of(stats_.frame_ms);
    return stats_;
  }

  Renderer& renderer() { return renderer_; }
  const VectorOptions& vector() const { return vector_; }
  int frames() const { return stats_.frames; }

 private:
  const RenderJob& job_;
  const Style& style_;
  double ground_z_;
  VectorOptions vector_;
  std::string frames_dir_;
  Renderer renderer_;
  RenderStats stats_;
  std::unique_ptr<VideoWriter> video_;
  std::unique_ptr<FrameSink> sink_;
  TrailBook trails_;
  CameraRig rig_;
};

RenderStats render_loaded(const RenderJob& job, const Style& style, const io::Sequence& seq, const RenderProgress& progress) {
  if (job.context_frames < 0) throw std::invalid_argument("--context must be >= 0 frames");
  std::vector<FrameInput> frames = scene_inputs(seq);

  // Events to mark, and the frames to draw (all from seq.begin, or only around events).
  EventMarks marks;
  // Selecting termination / birth frames shows those marks too.
  const bool lifecycle = job.lifecycle_marks || job.only_kinds.count(MarkKind::Termination) ||
                         job.only_kinds.count(MarkKind::Birth);
  if (!job.trace.empty()) marks = marks_from_trace(io::read_trace(io::sequence_file_for(job.trace, seq.name, io::SequenceFile::Trace, "--trace")), seq.name, lifecycle);
  add_failure_marks(marks, job.failures, seq.name);
  std::vector<std::size_t> todo;
  {
    std::set<std::int64_t> wanted;
    if (!job.only_kinds.empty()) {
      wanted = frames_with_context(marks, job.only_kinds, job.context_frames, frames[seq.begin].frame,
                                   frames.back().frame);
      if (wanted.empty()) throw std::runtime_error("--only-failures: no frame of sequence " + seq.name +
                                                   " has an event of the requested kinds");
    }
    for (std::size_t i = seq.begin; i < frames.size(); ++i)
      if (wanted.empty() || wanted.count(frames[i].frame)) todo.push_back(i);
  }
  const std::size_t total = todo.size();

  std::shared_ptr<const pointcloud::PointCloud> first_cloud = load_frame_points(seq, frames[todo.front()], style.points);
  const double ground_z = style.ground_z_m.value_or(estimate_ground_z(frames, first_cloud.get()));
  FrameDrawer drawer(job, style, job.fps.value_or(seq.fps), ground_z);
  const bool overlap = job.overlap.value_or(std::thread::hardware_concurrency() >= 2);
  auto load = [&](std::size_t i) {
    return std::async(overlap ? std::launch::async : std::launch::deferred,
                      [&seq, &frames, &style, i] { return load_frame_points(seq, frames[i], style.points); });
  };
  std::future<std::shared_ptr<const pointcloud::PointCloud>> next;
  std::size_t k = 0;  // position in todo
  for (std::size_t i = 0; i < frames.size() && k < todo.size(); ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    FrameInput& in = frames[i];
    drawer.advance(in);
    if (i != todo[k]) continue;
    if (k == 0) in.points = std::move(first_cloud);
    else if (next.valid()) in.points = next.get();
    if (++k < todo.size() && !seq.cloud_files.empty()) next = load(todo[k]);
    const auto m = marks.find(in.frame);
    drawer.draw(in, m != marks.end() ? &m->second : nullptr, t0);
    if (progress) progress(drawer.frames(), static_cast<int>(total));
  }
  RenderStats stats = drawer.finish();

  if (job.trajectories) {
    const std::vector<FrameInput> range(frames.begin() + static_cast<std::ptrdiff_t>(seq.begin), frames.end());
    const FrameDrawing fig = build_trajectories(range, ground_z, style, job.width, job.height);
    write_png(job.output_dir + "/trajectories.png", drawer.renderer().render(fig), style.encode.png_compression);
    for (VectorFormat f : job.vector_formats)
      drawer.renderer().export_vector(job.output_dir + "/trajectories" + extension(f), f, drawer.vector());
  }
  return stats;
}

}  // namespace

RenderStats run_render(const RenderJob& job, const RenderProgress& progress) {
  const Style style = job_style(job);
  return render_loaded(job, style, io::open_sequence(job.sources), progress);
}

RenderStats render_sequence(const RenderJob& job, const io::Sequence& sequence, const RenderProgress& progress) {
  const Style style = job_style(job);
  return render_loaded(job, style, sequence, progress);
}

struct FrameStream::Impl {
  RenderJob job;
  Style style;
  io::Sequence sequence;  // name, calib, sensor transforms: no frames
  std::vector<FrameInput> pending;  // until the ground height is known
  std::unique_ptr<FrameDrawer> drawer;

  void start() {
    std::shared_ptr<const pointcloud::PointCloud> first = pending.empty() ? nullptr : pending.front().points;
    const double ground_z = style.ground_z_m.value_or(estimate_ground_z(pending, first.get()));
    drawer = std::make_unique<FrameDrawer>(job, style, job.fps.value_or(sequence.fps), ground_z);
    for (FrameInput& in : pending) draw(in);
    pending.clear();
  }
  void draw(FrameInput& in) {
    const auto t0 = std::chrono::steady_clock::now();
    drawer->advance(in);
    drawer->draw(in, nullptr, t0);
  }
};

FrameStream::FrameStream(const RenderJob& job, io::Sequence sequence) : impl_(std::make_unique<Impl>()) {
  impl_->job = job;
  impl_->style = job_style(job);
  impl_->sequence = std::move(sequence);
}

FrameStream::~FrameStream() = default;

void FrameStream::push(const io::SequenceFrame& frame, const pointcloud::PointCloud* sensor_cloud) {
  Impl& s = *impl_;
  FrameInput in;
  static_cast<io::SequenceFrame&>(in) = frame;
  if (sensor_cloud) in.points = prepare_points(*sensor_cloud, io::scene_from_sensor(s.sequence, frame), s.style.points);
  if (s.drawer) return s.draw(in);
  s.pending.push_back(std::move(in));
  if (s.pending.size() >= static_cast<std::size_t>(kGroundWindowFrames)) s.start();
}

RenderStats FrameStream::finish() {
  if (!impl_->drawer) impl_->start();
  return impl_->drawer->finish();
}

}  // namespace mot3d::viewer
