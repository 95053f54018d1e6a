#include "mot3d/io/input_file.hpp"

#include "mot3d/io/errors.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace mot3d::io {

namespace {

const char* kind_of(mode_t m) {
  if (S_ISDIR(m)) return "a directory";
  if (S_ISFIFO(m)) return "a FIFO";
  if (S_ISCHR(m) || S_ISBLK(m)) return "a device";
  if (S_ISSOCK(m)) return "a socket";
  return "not a regular file";
}

// O_NONBLOCK: opening a FIFO without a writer must not wait; fstat then rejects it.
int open_regular(const std::string& path, struct stat& st) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw ParseError(path, 0, std::string("cannot open file: ") + std::strerror(errno));
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    const std::string kind = S_ISREG(st.st_mode) ? "cannot stat" : kind_of(st.st_mode);
    ::close(fd);
    throw ParseError(path, 0, "not a regular file (" + kind + ")");
  }
  return fd;
}

}  // namespace

std::uintmax_t require_regular_file(const std::string& path) {
  struct stat st {};
  ::close(open_regular(path, st));
  return static_cast<std::uintmax_t>(st.st_size);
}

std::string read_input_file(const std::string& path, std::uintmax_t max_bytes) {
  struct stat st {};
  const int fd = open_regular(path, st);
  const auto size = static_cast<std::uintmax_t>(st.st_size);
  if (size > max_bytes) {
    ::close(fd);
    throw ParseError(path, 0, "file is " + std::to_string(size) + " bytes, more than the " +
                                  std::to_string(max_bytes) + " accepted");
  }
  std::string data(static_cast<std::size_t>(size), '\0');
  std::size_t got = 0;
  while (got < data.size()) {
    const ssize_t n = ::read(fd, data.data() + got, data.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    got += static_cast<std::size_t>(n);
  }
  const int err = errno;
  ::close(fd);
  if (got != data.size())
    throw ParseError(path, 0, std::string("read failed: ") + (got < data.size() ? "file shrank while reading" : std::strerror(err)));
  return data;
}

}  // namespace mot3d::io
