#include "mot3d/pipeline/crossval_track.hpp"

#include "mot3d/io/config_yaml.hpp"
#include "mot3d/io/dataset_layout.hpp"
#include "mot3d/io/input_file.hpp"
#include "mot3d/io/limits.hpp"
#include "mot3d/io/sequence.hpp"
#include "mot3d/parallel.hpp"
#include "mot3d/pipeline/track_sequence.hpp"

#include <filesystem>
#include <map>

namespace mot3d::pipeline {

std::vector<std::pair<std::size_t, std::string>> run_crossval_items(const eval::CrossvalRun& run, const Shard& shard,
                                                                    int jobs) {
  namespace fs = std::filesystem;
  const auto all = eval::crossval_items(run);
  std::vector<std::size_t> owned;
  for (std::size_t k = 0; k < all.size(); ++k)
    if (shard.owns(k)) owned.push_back(k);
  // Configurations and inputs first: a bad file fails before any tracking.
  std::map<std::size_t, TrackerConfig> configs;
  std::map<std::size_t, SequenceInput> inputs;
  const std::vector<Category> classes{Category::Car, Category::Pedestrian, Category::Cyclist};
  std::optional<io::DetectionSource> source;
  for (std::size_t k : owned) {
    const auto& spec = run.candidates[all[k].candidate];
    if (spec.is_results()) continue;
    if (!configs.count(all[k].candidate)) {
      TrackerConfig cfg = io::apply_tracker_config_yaml(kitti_preset(), spec.config_yaml, spec.label);
      validate(cfg);
      configs.emplace(all[k].candidate, resolved_for_frame_rate(cfg, run.frame_rate));
    }
    const std::size_t s = all[k].sequence;
    if (inputs.count(s)) continue;
    if (!source) source.emplace(run.detections, classes);
    const std::string& name = run.setup.sequences[s];
    inputs.emplace(s, read_sequence_input(
                          *source, name,
                          run.calib.empty() ? "" : io::sequence_file_for(run.calib, name, io::SequenceFile::Text, "--calib"),
                          run.poses.empty() ? "" : io::sequence_file_for(run.poses, name, io::SequenceFile::Text, "--poses"),
                          run.frame_rate));
  }
  std::vector<std::pair<std::size_t, std::string>> out(owned.size());
  parallel_for(owned.size(), jobs, [&](std::size_t i) {
    const std::size_t k = owned[i];
    const auto& spec = run.candidates[all[k].candidate];
    const std::string file = io::sequence_file_name(run.setup.sequences[all[k].sequence], io::SequenceFile::Text);
    std::string text;
    if (spec.is_results()) {
      const std::string path = (fs::path(spec.results_dir) / file).string();
      if (fs::exists(path)) text = io::read_input_file(path, io::limits::kMaxTextFileBytes);
    } else {
      Tracker tracker(configs.at(all[k].candidate));
      for (const auto& o : track_sequence(tracker, inputs.at(all[k].sequence)).results)
        text += io::format_kitti_object(o) + "\n";
    }
    out[i] = {k, std::move(text)};
  });
  return out;
}

}  // namespace mot3d::pipeline
