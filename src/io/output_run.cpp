#include "mot3d/io/output_run.hpp"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <mutex>
#include <pthread.h>
#include <set>
#include <stdexcept>
#include <sys/file.h>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;

namespace mot3d::io {

namespace {

constexpr const char* kStagingPrefix = ".mot3d-staging.";

std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}
std::set<std::string>& registry() {
  static std::set<std::string> r;
  return r;
}

}  // namespace

void register_temporary(const std::string& path) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  registry().insert(path);
}

void unregister_temporary(const std::string& path) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  registry().erase(path);
}

void install_interrupt_cleanup() {
  static std::once_flag once;
  std::call_once(once, [] {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    sigaddset(&set, SIGHUP);
    pthread_sigmask(SIG_BLOCK, &set, nullptr);  // inherited by every thread started later
    std::thread([set] {
      int sig = 0;
      while (sigwait(&set, &sig) != 0) {
      }
      {
        // Held until the process ends, so no writer can register (or commit) meanwhile.
        registry_mutex().lock();
        for (const auto& p : registry()) {
          std::error_code ec;
          fs::remove_all(p, ec);
        }
      }
      static const char msg[] = "mot3d: interrupted; temporary files removed\n";
      [[maybe_unused]] const auto n = ::write(STDERR_FILENO, msg, sizeof msg - 1);
      std::signal(sig, SIG_DFL);
      sigset_t one;
      sigemptyset(&one);
      sigaddset(&one, sig);
      pthread_sigmask(SIG_UNBLOCK, &one, nullptr);
      ::raise(sig);  // exit status says which signal ended the run
      std::_Exit(128 + sig);
    }).detach();
  });
}

OutputRun::OutputRun(std::string folder) : folder_(std::move(folder)) {
  if (folder_.empty()) folder_ = ".";
  std::error_code ec;
  // The topmost folder this run creates: removed again (if still empty) when the run fails.
  for (fs::path p = fs::absolute(folder_, ec); !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    created_root_ = p.string();
    if (p == p.parent_path()) break;
  }
  fs::create_directories(folder_, ec);
  if (!fs::is_directory(folder_))
    throw std::runtime_error(folder_ + ": cannot create output folder" + (ec ? ": " + ec.message() : ""));
  lock_fd_ = ::open(folder_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (lock_fd_ < 0) throw std::runtime_error(folder_ + ": cannot open output folder: " + std::strerror(errno));
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(lock_fd_);
    throw std::runtime_error(folder_ + ": another mot3d run is writing into this output folder (it is locked)");
  }
  // We hold the lock, so any staging folder here is left over from a killed run.
  for (const auto& e : fs::directory_iterator(folder_, ec))
    if (e.path().filename().string().rfind(kStagingPrefix, 0) == 0) fs::remove_all(e.path(), ec);
  staging_ = (fs::path(folder_) / (kStagingPrefix + std::to_string(::getpid()))).string();
  register_temporary(staging_);
  fs::create_directories(staging_, ec);
  if (ec) {
    unregister_temporary(staging_);
    ::close(lock_fd_);
    throw std::runtime_error(staging_ + ": cannot create staging folder: " + ec.message());
  }
}

OutputRun::~OutputRun() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
    unregister_temporary(staging_);
    // A failed run leaves no output folder behind that it created itself (fs::remove
    // only removes empty folders, so anything else in them stays).
    if (!created_root_.empty())
      for (fs::path p = fs::absolute(folder_, ec); !p.empty(); p = p.parent_path()) {
        if (!fs::remove(p, ec) || p.string() == created_root_) break;
      }
  }
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

std::string OutputRun::path(const std::string& relative) const { return (fs::path(staging_) / relative).string(); }

void OutputRun::commit(const std::vector<std::string>& last) {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(staging_))
    if (!e.is_directory()) files.push_back(fs::relative(e.path(), staging_));
  auto rank = [&](const fs::path& p) {
    return std::find(last.begin(), last.end(), p.generic_string()) != last.end() ? 1 : 0;
  };
  std::sort(files.begin(), files.end(), [&](const fs::path& a, const fs::path& b) {
    return rank(a) != rank(b) ? rank(a) < rank(b) : a < b;
  });
  for (const auto& rel : files) {
    const fs::path to = fs::path(folder_) / rel;
    std::error_code ec;
    if (to.has_parent_path()) fs::create_directories(to.parent_path(), ec);
    if (fs::is_directory(to)) fs::remove_all(to, ec);  // a folder where a file goes: replaced
    fs::rename(fs::path(staging_) / rel, to, ec);
    if (ec) throw std::runtime_error(to.string() + ": cannot move into place: " + ec.message());
  }
  std::error_code ec;
  fs::remove_all(staging_, ec);
  unregister_temporary(staging_);
  committed_ = true;
  ::close(lock_fd_);
  lock_fd_ = -1;
}

OutputRun* OutputRuns::for_folder(const std::string& folder) {
  if (folder.empty()) return nullptr;
  const std::string key = fs::weakly_canonical(fs::absolute(folder)).string();
  for (auto& [k, r] : runs_)
    if (k == key) return r.get();
  runs_.emplace_back(key, std::make_unique<OutputRun>(folder));
  return runs_.back().second.get();
}

std::string OutputRuns::stage_file(const std::string& file) {
  const fs::path p(file);
  const std::string parent = p.has_parent_path() ? p.parent_path().string() : ".";
  // A file under an existing run's folder keeps its relative path in that staging folder.
  const fs::path abs = fs::weakly_canonical(fs::absolute(p));
  for (auto& [k, r] : runs_) {
    const fs::path rel = abs.lexically_relative(k);
    if (!rel.empty() && *rel.begin() != "..") return r->path(rel.string());
  }
  return for_folder(parent)->path(p.filename().string());
}

void OutputRuns::commit_all() {
  for (auto& [k, r] : runs_) r->commit();
}

}  // namespace mot3d::io
