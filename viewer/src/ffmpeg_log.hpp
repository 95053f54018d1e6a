// FFmpeg's messages: its log is silenced (it would print encoder statistics on stderr) and
// the last error-level line is kept, so that a failure can say what FFmpeg reported.
#pragma once

#include <string>

namespace mot3d::viewer::ffmpeg {

/// Installs the process-wide av_log callback once (idempotent, thread-safe).
void install_log_capture();
/// The last error line logged since the previous call ("" if none), and forgets it.
std::string take_last_error();
/// av_strerror's text for an AVERROR code, e.g. "No space left on device".
std::string error_text(int av_error);

}  // namespace mot3d::viewer::ffmpeg
