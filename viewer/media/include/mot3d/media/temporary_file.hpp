// A file that exists under its final name only once complete: written at a temporary path,
// renamed by commit(), removed by the destructor otherwise (error, exception, interrupt).
#pragma once

#include <string>

namespace mot3d::viewer {

class TemporaryFile {
 public:
  /// `temporary` empty: `<final_path>.tmp.<pid>`. Nothing is created here: the writer opens
  /// path() itself. Throws if final_path is empty or temporary equals it.
  explicit TemporaryFile(std::string final_path, std::string temporary = "");
  ~TemporaryFile();
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;

  const std::string& path() const { return temp_; }
  const std::string& final_path() const { return final_; }
  /// Renames path() onto final_path(); throws "<final>: cannot rename <temp>: <reason>".
  void commit();
  /// Removes path() now (idempotent; a later commit() throws).
  void discard() noexcept;
  bool committed() const { return committed_; }

 private:
  std::string final_, temp_;
  bool done_ = false, committed_ = false;
};

}  // namespace mot3d::viewer
