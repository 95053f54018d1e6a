#include "ffmpeg_log.hpp"

extern "C" {
#include <libavutil/error.h>
#include <libavutil/log.h>
}

#include <cstdarg>
#include <mutex>

namespace mot3d::viewer::ffmpeg {

namespace {

std::mutex g_mutex;
std::string g_last;  // one writer at a time in practice; the mutex makes it safe anyway

void capture(void* avcl, int level, const char* fmt, va_list args) {
  if (level > AV_LOG_ERROR) return;
  char line[1024];
  int print_prefix = 0;  // not "[libx264 @ 0x5581...]": the component's name alone
  av_log_format_line2(avcl, level, fmt, args, line, sizeof line, &print_prefix);
  const AVClass* cls = avcl ? *static_cast<AVClass* const*>(avcl) : nullptr;
  std::string s = cls && cls->item_name ? std::string(cls->item_name(avcl)) + ": " + line : std::string(line);
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  if (s.empty()) return;
  std::lock_guard<std::mutex> lk(g_mutex);
  g_last = std::move(s);
}

}  // namespace

void install_log_capture() {
  static std::once_flag once;
  std::call_once(once, [] { av_log_set_callback(capture); });
}

std::string take_last_error() {
  std::lock_guard<std::mutex> lk(g_mutex);
  std::string s;
  s.swap(g_last);
  return s;
}

std::string error_text(int av_error) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  if (av_strerror(av_error, buf, sizeof buf) < 0) return "FFmpeg error " + std::to_string(av_error);
  return buf;
}

}  // namespace mot3d::viewer::ffmpeg
