// PNG and MP4 outputs, decoded back with FFmpeg's libavformat/libavcodec (media_util.cpp).
#include "media_util.hpp"
#include "shared_data.hpp"

#include "mot3d/media/encode.hpp"
#include "mot3d/media/frame_sink.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace mot3d::viewer {
namespace {

Image pattern(int w, int h, int seed) {
  Image img;
  img.width = w;
  img.height = h;
  img.rgb.resize(static_cast<std::size_t>(w) * h * 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      auto* p = &img.rgb[(static_cast<std::size_t>(y) * w + x) * 3];
      p[0] = static_cast<std::uint8_t>(x * 7 + seed);
      p[1] = static_cast<std::uint8_t>(y * 3);
      p[2] = static_cast<std::uint8_t>((x ^ y) + seed * 40);
    }
  return img;
}

bool no_temporaries(const std::string& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().string().find(".tmp.") != std::string::npos) return false;
  return true;
}

TEST(Png, DecodesToTheSamePixelsAtEveryLevel) {
  const std::string dir = test::temp_dir("png");
  const Image img = pattern(37, 23, 1);  // odd sizes: no row padding assumptions
  for (int level : {0, 1, 6, 12}) {
    const std::string p = dir + "/l" + std::to_string(level) + ".png";
    write_png(p, img, level);
    const std::string rgb = test::decode_png_rgb(p);
    ASSERT_EQ(rgb.size(), img.rgb.size()) << "level " << level;
    EXPECT_TRUE(std::equal(rgb.begin(), rgb.end(), reinterpret_cast<const char*>(img.rgb.data())))
        << "level " << level;
  }
  EXPECT_TRUE(no_temporaries(dir));
  fs::remove_all(dir);
}

TEST(Png, BadImageWritesNothing) {
  const std::string dir = test::temp_dir("png_bad");
  Image img = pattern(10, 10, 0);
  img.rgb.resize(17);
  EXPECT_THROW(write_png(dir + "/bad.png", img, 1), std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir + "/bad.png"));
  EXPECT_TRUE(no_temporaries(dir));
  fs::remove_all(dir);
}

TEST(FrameSink, WritesNumberedFramesSyncAndAsync) {
  for (bool async : {false, true}) {
    const std::string dir = test::temp_dir(async ? "sink_async" : "sink_sync");
    {
      FrameSink sink(dir, 1, nullptr, async);
      for (int f : {3, 4, 123}) sink.push(f, pattern(16, 16, f));
      sink.finish();
      EXPECT_EQ(sink.encode_ms().size(), 3u);
    }
    for (const char* name : {"000003.png", "000004.png", "000123.png"})
      EXPECT_TRUE(fs::exists(dir + "/" + name)) << name << (async ? " async" : " sync");
    fs::remove_all(dir);
  }
}

TEST(FrameSink, WorkerErrorsReachTheCaller) {
  const std::string dir = test::temp_dir("sink_err");
  std::ofstream(dir + "/file") << "x";
  FrameSink sink(dir + "/file/frames", 1, nullptr, true);  // a folder under a file: unwritable
  EXPECT_THROW(
      {
        sink.push(0, pattern(8, 8, 0));
        sink.finish();
      },
      std::runtime_error);
}

}  // namespace
}  // namespace mot3d::viewer
