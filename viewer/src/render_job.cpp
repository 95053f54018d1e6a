// The render loop. Three things overlap: the next frame's point cloud is read on a
// std::async task, this thread builds and draws the current frame, and FrameSink's worker
// encodes the previous one (PNG and/or the MP4 encoder).
#include "mot3d/viewer/render_job.hpp"

#include "mot3d/media/encode.hpp"
#include "mot3d/scene/events.hpp"
#include "mot3d/scene/label_layout.hpp"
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
  if (job.color_by) style.tracks.color_by = *job.color_by;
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
  /// `titles`: one panel per result set side by side (empty: one frame over the window).
  FrameDrawer(const RenderJob& job, const Style& style, double fps, double ground_z,
              std::vector<std::string> titles = {})
      : job_(job), style_(style), ground_z_(ground_z), renderer_(job.width, job.height), titles_(std::move(titles)) {
    for (std::size_t i = 0; i < std::max<std::size_t>(1, titles_.size()); ++i) panels_.emplace_back(style);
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

  /// Every frame in order, drawn or not: trails and camera follow all of them. One input
  /// per panel.
  void advance(const std::vector<FrameInput*>& in) {
    for (std::size_t p = 0; p < panels_.size(); ++p) {
      panels_[p].trails.update(*in[p], style_);
      panels_[p].rig.update(in[p]->ego, in[p]->time, style_.camera);
    }
  }
  void advance(FrameInput& in) { advance(std::vector<FrameInput*>{&in}); }

  /// `marks`: those of panel 0 (one panel), or one entry per panel (null: none).
  void draw(const std::vector<FrameInput*>& in, const std::vector<const std::vector<EventMark>*>& marks,
            std::chrono::steady_clock::time_point t0) {
    if (job_.stop && job_.stop->load()) throw std::runtime_error(job_.output_dir + ": interrupted");
    if (titles_.empty()) {
      FrameDrawing drawing = panel(0, *in[0], job_.width, job_.height, marks.empty() ? nullptr : marks[0]);
      renderer_.draw(drawing);
    } else {
      // Side by side: the same frame, cloud and camera, one result set per panel, titled.
      Page page;
      page.width = job_.width;
      page.height = job_.height;
      page.background = style_.background;
      const int n = static_cast<int>(panels_.size());
      for (int p = 0; p < n; ++p) {
        const std::size_t k = static_cast<std::size_t>(p);
        FrameDrawing d = panel(k, *in[k], job_.width / n, job_.height, k < marks.size() ? marks[k] : nullptr, titles_[k]);
        page.frames.push_back({std::move(d), Viewport{static_cast<double>(p) / n, 0, static_cast<double>(p + 1) / n, 1}});
      }
      renderer_.draw(page);
    }
    if (in[0]->points) ++stats_.frames_with_points;
    for (FrameInput* f : in) f->points.reset();  // keep memory flat over long sequences
    if (!frames_dir_.empty() || video_) {
      Image image = sink_->spare();
      renderer_.read_back(image);
      sink_->push(in[0]->frame, std::move(image));
    }
    for (VectorFormat f : job_.vector_formats)  // after the read-back: exporting renders again
      renderer_.export_vector(
          job_.output_dir + "/" + (extension(f) + 1) + "/" + frame_file_name(in[0]->frame, extension(f)), f, vector_);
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

  void draw(FrameInput& in, const std::vector<EventMark>* marks, std::chrono::steady_clock::time_point t0) {
    draw(std::vector<FrameInput*>{&in}, std::vector<const std::vector<EventMark>*>{marks}, t0);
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
  // What each panel's earlier frames leave: trails, identity colours, the camera, and where
  // each label was (so that a video does not flicker).
  struct PanelState {
    explicit PanelState(const Style& style) : trails(style.tracks.trail_frames) {}
    TrailBook trails;
    CameraRig rig;
    LabelLayout labels;
  };

  FrameDrawing panel(std::size_t p, const FrameInput& in, int width, int height, const std::vector<EventMark>* marks,
                     const std::string& title = {}) {
    PanelState& s = panels_[p];
    FrameDrawing d = build_frame(in, s.trails, s.rig.framing(), ground_z_, style_, width, height);
    if (marks) draw_event_marks(d, in, *marks, ground_z_);
    if (!title.empty()) {
      // The result set's name, centred at the bottom of its first view (the HUD holds the top).
      HudText t;
      t.text = title;
      t.font_px = static_cast<int>(std::lround((style_.hud.font_px + 4) * std::max(1.0, height / 720.0)));
      t.color = style_.hud.color;
      t.bold = true;
      const double vw = width * (d.views[0].viewport.x1 - d.views[0].viewport.x0);
      const double vh = height * (d.views[0].viewport.y1 - d.views[0].viewport.y0);
      const auto [w, h] = text_extent_px(title, t.font_px, true);
      t.x = std::max(0.0, 0.5 - 0.5 * w / vw);
      t.y = std::max(0.0, 1.0 - (h + 8) / vh);
      d.hud.push_back(t);
    }
    s.labels.layout(d);
    return d;
  }

  std::vector<std::string> titles_;
  std::vector<PanelState> panels_;
};

// `seq` is taken by value: its frames move into the scene inputs (one copy of the boxes).
RenderStats render_loaded(const RenderJob& job, const Style& style, io::Sequence seq, const RenderProgress& progress) {
  if (job.context_frames < 0) throw std::invalid_argument("--context must be >= 0 frames");
  std::vector<FrameInput> frames = scene_inputs(std::move(seq.frames));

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

// Two or more result sets side by side: one panel each, the same frames, cloud and camera.
RenderStats render_compare(const RenderJob& job, Style style, const RenderProgress& progress) {
  if (!job.trace.empty() || !job.only_kinds.empty() || !job.failures.empty())
    throw std::invalid_argument("--trace and --only-failures take one --tracks, not several");
  if (style.view == ViewMode::Both) style.view = ViewMode::Bev;  // panels side by side: one view each
  std::vector<io::Sequence> seqs;
  std::vector<std::string> titles;
  for (const auto& [name, path] : job.result_sets) {
    io::SequenceSources src = job.sources;
    src.tracks = path;
    if (src.sequence.empty() && !seqs.empty()) src.sequence = seqs.front().name;  // the first set's
    seqs.push_back(io::open_sequence(src));
    titles.push_back(name);
  }
  std::vector<std::vector<FrameInput>> frames;
  for (auto& q : seqs) frames.push_back(scene_inputs(std::move(q.frames)));
  for (std::size_t k = 1; k < seqs.size(); ++k) {
    const auto span = [&](std::size_t i) {
      return frames[i].empty() ? std::string("none")
                               : std::to_string(frames[i].front().frame) + "-" + std::to_string(frames[i].back().frame);
    };
    if (frames[k].size() != frames[0].size() || seqs[k].begin != seqs[0].begin ||
        (!frames[k].empty() && frames[k].front().frame != frames[0].front().frame))
      throw std::runtime_error("--tracks " + titles[0] + " (frames " + span(0) + ") and " + titles[k] + " (frames " +
                               span(k) + ") cover different frames; give --gt or --points, which fix the frames, or --frames");
    if (seqs[k].name != seqs[0].name)
      throw std::runtime_error("--tracks " + titles[0] + " and " + titles[k] + " are of different sequences (" +
                               seqs[0].name + ", " + seqs[k].name + "): give --sequence");
  }
  const io::Sequence& seq = seqs[0];
  const std::size_t first = seq.begin;
  if (first >= frames[0].size()) throw std::runtime_error("nothing to render");
  std::shared_ptr<const pointcloud::PointCloud> cloud = load_frame_points(seq, frames[0][first], style.points);
  const double ground_z = style.ground_z_m.value_or(estimate_ground_z(frames[0], cloud.get()));
  // Each set's failures in its own panel.
  std::vector<EventMarks> marks(seqs.size());
  for (std::size_t k = 0; k < seqs.size() && k < job.result_set_failures.size(); ++k)
    add_failure_marks(marks[k], job.result_set_failures[k], seq.name);
  FrameDrawer drawer(job, style, job.fps.value_or(seq.fps), ground_z, titles);
  const int total = static_cast<int>(frames[0].size() - first);
  for (std::size_t i = 0; i < frames[0].size(); ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<FrameInput*> in;
    for (auto& f : frames) in.push_back(&f[i]);
    drawer.advance(in);
    if (i < first) continue;
    if (i != first) cloud = load_frame_points(seq, frames[0][i], style.points);  // read once, drawn in every panel
    for (FrameInput* f : in) f->points = cloud;
    std::vector<const std::vector<EventMark>*> at(marks.size(), nullptr);
    for (std::size_t k = 0; k < marks.size(); ++k)
      if (const auto m = marks[k].find(frames[0][i].frame); m != marks[k].end()) at[k] = &m->second;
    drawer.draw(in, at, t0);
    if (progress) progress(drawer.frames(), total);
  }
  return drawer.finish();
}

}  // namespace

RenderStats run_render(const RenderJob& job, const RenderProgress& progress) {
  const Style style = job_style(job);
  if (job.result_sets.size() >= 2) return render_compare(job, style, progress);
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
