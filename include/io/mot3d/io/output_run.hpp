// Run-level atomicity for commands that write many files into one output folder:
// everything is written into a staging folder inside it and renamed into place only
// when the whole run succeeded. An exclusive lock on the output folder makes a second
// run into the same folder fail at once with a clear message; an interrupted or failed
// run leaves nothing under a final name.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace mot3d::io {

class OutputRun {
 public:
  /// Creates `folder` if needed, locks it (flock on the folder itself, no lock file;
  /// throws std::runtime_error "folder: another mot3d run is writing here" if held),
  /// removes staging folders that a killed run left, and creates `folder/.mot3d-staging.PID`.
  explicit OutputRun(std::string folder);
  /// Without commit(): removes the staging folder and everything in it.
  ~OutputRun();
  OutputRun(const OutputRun&) = delete;
  OutputRun& operator=(const OutputRun&) = delete;

  const std::string& folder() const { return folder_; }
  const std::string& staging() const { return staging_; }
  /// Where to write the file that will end up at folder/relative.
  std::string path(const std::string& relative) const;
  /// Moves every staged file to its final place (subfolders created, existing files
  /// replaced), files named in `last` after all others (e.g. a manifest that marks the
  /// folder complete). Then removes the staging folder and releases the lock.
  void commit(const std::vector<std::string>& last = {});

 private:
  std::string folder_, staging_;
  std::string created_root_;  ///< topmost folder created by this run, empty if it existed
  int lock_fd_ = -1;
  bool committed_ = false;
};

/// One OutputRun per distinct folder, for commands with several output options that may
/// name the same folder; commit_all() commits them in creation order.
class OutputRuns {
 public:
  /// The run of `folder` (nullptr for an empty name), created and locked on first use.
  OutputRun* for_folder(const std::string& folder);
  /// Staging path of `file` (anywhere): inside the run of its parent folder.
  std::string stage_file(const std::string& file);
  void commit_all();

 private:
  std::vector<std::pair<std::string, std::unique_ptr<OutputRun>>> runs_;
};

/// Paths removed (files or whole folders) if the process gets SIGINT, SIGTERM or SIGHUP
/// while they are registered. AtomicFile and OutputRun register their temporaries.
void register_temporary(const std::string& path);
void unregister_temporary(const std::string& path);

/// For programs (the CLI calls it first thing in main, before starting any thread):
/// blocks SIGINT/SIGTERM/SIGHUP in every thread and starts one thread that waits for
/// them, removes the registered temporaries and then ends the process by that signal.
void install_interrupt_cleanup();

}  // namespace mot3d::io
