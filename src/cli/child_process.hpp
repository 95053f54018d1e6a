// Runs a piece of work in a child process of its own (fork), for the commands that draw
// several sequences in one invocation (`render --sequences`, `run --sequences`): VTK keeps
// text-rendering state from one render to the next within a process, which made a
// sequence's view titles differ by a few pixels depending on the sequences drawn before it
// (and so on how a --shard split the list). In a fresh process each sequence is drawn exactly
// as a run of it alone draws it. The caller must not have touched VTK or GL before.
#pragma once

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <functional>
#include <stdexcept>
#include <string>

#include <pthread.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace mot3d::cli {

/// Runs `work` in a child process and returns the string it returned; an exception in the
/// child is thrown again here with its message. `what` names the work in other errors.
inline std::string run_in_child(const std::function<std::string()>& work, const std::string& what) {
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("cannot start a process for " + what + ": " + std::strerror(errno));
  if (pid == 0) {
    ::close(fds[0]);
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);  // ends with the parent, whose cleanup removes the staging
    sigset_t all;
    sigfillset(&all);
    pthread_sigmask(SIG_UNBLOCK, &all, nullptr);  // the parent's signal thread is not in the child
    std::string reply;
    try {
      reply = "ok " + work();
    } catch (const std::exception& e) {
      reply = std::string("error ") + e.what();
    }
    for (std::size_t done = 0; done < reply.size();) {
      const ssize_t n = ::write(fds[1], reply.data() + done, reply.size() - done);
      if (n <= 0) break;
      done += static_cast<std::size_t>(n);
    }
    std::fflush(nullptr);
    std::_Exit(0);
  }
  ::close(fds[1]);
  std::string reply;
  char buf[4096];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) break;
    reply.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (reply.rfind("ok ", 0) == 0) return reply.substr(3);
  if (reply.rfind("error ", 0) == 0) throw std::runtime_error(reply.substr(6));
  throw std::runtime_error(what + ": the process ended without a result" +
                           (WIFSIGNALED(status) ? " (signal " + std::to_string(WTERMSIG(status)) + ")" : ""));
}

}  // namespace mot3d::cli
