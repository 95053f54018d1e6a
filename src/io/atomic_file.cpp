#include "mot3d/io/atomic_file.hpp"

#include "mot3d/io/output_run.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <unistd.h>

namespace mot3d::io {

AtomicFile::AtomicFile(std::string path, bool binary)
    : path_(std::move(path)), temp_(path_ + ".tmp." + std::to_string(::getpid())) {
  const auto parent = std::filesystem::path(path_).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  register_temporary(temp_);
  out_.open(temp_, binary ? std::ios::out | std::ios::binary | std::ios::trunc
                          : std::ios::out | std::ios::trunc);
  if (!out_) {
    unregister_temporary(temp_);
    throw std::runtime_error(path_ + ": cannot open for writing");
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::remove(temp_.c_str());
    unregister_temporary(temp_);
  }
}

void AtomicFile::commit() {
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok) throw std::runtime_error(path_ + ": write failed");
  std::error_code ec;
  std::filesystem::rename(temp_, path_, ec);
  if (ec) throw std::runtime_error(path_ + ": rename failed: " + ec.message());
  committed_ = true;
  unregister_temporary(temp_);
}

void write_file_atomic(const std::string& path, const std::string& content) {
  AtomicFile f(path, /*binary=*/true);
  f.stream() << content;
  f.commit();
}

}  // namespace mot3d::io
