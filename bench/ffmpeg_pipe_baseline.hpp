// The baseline BM_EncodeVideo compares against: raw RGB frames written on a pipe to the
// `ffmpeg` program (how mot3d encoded MP4s before it used FFmpeg's libraries), with the
// same encoder settings. Benchmark-only; needs the ffmpeg program (Debian package ffmpeg).
#pragma once

#include <csignal>
#include <fcntl.h>
#include <spawn.h>
#include <stdexcept>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

extern char** environ;

namespace mot3d::bench {

class FfmpegPipe {
 public:
  FfmpegPipe(const std::string& path, int w, int h, double fps, const std::string& preset, int crf) {
    std::signal(SIGPIPE, SIG_IGN);
    std::vector<std::string> args = {"ffmpeg", "-hide_banner", "-nostdin", "-loglevel", "error", "-y",
                                     "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", std::to_string(w) + "x" + std::to_string(h),
                                     "-r", std::to_string(fps), "-i", "-", "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                     "-c:v", "libx264", "-preset", preset, "-crf", std::to_string(crf),
                                     "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4", path};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    int fds[2];
    if (::pipe(fds) != 0) throw std::runtime_error("pipe failed");
    ::fcntl(fds[1], F_SETFD, FD_CLOEXEC);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, fds[0], 0);
    posix_spawn_file_actions_addclose(&fa, fds[0]);
    const int rc = posix_spawnp(&pid_, "ffmpeg", &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    ::close(fds[0]);
    if (rc != 0) {
      ::close(fds[1]);
      throw std::runtime_error("cannot run ffmpeg");
    }
    fd_ = fds[1];
  }
  ~FfmpegPipe() { close(); }
  void write(const std::vector<std::uint8_t>& rgb) {
    const char* p = reinterpret_cast<const char*>(rgb.data());
    std::size_t left = rgb.size();
    while (left > 0) {
      const ssize_t n = ::write(fd_, p, left);
      if (n < 0) throw std::runtime_error("ffmpeg stopped reading");
      p += n;
      left -= static_cast<std::size_t>(n);
    }
  }
  void close() {
    if (fd_ < 0) return;
    ::close(fd_);
    fd_ = -1;
    int status = 0;
    ::waitpid(pid_, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error("ffmpeg failed");
  }

 private:
  int fd_ = -1;
  pid_t pid_ = -1;
};

}  // namespace mot3d::bench
