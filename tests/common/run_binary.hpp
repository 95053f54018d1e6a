// Helpers for tests that run the built `mot3d` binary and read what it wrote.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace mot3d::test {

/// The whole file (binary-safe); "" if it cannot be opened.
inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs a shell command line with stdout and stderr into `log`; returns its exit status
/// (128 if it did not exit normally).
inline int run_shell(const std::string& command, const std::string& log = "/dev/null") {
  const int rc = std::system((command + " > '" + log + "' 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : 128;
}

/// Runs `mot3d ARGS`; see run_shell.
inline int run_mot3d(const std::string& args, const std::string& log = "/dev/null") {
  return run_shell("'" + std::string(MOT3D_BINARY) + "' " + args, log);
}

/// Exit status and everything a command printed (stdout and stderr together).
struct RunResult {
  int rc;
  std::string log;
};

/// Runs `mot3d ARGS` headless (DISPLAY unset; `env`: extra NAME=value assignments), its
/// output written to `log_path` and returned.
inline RunResult run_mot3d_headless(const std::string& args, const std::string& log_path, const std::string& env = "") {
  const int rc = run_shell("env -u DISPLAY " + env + " '" + std::string(MOT3D_BINARY) + "' " + args, log_path);
  return {rc, slurp(log_path)};
}

/// Number of files directly in `dir` with extension `ext` (".png"); 0 when `dir` is absent.
inline int count_files(const std::string& dir, const std::string& ext) {
  if (!std::filesystem::exists(dir)) return 0;
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) n += e.path().extension() == ext;
  return n;
}

}  // namespace mot3d::test
