// Folder-level entry point: seqmap / sequence list, reading label and result files.
#include "mot3d/eval.hpp"

#include "mot3d/io/sequence.hpp"
#include "mot3d/strings.hpp"
#include "mot3d/io/errors.hpp"
#include "mot3d/io/input_file.hpp"
#include "mot3d/io/limits.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace mot3d::eval {

namespace {

// "2" and "0002" both name sequence 0002, as the reference's "%04d" % int(name).
std::string normalise_name(const std::string& s) {
  if (!all_digits(s) || s.size() > 9) return s;
  char buf[16];
  std::snprintf(buf, sizeof buf, "%04d", std::stoi(s));
  return buf;
}

int parse_frame_field(const std::string& f, const std::string& path, std::size_t ln, const char* what) {
  if (!all_digits(f) || f.size() > 9 || std::stol(f) > io::limits::kMaxFrame)
    throw io::ParseError(path, ln, std::string("seqmap: ") + what + " must be an integer in [0, " +
                                       std::to_string(io::limits::kMaxFrame) + "], got " + quoted_value(f));
  return std::stoi(f);
}

}  // namespace

std::vector<SeqmapEntry> read_seqmap(const std::string& path) {
  std::istringstream in(io::read_input_file(path, io::limits::kMaxTextFileBytes));
  std::vector<SeqmapEntry> out;
  std::string line;
  std::size_t ln = 0;
  while (std::getline(in, line)) {
    ++ln;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream ss(line);
    std::vector<std::string> f;
    for (std::string w; ss >> w;) f.push_back(w);
    if (f.empty()) continue;
    if (f.size() != 4)
      throw io::ParseError(path, ln, "seqmap: expected 'SSSS empty FIRST LAST', got " + std::to_string(f.size()) + " fields");
    SeqmapEntry e;
    e.name = normalise_name(f[0]);
    e.first_frame = parse_frame_field(f[2], path, ln, "first frame");
    e.last_frame = parse_frame_field(f[3], path, ln, "frame count");
    if (e.last_frame < e.first_frame) throw io::ParseError(path, ln, "seqmap: last frame before first frame");
    // The KITTI reference indexes frames from 0 whatever this column says; a sequence
    // evaluated from another frame would silently count the frames before it.
    if (e.first_frame != 0)
      throw io::ParseError(path, ln, "seqmap: first frame " + f[2] + " is not supported (sequences are evaluated "
                                     "from frame 0; cut the label and result files instead)");
    out.push_back(e);
  }
  if (out.empty()) throw io::ParseError(path, 0, "seqmap lists no sequences");
  return out;
}

namespace {

// The request's ordered sequence list: the seqmap's entries, or the named / found sequences
// (frame ranges filled in from their GT when read).
std::vector<SeqmapEntry> request_entries(const KittiEvalRequest& req, bool* from_seqmap) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(req.gt_dir)) throw io::ParseError(req.gt_dir, 0, "ground-truth folder not found");
  if (!fs::is_directory(req.results_dir)) throw io::ParseError(req.results_dir, 0, "results folder not found");
  std::vector<SeqmapEntry> entries;
  *from_seqmap = !req.seqmap.empty();
  if (*from_seqmap) {
    if (!req.sequences.empty()) throw std::invalid_argument("give either a sequence list or a seqmap, not both");
    entries = read_seqmap(req.seqmap);
  } else {
    std::vector<std::string> names = req.sequences;
    if (names.empty()) names = io::list_sequences(req.gt_dir);
    if (names.empty()) throw io::ParseError(req.gt_dir, 0, "no SSSS.txt ground-truth files");
    for (const auto& n : names) entries.push_back({normalise_name(n), 0, 0});
  }
  return entries;
}

std::vector<SequenceData> load_entries(const KittiEvalRequest& req, const std::vector<SeqmapEntry>& entries,
                                       bool from_seqmap, std::vector<std::string>* warnings) {
  namespace fs = std::filesystem;
  std::vector<SequenceData> out;
  for (const auto& e : entries) {
    SequenceData s;
    s.name = e.name;
    const std::string gt_path = (fs::path(req.gt_dir) / io::sequence_file_name(e.name, io::SequenceFile::Text)).string();
    if (!fs::exists(fs::symlink_status(gt_path))) throw io::ParseError(gt_path, 0, "ground-truth file not found");
    s.gt = io::read_kitti_tracking(gt_path);
    if (from_seqmap) {
      s.first_frame = e.first_frame;
      s.last_frame = e.last_frame;
      int beyond = -1;
      std::size_t count = 0;
      for (const auto& o : s.gt)
        if (o.frame > e.last_frame) {
          beyond = std::max(beyond, o.frame);
          ++count;
        }
      if (count > 0 && warnings)
        warnings->push_back(gt_path + ": " + std::to_string(count) + " ground-truth lines after the seqmap's last frame " +
                            std::to_string(e.last_frame) + " (up to frame " + std::to_string(beyond) +
                            "); they are evaluated, as the reference does");
    } else {
      // N = max GT frame + 1, read like a seqmap entry (frames 0..N, the last empty).
      int max_frame = -1;
      for (const auto& o : s.gt) max_frame = std::max(max_frame, o.frame);
      s.first_frame = 0;
      s.last_frame = max_frame + 1;
    }
    const std::string res_path = (fs::path(req.results_dir) / io::sequence_file_name(e.name, io::SequenceFile::Text)).string();
    s.results_source = res_path;
    if (fs::exists(res_path)) {
      s.results = io::read_kitti_tracking(res_path);
    } else if (warnings) {
      warnings->push_back(res_path + ": result file missing, sequence counted as empty");
    }
    out.push_back(std::move(s));
  }
  return out;
}

EvalReport evaluate_loaded(const KittiEvalRequest& req, const std::vector<SequenceData>& data, EvalReport rep) {
  rep.iou_threshold = req.iou_threshold;
  for (const auto& s : data) rep.sequences.push_back(s.name);
  for (Category c : req.categories) {
    EvalOptions opt;
    opt.category = c;
    opt.iou_threshold = req.iou_threshold;
    opt.compute_hota = req.compute_hota;
    opt.record_matches = req.record_matches;
    opt.reproduce_score_drift = req.reproduce_score_drift;
    opt.keep_previous_matches = req.keep_previous_matches;
    opt.max_occlusion = req.max_occlusion;
    opt.max_range_m = req.max_range_m;
    opt.max_bearing_deg = req.max_bearing_deg;
    rep.classes.push_back(evaluate_class(data, opt));
  }
  if (rep.classes.size() > 1) rep.overall = overall_row(rep.classes);
  return rep;
}

}  // namespace

std::vector<SequenceData> load_kitti_sequences(const KittiEvalRequest& req, std::vector<std::string>* warnings) {
  bool from_seqmap = false;
  const std::vector<SeqmapEntry> entries = request_entries(req, &from_seqmap);
  return load_entries(req, entries, from_seqmap, warnings);
}

std::vector<std::string> kitti_sequence_names(const KittiEvalRequest& req) {
  bool from_seqmap = false;
  std::vector<std::string> out;
  for (const auto& e : request_entries(req, &from_seqmap)) out.push_back(e.name);
  return out;
}

std::vector<EvalReport> evaluate_kitti_each(const KittiEvalRequest& req, const std::vector<std::string>& names) {
  bool from_seqmap = false;
  const std::vector<SeqmapEntry> entries = request_entries(req, &from_seqmap);
  std::vector<EvalReport> out;
  for (const auto& name : names) {
    const auto e = std::find_if(entries.begin(), entries.end(), [&](const SeqmapEntry& x) { return x.name == name; });
    if (e == entries.end()) throw std::invalid_argument("sequence '" + name + "' is not in the evaluated list");
    EvalReport rep;
    const auto data = load_entries(req, {*e}, from_seqmap, &rep.warnings);
    out.push_back(evaluate_loaded(req, data, std::move(rep)));
  }
  return out;
}

EvalReport evaluate_kitti(const KittiEvalRequest& req) {
  EvalReport rep;
  const auto data = load_kitti_sequences(req, &rep.warnings);
  return evaluate_loaded(req, data, std::move(rep));
}

}  // namespace mot3d::eval
