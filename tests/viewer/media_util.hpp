// Decoding our outputs back with FFmpeg's demuxers and decoders (libavformat/libavcodec),
// independently of the code under test: the tests check the files, not our writing of them.
#pragma once

#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

namespace mot3d::test {

/// Whether a program is on PATH (the vector tests read PDFs with poppler-utils, SVGs with xmllint).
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

/// A media file decoded completely: its first video stream's description and every frame
/// converted to RGB24 (rows packed, width * 3 bytes).
struct DecodedMedia {
  std::string error;  ///< non-empty: the file could not be opened or decoded (what FFmpeg said)
  std::string container, codec, pix_fmt;
  int width = 0, height = 0;
  int frame_rate_num = 0, frame_rate_den = 0;  ///< the stream's average frame rate
  std::vector<std::vector<std::uint8_t>> frames;
  /// RGB of pixel (x, y) of frame f.
  const std::uint8_t* rgb(std::size_t f, int x, int y) const {
    return frames.at(f).data() + (static_cast<std::size_t>(y) * width + x) * 3;
  }
};

DecodedMedia decode_media(const std::string& path);

/// "codec,width,height,pix_fmt,frames" of a video (frames counted by decoding them all).
std::string probe_video(const std::string& path);

/// RGB bytes of a PNG (empty if it does not decode).
std::string decode_png_rgb(const std::string& path);

}  // namespace mot3d::test
