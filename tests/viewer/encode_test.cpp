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

// One encoder for many images (a video's frames): every image gives the bytes a fresh
// encoder gives, whatever came before it (a larger, a smaller and a different image).
TEST(Png, ReusedEncoderGivesTheBytesOfAFreshOne) {
  PngEncoder reused(1);
  for (const Image& img : {pattern(64, 48, 1), pattern(7, 5, 2), pattern(64, 48, 3), pattern(1, 1, 4)})
    EXPECT_EQ(reused.encode(img), encode_png(img, 1)) << img.width << "x" << img.height;
}

// A frame's buffer comes back for the next one once it is written, sync and async, and
// the frames written from recycled buffers hold their own pixels.
TEST(FrameSink, WrittenFramesLendTheirBuffersToTheNext) {
  for (bool async : {false, true}) {
    const std::string dir = test::temp_dir(async ? "sink_spare_async" : "sink_spare_sync");
    {
      FrameSink sink(dir, 1, nullptr, async);
      EXPECT_TRUE(sink.spare().rgb.empty()) << "nothing written yet";
      sink.push(0, pattern(32, 32, 0));
      sink.finish();
      for (int f = 1; f < 4; ++f) {
        Image img = sink.spare();
        EXPECT_GE(img.rgb.capacity(), 32u * 32 * 3) << "frame " << f << (async ? " async" : " sync");
        const Image want = pattern(32, 32, f);
        img.width = want.width, img.height = want.height;
        img.rgb.assign(want.rgb.begin(), want.rgb.end());
        sink.push(f, std::move(img));
        sink.finish();
      }
    }
    for (int f = 0; f < 4; ++f) {
      const std::string rgb = test::decode_png_rgb(dir + "/" + frame_file_name(f, ".png"));
      const Image want = pattern(32, 32, f);
      EXPECT_TRUE(std::equal(rgb.begin(), rgb.end(), reinterpret_cast<const char*>(want.rgb.data()))) << f;
    }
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
