#include "mot3d/io/dataset_layout.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace mot3d::io {

std::string class_folder(const std::string& dir, Category c) {
  namespace fs = std::filesystem;
  const std::string suffix = std::string("_") + to_string(c);
  std::vector<std::string> hits;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_directory()) {
      const std::string n = e.path().filename().string();
      if (n.size() > suffix.size() && n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0)
        hits.push_back(e.path().string());
    }
  std::sort(hits.begin(), hits.end());
  if (hits.size() > 1) throw std::invalid_argument(dir + ": several folders end in " + suffix);
  return hits.empty() ? dir : hits.front();
}

}  // namespace mot3d::io
