// Folds and cells of a cross-validation, and the ground truth it scores against.
#include "mot3d/eval/crossval.hpp"

#include "mot3d/io/sequence.hpp"
#include "mot3d/io/input_file.hpp"
#include "mot3d/io/limits.hpp"
#include "mot3d/io/text_format.hpp"
#include "mot3d/strings.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

namespace mot3d::eval {

std::string cell_name(const CrossvalCell& cell) {
  return std::string(to_string(cell.category)) + io::format_text("@%g", cell.iou);
}

std::vector<CrossvalCell> box_quality_cells() {
  return {{Category::Car, 0.25},        {Category::Car, 0.5},        {Category::Car, 0.7},
          {Category::Pedestrian, 0.25}, {Category::Pedestrian, 0.5}, {Category::Cyclist, 0.25},
          {Category::Cyclist, 0.5}};
}

CrossvalCell parse_cell(const std::string& text, const std::string& argument) {
  const auto at = text.find('@');
  auto bad = [&](const std::string& why) {
    return std::invalid_argument(argument + ": '" + text.substr(0, 40) + "': " + why +
                                 " (expected CLASS@IOU, e.g. Car@0.7)");
  };
  if (at == std::string::npos) throw bad("no '@'");
  const std::string cls = to_lower(text.substr(0, at));
  CrossvalCell c;
  if (cls == "car") c.category = Category::Car;
  else if (cls == "pedestrian") c.category = Category::Pedestrian;
  else if (cls == "cyclist") c.category = Category::Cyclist;
  else throw bad("unknown class");
  std::size_t used = 0;
  try {
    c.iou = std::stod(text.substr(at + 1), &used);
  } catch (const std::exception&) {
    throw bad("the IoU is not a number");
  }
  if (used != text.size() - at - 1 || !(c.iou > 0 && c.iou <= 1)) throw bad("the IoU must be in (0, 1]");
  return c;
}

std::vector<CrossvalFold> leave_one_sequence_out(const std::vector<std::string>& sequences) {
  std::vector<CrossvalFold> out;
  for (const auto& s : sequences) out.push_back({s, {s}});
  return out;
}

std::vector<CrossvalFold> leave_one_group_out(const std::vector<std::string>& sequences,
                                              const std::vector<std::pair<std::string, std::string>>& groups,
                                              const std::string& source) {
  const std::set<std::string> known(sequences.begin(), sequences.end());
  std::map<std::string, int> times;
  std::vector<CrossvalFold> out;
  for (const auto& [seq, group] : groups) {
    if (!known.count(seq)) throw io::ParseError(source, 0, "sequence " + seq + " is not one of the dataset's sequences");
    ++times[seq];
    auto it = std::find_if(out.begin(), out.end(), [&](const CrossvalFold& f) { return f.name == group; });
    if (it == out.end()) out.push_back({group, {seq}});
    else it->sequences.push_back(seq);
  }
  for (const auto& s : sequences)
    if (times[s] != 1)
      throw io::ParseError(source, 0, "sequence " + s + " is in " + std::to_string(times[s]) + " groups (must be in 1)");
  return out;
}

std::vector<std::pair<std::string, std::string>> read_groups_file(const std::string& path) {
  std::istringstream in(io::read_input_file(path, io::limits::kMaxTextFileBytes));
  std::vector<std::pair<std::string, std::string>> out;
  std::size_t ln = 0;
  for (std::string line; std::getline(in, line);) {
    ++ln;
    std::istringstream ss(line);
    std::string seq, group;
    if (!(ss >> seq) || seq[0] == '#') continue;
    if (!(ss >> group)) throw io::ParseError(path, ln, "expected 'SEQUENCE GROUP', got one field");
    out.emplace_back(seq, group);
  }
  if (out.empty()) throw io::ParseError(path, 0, "no 'SEQUENCE GROUP' line");
  return out;
}

std::vector<SequenceData> load_crossval_ground_truth(const CrossvalSetup& setup) {
  // evaluate_kitti's reading of a sequence list; the label files stand in for the results
  // folder, whose lines are then dropped (each candidate brings its own).
  KittiEvalRequest req;
  req.gt_dir = req.results_dir = setup.gt_dir;
  req.sequences = setup.sequences;
  std::vector<SequenceData> out = load_kitti_sequences(req, nullptr);
  for (auto& s : out) {
    s.results.clear();
    s.results_source.clear();
  }
  return out;
}

}  // namespace mot3d::eval
