// PNG and MP4 outputs, checked with ffmpeg/ffprobe as the decoder.
#include "media_util.hpp"
#include "shared_data.hpp"

#include "mot3d/viewer/encode.hpp"
#include "mot3d/viewer/frame_sink.hpp"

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
  MOT3D_REQUIRE_FFMPEG();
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

TEST(Video, NFramesDecodeToNFramesOfTheRightSize) {
  MOT3D_REQUIRE_FFMPEG();
  const std::string dir = test::temp_dir("video");
  VideoOptions o;
  o.fps = 5;
  {
    VideoWriter v(dir + "/a.mp4", 64, 48, o);
    for (int i = 0; i < 7; ++i) v.write(pattern(64, 48, i));
    EXPECT_FALSE(fs::exists(dir + "/a.mp4")) << "appears only when complete";
    v.close();
  }
  EXPECT_EQ(test::probe_video(dir + "/a.mp4"), "h264,64,48,yuv420p,7");
  // Odd sizes are padded by one pixel (yuv420p needs even ones) instead of failing.
  {
    VideoWriter v(dir + "/odd.mp4", 33, 21, o);
    for (int i = 0; i < 3; ++i) v.write(pattern(33, 21, i));
    v.close();
  }
  EXPECT_EQ(test::probe_video(dir + "/odd.mp4"), "h264,34,22,yuv420p,3");
  EXPECT_TRUE(no_temporaries(dir));
  fs::remove_all(dir);
}

TEST(Video, AbandonedOrImpossibleVideosLeaveNothing) {
  const std::string dir = test::temp_dir("video_bad");
  VideoOptions o;
  o.ffmpeg = "/nonexistent/ffmpeg";
  try {
    VideoWriter v(dir + "/a.mp4", 64, 48, o);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("ffmpeg"), std::string::npos) << e.what();
  }
  if (test::have_program("ffmpeg")) {
    {
      VideoWriter v(dir + "/b.mp4", 64, 48, VideoOptions{});
      v.write(pattern(64, 48, 0));
      EXPECT_THROW(v.write(pattern(32, 48, 0)), std::invalid_argument);
    }  // destroyed without close()
    EXPECT_FALSE(fs::exists(dir + "/b.mp4"));
    VideoOptions bad;
    bad.codec = "no_such_codec";
    VideoWriter v(dir + "/c.mp4", 64, 48, bad);
    try {
      for (int i = 0; i < 50; ++i) v.write(pattern(64, 48, 0));
      v.close();
      FAIL() << "expected ffmpeg to fail";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("ffmpeg"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(dir + "/c.mp4"));
  }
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
