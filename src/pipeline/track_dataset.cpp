#include "mot3d/pipeline/track_dataset.hpp"

#include "mot3d/io/dataset_layout.hpp"
#include "mot3d/io/output_run.hpp"
#include "mot3d/io/sequence.hpp"
#include "mot3d/io/state_export.hpp"
#include "mot3d/io/trace_io.hpp"
#include "mot3d/pipeline/track_sequence.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

namespace mot3d::pipeline {

namespace {

std::vector<SequenceInput> read_inputs(const KittiTrackJob& job) {
  if (!(job.frame_rate > 0)) throw std::invalid_argument("frame rate must be > 0 Hz");  // before any file is read
  const io::DetectionSource source(job.detections, job.classes);
  const std::vector<std::string> names = job.sequences.empty() ? source.sequences() : job.sequences;
  if (names.empty()) throw std::invalid_argument(job.detections + ": no SSSS.txt detection files found");
  std::vector<SequenceInput> inputs;
  for (const auto& name : names)
    inputs.push_back(read_sequence_input(
        source, name, job.calib.empty() ? "" : io::sequence_file_for(job.calib, name, io::SequenceFile::Text, "--calib"),
        job.poses.empty() ? "" : io::sequence_file_for(job.poses, name, io::SequenceFile::Text, "--poses"),
        job.frame_rate));
  return inputs;
}

}  // namespace

TrackSummary track_kitti_dataset(const KittiTrackJob& job,
                                 const std::function<void(int, int, const std::string&)>& progress) {
  const std::vector<SequenceInput> inputs = read_inputs(job);
  // Every input is read and checked above; results go to staging folders that are moved
  // into place only when every sequence succeeded (one folder may serve several outputs).
  io::OutputRuns runs;
  io::OutputRun* results_run = runs.for_folder(job.output);
  io::OutputRun* states_run = runs.for_folder(job.export_states);
  io::OutputRun* trace_run = runs.for_folder(job.trace);

  const auto t0 = std::chrono::steady_clock::now();
  std::atomic<int> next{0}, done{0};
  std::atomic<long> frames{0}, tracks{0};
  std::exception_ptr error;
  std::mutex mu;
  const int total = static_cast<int>(inputs.size());
  auto worker = [&] {
    Tracker tracker(resolved_for_frame_rate(job.config, job.frame_rate));
    for (int i = next++; i < total; i = next++) {
      try {
        const SequenceInput& in = inputs[static_cast<std::size_t>(i)];
        std::optional<io::StateExportWriter> states;
        if (states_run) states.emplace(states_run->path(io::sequence_file_name(in.name, io::SequenceFile::StateExport)));
        std::optional<io::TraceWriter> trace;
        if (trace_run) trace.emplace(trace_run->path(io::sequence_file_name(in.name, io::SequenceFile::Trace)));
        std::function<void(const FrameTrace&)> on_trace;
        if (trace) on_trace = [&](const FrameTrace& t) { trace->write(in.name, t); };
        const auto out = track_sequence(
            tracker, in,
            [&](const FrameResult& r, const std::vector<Detection>& d) {
              if (states) states->write(in.name, r, d);
            },
            on_trace);
        io::write_kitti_tracking(results_run->path(io::sequence_file_name(in.name, io::SequenceFile::Text)), out.results);
        if (states) states->commit();
        if (trace) trace->commit();
        frames += out.frames;
        tracks += out.tracks;
        std::lock_guard<std::mutex> lock(mu);
        if (progress) progress(++done, total, in.name);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (!error) error = std::current_exception();
        next = total;
      }
    }
  };
  const int hw = static_cast<int>(std::thread::hardware_concurrency());
  const int jobs = std::max(1, std::min(job.jobs > 0 ? job.jobs : hw, total));
  std::vector<std::thread> pool;
  for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  runs.commit_all();
  TrackSummary s;
  s.sequences = inputs.size();
  s.frames = frames.load();
  s.tracks = tracks.load();
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

}  // namespace mot3d::pipeline
