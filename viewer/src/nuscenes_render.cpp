// The nuScenes render: load the database, the submission and the exports once, check them,
// then draw scene after scene with the one renderer path (render_sequence).
#include "mot3d/viewer/nuscenes_render.hpp"

#include "mot3d/io/nuscenes_db.hpp"
#include "mot3d/io/nuscenes_submission.hpp"
#include "mot3d/io/state_export.hpp"
#include "mot3d/io/nuscenes_sequence.hpp"
#include "mot3d/scene/sequence.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace fs = std::filesystem;
namespace ns = mot3d::io::nuscenes;

namespace mot3d::viewer {

std::string nuscenes_video_path(const std::string& video, const std::string& scene, std::size_t scene_count) {
  if (video.empty() || scene_count <= 1) return video;
  const fs::path p(video);
  return (p.parent_path() / (p.stem().string() + "-" + scene + p.extension().string())).string();
}

NuScenesRenderStats run_nuscenes_render(const NuScenesRenderJob& job, const RenderProgress& progress) {
  if (job.dataroot.empty() || job.version.empty() || job.results.empty())
    throw std::invalid_argument("--format nuscenes needs --dataroot, --version and --results");
  if (!job.states.empty() && !fs::is_directory(job.states))
    throw std::runtime_error(job.states + ": --states must be a folder of <scene>.jsonl state exports");
  const ns::Database db = ns::load_database(job.dataroot, job.version);
  const ns::Submission results = ns::read_submission(job.results, ns::SubmissionKind::Tracking, db);
  const std::vector<int> scenes = ns::select_scenes(db, job.scenes, "");
  if (scenes.empty()) throw std::runtime_error(job.dataroot + "/" + job.version + ": the database has no scene");

  // Every scene's inputs are checked before anything is drawn.
  const auto& range = job.render.sources;
  std::vector<io::Sequence> sequences;
  std::vector<std::vector<io::ExportedFrame>> states(scenes.size());
  int total = 0;
  for (std::size_t k = 0; k < scenes.size(); ++k) {
    io::NuScenesSceneSources src;
    src.db = &db;
    src.scene = scenes[k];
    src.results = &results;
    src.results_path = job.results;
    src.first_frame = range.first_frame;
    src.last_frame = range.last_frame;
    const std::string& name = db.scenes[static_cast<std::size_t>(scenes[k])].name;
    if (!job.states.empty()) {
      src.states_path = (fs::path(job.states) / (name + ".jsonl")).string();
      if (!fs::is_regular_file(src.states_path))
        throw std::runtime_error(job.states + ": no state export " + name + ".jsonl for scene " + name);
      states[k] = io::read_state_export(src.states_path);
      src.states = &states[k];
    }
    sequences.push_back(io::open_nuscenes_scene(src));
    total += static_cast<int>(sequences.back().frames.size() - sequences.back().begin);
  }

  NuScenesRenderStats out;
  std::vector<double> frame_ms;
  for (std::size_t k = 0; k < sequences.size(); ++k) {
    RenderJob scene_job = job.render;
    const std::string name = sequences[k].name;
    scene_job.output_dir = (fs::path(job.render.output_dir) / name).string();
    scene_job.video = nuscenes_video_path(job.render.video, name, sequences.size());
    const int offset = out.frames;
    const RenderStats st = render_sequence(scene_job, sequences[k], [&](int done, int) {
      if (progress) progress(offset + done, total);
    });
    ++out.scenes;
    out.frames += st.frames;
    out.frames_with_points += st.frames_with_points;
    out.context = st.context;
    frame_ms.insert(frame_ms.end(), st.frame_ms.begin(), st.frame_ms.end());
  }
  if (!frame_ms.empty()) {
    std::nth_element(frame_ms.begin(), frame_ms.begin() + frame_ms.size() / 2, frame_ms.end());
    out.median_frame_ms = frame_ms[frame_ms.size() / 2];
  }
  return out;
}

}  // namespace mot3d::viewer
