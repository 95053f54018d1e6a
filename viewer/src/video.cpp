// MP4 output through the ffmpeg program: raw RGB frames on a pipe, H.264 yuv420p out.
// posix_spawn with an argument vector (no shell, so paths need no quoting).
#include "mot3d/viewer/encode.hpp"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <spawn.h>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

extern char** environ;

namespace mot3d::viewer {

namespace {

std::string tail_of(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  if (s.size() > 600) s = "..." + s.substr(s.size() - 600);
  return s;
}

std::string fmt_fps(double fps) {
  std::ostringstream os;
  os.precision(10);
  os << fps;
  return os.str();
}

}  // namespace

VideoWriter::VideoWriter(const std::string& path, int width, int height, const VideoOptions& o)
    : path_(path), width_(width), height_(height) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("video size must be positive");
  if (!(o.fps > 0) || o.fps > 1000) throw std::invalid_argument("video frame rate must be in (0, 1000]");
  std::signal(SIGPIPE, SIG_IGN);  // a dying ffmpeg must give an error, not kill us
  const std::string pid = std::to_string(::getpid());
  temp_ = path + ".tmp." + pid + ".mp4";
  log_ = path + ".ffmpeg." + pid + ".log";
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  // yuv420p needs even sizes: pad by one pixel where needed instead of failing.
  std::vector<std::string> args = {o.ffmpeg, "-hide_banner", "-nostdin", "-loglevel", "error", "-y",
                                   "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", size, "-r", fmt_fps(o.fps),
                                   "-i", "-", "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                   "-c:v", o.codec, "-preset", o.preset, "-crf", std::to_string(o.crf),
                                   "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4", temp_};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  ::fcntl(fds[1], F_SETFD, FD_CLOEXEC);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, fds[0], 0);
  posix_spawn_file_actions_addclose(&fa, fds[0]);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int rc = posix_spawnp(&pid_, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  ::close(fds[0]);
  if (rc != 0) {
    ::close(fds[1]);
    std::error_code ec;
    std::filesystem::remove(log_, ec);
    pid_ = -1;
    throw std::runtime_error("cannot run '" + o.ffmpeg + "' to encode " + path + ": " + std::strerror(rc) +
                             " (install the Debian package ffmpeg)");
  }
  fd_ = fds[1];
}

void VideoWriter::fail(const std::string& what) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  int status = 0;
  if (pid_ > 0) ::waitpid(pid_, &status, 0);
  pid_ = -1;
  const std::string log = tail_of(log_);
  std::error_code ec;
  std::filesystem::remove(temp_, ec);
  std::filesystem::remove(log_, ec);
  throw std::runtime_error("video " + path_ + ": " + what + (log.empty() ? "" : ": ffmpeg said: " + log));
}

void VideoWriter::write(const Image& frame) {
  if (fd_ < 0) throw std::logic_error("VideoWriter::write after close");
  if (frame.width != width_ || frame.height != height_)
    throw std::invalid_argument("video frame size changed mid-stream");
  const char* p = reinterpret_cast<const char*>(frame.rgb.data());
  std::size_t left = frame.rgb.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("ffmpeg stopped reading frames");
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  ++frames_;
}

void VideoWriter::close() {
  if (fd_ < 0) return;
  ::close(fd_);
  fd_ = -1;
  int status = 0;
  ::waitpid(pid_, &status, 0);
  pid_ = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    fd_ = -1;
    fail("ffmpeg failed (exit status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
  }
  std::error_code ec;
  std::filesystem::remove(log_, ec);
  std::filesystem::rename(temp_, path_, ec);
  if (ec) {
    std::filesystem::remove(temp_, ec);
    throw std::runtime_error("cannot rename " + temp_ + " to " + path_);
  }
}

VideoWriter::~VideoWriter() {
  if (fd_ >= 0) {
    ::close(fd_);
    if (pid_ > 0) ::waitpid(pid_, nullptr, 0);
  }
  std::error_code ec;
  if (!temp_.empty()) std::filesystem::remove(temp_, ec);
  if (!log_.empty()) std::filesystem::remove(log_, ec);
}

}  // namespace mot3d::viewer
