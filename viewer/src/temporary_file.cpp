#include "mot3d/media/temporary_file.hpp"

#include "mot3d/io/output_run.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <unistd.h>

namespace mot3d::viewer {

TemporaryFile::TemporaryFile(std::string final_path, std::string temporary)
    : final_(std::move(final_path)), temp_(std::move(temporary)) {
  if (final_.empty()) throw std::invalid_argument("TemporaryFile: empty path");
  if (temp_.empty()) temp_ = final_ + ".tmp." + std::to_string(::getpid());
  if (temp_ == final_) throw std::invalid_argument(final_ + ": the temporary must differ from the final path");
  io::register_temporary(temp_);  // removed on SIGINT/SIGTERM too
}

TemporaryFile::~TemporaryFile() { discard(); }

void TemporaryFile::discard() noexcept {
  if (done_) return;
  done_ = true;
  ::unlink(temp_.c_str());  // ENOENT (never created) is fine
  io::unregister_temporary(temp_);
}

void TemporaryFile::commit() {
  if (done_) throw std::logic_error(final_ + ": temporary already committed or discarded");
  if (std::rename(temp_.c_str(), final_.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    discard();
    throw std::runtime_error(final_ + ": cannot rename " + temp_ + " onto it: " + reason);
  }
  done_ = committed_ = true;
  io::unregister_temporary(temp_);
}

}  // namespace mot3d::viewer
