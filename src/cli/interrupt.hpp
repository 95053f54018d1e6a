// SIGINT/SIGTERM turned into a flag the libraries poll (RenderJob::stop), so that an
// interrupted command unwinds and removes its temporaries instead of dying mid-write.
// A second signal kills at once (the handler is reset after the first).
#pragma once

#include <atomic>
#include <csignal>

namespace mot3d::cli {

class InterruptFlag {
 public:
  InterruptFlag() {
    caught() = 0;
    stop().store(false);
    struct sigaction sa {};
    sa.sa_handler = &on_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~InterruptFlag() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  InterruptFlag(const InterruptFlag&) = delete;
  InterruptFlag& operator=(const InterruptFlag&) = delete;

  const std::atomic<bool>* flag() const { return &stop(); }
  /// The signal received, 0 if none.
  int signal() const { return caught(); }
  /// Dies of the signal received (exit status 128 + signal, as the shell expects).
  void reraise() const {
    const int sig = caught();
    if (sig == 0) return;
    std::signal(sig, SIG_DFL);
    std::raise(sig);
  }

 private:
  static std::atomic<bool>& stop() {
    static std::atomic<bool> s{false};  // lock-free: safe to store from a signal handler
    return s;
  }
  static volatile std::sig_atomic_t& caught() {
    static volatile std::sig_atomic_t c = 0;
    return c;
  }
  static void on_signal(int sig) {
    caught() = sig;
    stop().store(true);
  }
  struct sigaction old_int_ {}, old_term_ {};
};

}  // namespace mot3d::cli
