// Loading a result set for `compare`: a flat folder, per-class folders or one file.
#include "mot3d/eval/compare.hpp"

#include "mot3d/io/sequence.hpp"
#include "mot3d/io/dataset_layout.hpp"
#include "mot3d/io/errors.hpp"

#include <algorithm>
#include <filesystem>
#include <map>

namespace mot3d::eval {

namespace {

bool wanted(const std::vector<Category>& cats, Category c) {
  return std::find(cats.begin(), cats.end(), c) != cats.end();
}

// Appends the lines of `file` whose class is in `keep` to the sequence `name`.
void add_file(std::map<std::string, ResultSequence>& out, const std::string& name, const std::string& file,
              const std::vector<Category>& keep) {
  ResultSequence& s = out[name];
  s.name = name;
  s.source = s.source.empty() ? file : s.source + ", " + file;
  for (auto& o : io::read_kitti_tracking(file))
    if (wanted(keep, category_from_string(o.type))) s.objects.push_back(std::move(o));
}

}  // namespace

ResultSet read_result_set(const std::string& path, const std::vector<Category>& categories,
                          const std::vector<std::string>& sequences) {
  namespace fs = std::filesystem;
  ResultSet set;
  set.label = path;
  std::map<std::string, ResultSequence> by_name;
  if (fs::is_regular_file(path)) {
    const std::string name = fs::path(path).stem().string();
    if (sequences.empty() || std::find(sequences.begin(), sequences.end(), name) != sequences.end())
      add_file(by_name, name, path, categories);
  } else if (fs::is_directory(path)) {
    bool flat_read = false;
    bool any_file = false;
    for (Category c : categories) {
      const std::string folder = io::class_folder(path, c);
      const bool flat = folder == path;
      if (flat && flat_read) continue;  // one mixed folder holds every class
      const std::vector<Category> keep = flat ? categories : std::vector<Category>{c};
      for (const auto& name : io::list_sequences(folder)) {
        any_file = true;
        if (!sequences.empty() && std::find(sequences.begin(), sequences.end(), name) == sequences.end()) continue;
        add_file(by_name, name, (fs::path(folder) / io::sequence_file_name(name, io::SequenceFile::Text)).string(), keep);
      }
      flat_read = flat_read || flat;
    }
    if (!any_file) throw io::ParseError(path, 0, "no SSSS.txt result files (nor <prefix>_<Class>/ folders holding them)");
  } else {
    throw io::ParseError(path, 0, "result folder or file not found");
  }
  for (auto& [name, s] : by_name) set.sequences.push_back(std::move(s));
  return set;
}

}  // namespace mot3d::eval
