// Decoding our outputs back with FFmpeg's demuxers and decoders (libavformat/libavcodec),
// independently of the code under test: the tests check the files, not our writing of them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mot3d::test {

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
