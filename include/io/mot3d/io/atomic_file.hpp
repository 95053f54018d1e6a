// Write-then-rename, so that readers never see a partial output file.
#pragma once

#include <fstream>
#include <string>

namespace mot3d::io {

/// Opens `<path>.tmp.<pid>` for writing; commit() flushes and renames it onto `path`.
/// Destroyed without commit(), the temporary is removed and `path` is left untouched.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path, bool binary = false);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return out_; }
  const std::string& temp_path() const { return temp_; }
  /// Throws std::runtime_error if writing or renaming failed.
  void commit();

 private:
  std::string path_, temp_;
  std::ofstream out_;
  bool committed_ = false;
};

/// Writes `content` to `path` atomically.
void write_file_atomic(const std::string& path, const std::string& content);

}  // namespace mot3d::io
