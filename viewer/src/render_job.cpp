// The render loop. Three things overlap: the next frame's point cloud is read on a
// std::async task, this thread builds and draws the current frame, and FrameSink's worker
// encodes the previous one (PNG and/or the MP4 encoder).
#include "mot3d/viewer/render_job.hpp"

#include "mot3d/viewer/encode.hpp"
#include "mot3d/viewer/events.hpp"
#include "mot3d/viewer/frame_sink.hpp"
#include "mot3d/viewer/renderer.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <future>
#include <thread>

namespace fs = std::filesystem;

namespace mot3d::viewer {

namespace {

// A trace file, or DIR/SSSS.trace.jsonl for the sequence being drawn.
std::string trace_file(const std::string& path, const std::string& sequence) {
  if (!fs::is_directory(path)) {
    if (!fs::exists(path)) throw std::runtime_error("--trace: " + path + " does not exist");
    return path;
  }
  const std::string f = path + "/" + sequence + ".trace.jsonl";
  if (!fs::exists(f)) throw std::runtime_error("--trace: no " + sequence + ".trace.jsonl in " + path);
  return f;
}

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

RenderStats render_loaded(const RenderJob& job, const Style& style, Sequence& seq, const RenderProgress& progress) {
  if (job.context_frames < 0) throw std::invalid_argument("--context must be >= 0 frames");

  // With a DPI the PDF page gets its printed size: W x H pixels are W x 72 / dpi points.
  VectorOptions vector = job.vector;
  if (style.dpi && vector.pdf.page_width_points <= 0) {
    vector.pdf.page_width_points = pixels_to_points(job.width, *style.dpi);
    vector.pdf.page_height_points = pixels_to_points(job.height, *style.dpi);
  }

  // Events to mark, and the frames to draw (all from seq.begin, or only around events).
  EventMarks marks;
  // Selecting termination / birth frames shows those marks too.
  const bool lifecycle = job.lifecycle_marks || job.only_kinds.count(MarkKind::Termination) ||
                         job.only_kinds.count(MarkKind::Birth);
  if (!job.trace.empty()) marks = marks_from_trace(io::read_trace(trace_file(job.trace, seq.name)), seq.name, lifecycle);
  if (job.failures) add_failure_marks(marks, *job.failures, seq.name);
  std::vector<std::size_t> todo;
  {
    std::set<std::int64_t> wanted;
    if (!job.only_kinds.empty()) {
      wanted = frames_with_context(marks, job.only_kinds, job.context_frames, seq.frames[seq.begin].frame,
                                   seq.frames.back().frame);
      if (wanted.empty()) throw std::runtime_error("--only-failures: no frame of sequence " + seq.name +
                                                   " has an event of the requested kinds");
    }
    for (std::size_t i = seq.begin; i < seq.frames.size(); ++i)
      if (wanted.empty() || wanted.count(seq.frames[i].frame)) todo.push_back(i);
  }
  const std::size_t total = todo.size();
  const double fps = job.fps.value_or(seq.fps);

  std::shared_ptr<const io::PointCloud> first_cloud;
  if (!seq.point_files.empty()) first_cloud = load_frame_points(seq, seq.frames[todo.front()], style.points);
  const double ground_z = style.ground_z_m.value_or(estimate_ground_z(seq.frames, first_cloud.get()));

  fs::create_directories(job.output_dir);
  const std::string frames_dir = job.write_frames ? job.output_dir + "/frames" : "";
  if (!frames_dir.empty()) fs::create_directories(frames_dir);
  for (VectorFormat f : job.vector_formats) fs::create_directories(job.output_dir + "/" + (extension(f) + 1));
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
    vo.stop = job.stop;
    video = std::make_unique<VideoWriter>(job.video, job.width, job.height, vo);
  }

  const bool overlap = job.overlap.value_or(std::thread::hardware_concurrency() >= 2);
  stats.overlapped = overlap;
  TrailBook trails(style.tracks.trail_frames);
  CameraRig rig;
  std::vector<double>& frame_ms = stats.frame_ms;
  auto load = [&](std::size_t i) {
    return std::async(overlap ? std::launch::async : std::launch::deferred,
                      [&seq, &style, i] { return load_frame_points(seq, seq.frames[i], style.points); });
  };
  {
    FrameSink sink(frames_dir, style.encode.png_compression, video.get(), overlap);
    std::future<std::shared_ptr<const io::PointCloud>> next;
    std::size_t k = 0;  // position in todo
    for (std::size_t i = 0; i < seq.frames.size() && k < todo.size(); ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      FrameInput& in = seq.frames[i];
      trails.update(in, style);
      rig.update(in.ego, in.time, style.camera);
      if (i != todo[k]) continue;
      if (job.stop && job.stop->load()) throw std::runtime_error(job.output_dir + ": interrupted");
      if (k == 0) in.points = std::move(first_cloud);
      else if (next.valid()) in.points = next.get();
      if (++k < todo.size() && !seq.point_files.empty()) next = load(todo[k]);
      FrameDrawing drawing = build_frame(in, trails, rig.framing(), ground_z, style, job.width, job.height);
      if (const auto m = marks.find(in.frame); m != marks.end()) draw_event_marks(drawing, in, m->second, ground_z);
      if (in.points) ++stats.frames_with_points;
      in.points.reset();  // keep memory flat over long sequences
      renderer.draw(drawing);
      if (!frames_dir.empty() || video) sink.push(in.frame, renderer.read_back());
      for (VectorFormat f : job.vector_formats)  // after the read-back: exporting renders again
        renderer.export_vector(job.output_dir + "/" + (extension(f) + 1) + "/" + frame_file_name(in.frame, extension(f)),
                               f, vector);
      frame_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      ++stats.frames;
      if (progress) progress(stats.frames, static_cast<int>(total));
    }
    sink.finish();
    auto enc = sink.encode_ms();
    if (!enc.empty()) {
      std::nth_element(enc.begin(), enc.begin() + enc.size() / 2, enc.end());
      stats.median_encode_ms = enc[enc.size() / 2];
    }
  }
  if (video) video->close();

  if (job.trajectories) {
    const std::vector<FrameInput> range(seq.frames.begin() + static_cast<std::ptrdiff_t>(seq.begin), seq.frames.end());
    const FrameDrawing fig = build_trajectories(range, ground_z, style, job.width, job.height);
    write_png(job.output_dir + "/trajectories.png", renderer.render(fig), style.encode.png_compression);
    for (VectorFormat f : job.vector_formats)
      renderer.export_vector(job.output_dir + "/trajectories" + extension(f), f, vector);
  }
  if (!frame_ms.empty()) {
    std::nth_element(frame_ms.begin(), frame_ms.begin() + frame_ms.size() / 2, frame_ms.end());
    stats.median_frame_ms = frame_ms[frame_ms.size() / 2];
  }
  return stats;
}

}  // namespace

RenderStats run_render(const RenderJob& job, const RenderProgress& progress) {
  const Style style = job_style(job);
  Sequence seq = load_sequence(job.sources);
  return render_loaded(job, style, seq, progress);
}

RenderStats render_sequence(const RenderJob& job, Sequence sequence, const RenderProgress& progress) {
  const Style style = job_style(job);
  return render_loaded(job, style, sequence, progress);
}

}  // namespace mot3d::viewer
