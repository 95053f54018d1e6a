// Decoding our outputs with the ffmpeg/ffprobe programs: an independent decoder, so the
// tests check the files, not our own reading of them.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

namespace mot3d::test {

inline bool have_program(const char* name) {
  return std::system(("command -v " + std::string(name) + " > /dev/null 2>&1").c_str()) == 0;
}

/// stdout of a shell command (binary-safe).
inline std::string run_capture(const std::string& cmd) {
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> p(::popen(cmd.c_str(), "r"), ::pclose);
  if (!p) return out;
  std::array<char, 65536> buf;
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p.get())) > 0) out.append(buf.data(), n);
  return out;
}

/// "frames,width,height" of a video's first stream, counted by decoding every frame.
inline std::string probe_video(const std::string& path) {
  std::string s = run_capture("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                              "stream=nb_read_frames,width,height,pix_fmt,codec_name -of csv=p=0 '" + path + "'");
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

/// RGB bytes of a PNG decoded by ffmpeg.
inline std::string decode_png_rgb(const std::string& path) {
  return run_capture("ffmpeg -v error -i '" + path + "' -f rawvideo -pix_fmt rgb24 -");
}

#define MOT3D_REQUIRE_FFMPEG()                                                                 \
  do {                                                                                         \
    if (!::mot3d::test::have_program("ffmpeg") || !::mot3d::test::have_program("ffprobe"))     \
      GTEST_SKIP() << "ffmpeg/ffprobe not on PATH (Debian package ffmpeg)";                    \
  } while (0)

}  // namespace mot3d::test
