// VideoWriter (in-process FFmpeg): a known sequence decoded back with libavformat/libavcodec
// (frame count, size, rate, colours, orientation), odd sizes, faststart, and every failure
// (bad encoder or option, unwritable folder, full disk, interrupt, abandoned writer) leaving
// neither the final file nor a temporary.
#include "media_util.hpp"
#include "shared_data.hpp"

#include "mot3d/media/encode.hpp"
#include "mot3d/media/frame_sink.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sched.h>
#include <set>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace mot3d::viewer {
namespace {

using Rgb = std::array<int, 3>;

// Left half `left`, right half `right`: checks colours and that nothing is mirrored.
Image two_colours(int w, int h, Rgb left, Rgb right) {
  Image img;
  img.width = w;
  img.height = h;
  img.rgb.resize(static_cast<std::size_t>(w) * h * 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c)
        img.rgb[(static_cast<std::size_t>(y) * w + x) * 3 + c] = static_cast<std::uint8_t>(x < w / 2 ? left[c] : right[c]);
  return img;
}

// Incompressible frames: the encoder output grows fast (full-disk tests).
Image noise(int w, int h, unsigned seed) {
  Image img;
  img.width = w;
  img.height = h;
  img.rgb.resize(static_cast<std::size_t>(w) * h * 3);
  std::mt19937 rng(seed);
  for (auto& b : img.rgb) b = static_cast<std::uint8_t>(rng());
  return img;
}

std::set<std::string> files_in(const std::string& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

::testing::AssertionResult near(const std::uint8_t* got, Rgb want, int tol) {
  for (int c = 0; c < 3; ++c)
    if (std::abs(got[c] - want[c]) > tol)
      return ::testing::AssertionFailure() << "got (" << int(got[0]) << "," << int(got[1]) << "," << int(got[2])
                                           << ") want (" << want[0] << "," << want[1] << "," << want[2] << ") +-" << tol;
  return ::testing::AssertionSuccess();
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

Rgb colour_of_frame(int i) { return {20 + 30 * i, 200 - 25 * i, 90}; }

TEST(Video, KnownSequenceDecodesBackFrameByFrame) {
  const std::string dir = test::temp_dir("video_known");
  const std::string path = dir + "/a.mp4";
  VideoOptions o;
  o.fps = 5;
  {
    VideoWriter v(path, 64, 48, o);
    for (int i = 0; i < 7; ++i) v.write(two_colours(64, 48, colour_of_frame(i), {10, 10, 240}));
    EXPECT_FALSE(fs::exists(path)) << "appears only when complete";
    EXPECT_TRUE(fs::exists(v.temporary_path()));
    v.close();
    EXPECT_EQ(v.frames_written(), 7);
  }
  EXPECT_EQ(files_in(dir), std::set<std::string>{"a.mp4"});
  const test::DecodedMedia m = test::decode_media(path);
  ASSERT_EQ(m.error, "");
  EXPECT_EQ(m.container.substr(0, 3), "mov");
  EXPECT_EQ(m.codec, "h264");
  EXPECT_EQ(m.pix_fmt, "yuv420p");
  EXPECT_EQ(m.width, 64);
  EXPECT_EQ(m.height, 48);
  EXPECT_EQ(m.frame_rate_num, 5 * m.frame_rate_den);
  ASSERT_EQ(m.frames.size(), 7u);
  for (std::size_t i = 0; i < 7; ++i) {  // BT.601 limited range and crf 20: a few levels off
    EXPECT_TRUE(near(m.rgb(i, 8, 24), colour_of_frame(static_cast<int>(i)), 6)) << "frame " << i;
    EXPECT_TRUE(near(m.rgb(i, 56, 24), {10, 10, 240}, 6)) << "frame " << i;
    EXPECT_TRUE(near(m.rgb(i, 8, 47), colour_of_frame(static_cast<int>(i)), 6)) << "frame " << i << ", last row";
    EXPECT_TRUE(near(m.rgb(i, 63, 0), {10, 10, 240}, 6)) << "frame " << i << ", first row";
  }
  // faststart: the index ("moov") precedes the samples ("mdat").
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_NE(bytes.find("moov"), std::string::npos);
  EXPECT_LT(bytes.find("moov"), bytes.find("mdat"));
  fs::remove_all(dir);
}

// The overlapped path of `mot3d render`: FrameSink's worker feeds the encoder, in order;
// an encoder error on the worker reaches the caller and leaves no file.
TEST(Video, FrameSinkWorkerEncodesInOrderAndReportsErrors) {
  const std::string dir = test::temp_dir("video_sink");
  {
    VideoWriter v(dir + "/a.mp4", 64, 48, VideoOptions{});
    {
      FrameSink sink("", 1, &v, /*async=*/true);
      for (int i = 0; i < 7; ++i) sink.push(i, two_colours(64, 48, colour_of_frame(i), colour_of_frame(i)));
      sink.finish();
    }
    v.close();
  }
  const test::DecodedMedia m = test::decode_media(dir + "/a.mp4");
  ASSERT_EQ(m.frames.size(), 7u) << m.error;
  for (std::size_t i = 0; i < 7; ++i) EXPECT_TRUE(near(m.rgb(i, 32, 24), colour_of_frame(static_cast<int>(i)), 6)) << i;
  std::atomic<bool> stop{false};
  VideoOptions o;
  o.stop = &stop;
  const std::string e = error_of([&] {
    VideoWriter v(dir + "/b.mp4", 64, 48, o);
    FrameSink sink("", 1, &v, /*async=*/true);
    stop = true;
    for (int i = 0; i < 10; ++i) sink.push(i, two_colours(64, 48, {1, 2, 3}, {4, 5, 6}));
    sink.finish();
  });
  EXPECT_EQ(e, dir + "/b.mp4: interrupted");
  EXPECT_EQ(files_in(dir), std::set<std::string>{"a.mp4"});
  fs::remove_all(dir);
}

TEST(Video, OddSizesArePaddedByRepeatingTheEdge) {
  const std::string dir = test::temp_dir("video_odd");
  for (auto [w, h] : {std::pair{33, 21}, std::pair{17, 10}, std::pair{16, 9}}) {
    const std::string path = dir + "/" + std::to_string(w) + "x" + std::to_string(h) + ".mp4";
    {
      VideoWriter v(path, w, h, VideoOptions{});
      for (int i = 0; i < 3; ++i) v.write(two_colours(w, h, {250, 20, 20}, {20, 20, 250}));
      v.close();
    }
    const test::DecodedMedia m = test::decode_media(path);
    ASSERT_EQ(m.error, "");
    EXPECT_EQ(m.width, w + (w & 1)) << path;
    EXPECT_EQ(m.height, h + (h & 1)) << path;
    ASSERT_EQ(m.frames.size(), 3u) << path;
    EXPECT_TRUE(near(m.rgb(2, 1, 1), {250, 20, 20}, 8)) << path;
    EXPECT_TRUE(near(m.rgb(2, m.width - 1, m.height - 1), {20, 20, 250}, 8)) << path << ": padding repeats the edge";
  }
  fs::remove_all(dir);
}

TEST(Video, ChosenTemporaryIsUsedAndRenamed) {
  const std::string dir = test::temp_dir("video_temp");
  fs::create_directories(dir + "/staging");
  VideoOptions o;
  o.temporary = dir + "/staging/a.mp4.part";
  VideoWriter v(dir + "/a.mp4", 32, 32, o);
  v.write(two_colours(32, 32, {0, 0, 0}, {255, 255, 255}));
  EXPECT_TRUE(fs::exists(o.temporary));
  v.close();
  EXPECT_FALSE(fs::exists(o.temporary));
  EXPECT_EQ(test::probe_video(dir + "/a.mp4"), "h264,32,32,yuv420p,1");
  fs::remove_all(dir);
}

TEST(Video, EncoderErrorsNameThePathAndLeaveNothing) {
  const std::string dir = test::temp_dir("video_codec");
  std::ofstream(dir + "/old.mp4") << "previous";
  VideoOptions bad_codec;
  bad_codec.codec = "no_such_codec";
  std::string e = error_of([&] { VideoWriter v(dir + "/old.mp4", 64, 48, bad_codec); });
  EXPECT_EQ(e.rfind(dir + "/old.mp4: encoder 'no_such_codec'", 0), 0u) << e;
  VideoOptions bad_preset;
  bad_preset.preset = "warp-speed";
  e = error_of([&] { VideoWriter v(dir + "/old.mp4", 64, 48, bad_preset); });
  EXPECT_EQ(e.rfind(dir + "/old.mp4: cannot open encoder libx264 (preset 'warp-speed'", 0), 0u) << e;
  VideoOptions audio;
  audio.codec = "aac";
  e = error_of([&] { VideoWriter v(dir + "/old.mp4", 64, 48, audio); });
  EXPECT_NE(e.find("not a video encoder"), std::string::npos) << e;
  e = error_of([&] { VideoWriter(dir + "/x.mp4", 64, 48, VideoOptions{}).close(); });
  EXPECT_EQ(e, dir + "/x.mp4: no frames were written");
  {
    VideoWriter v(dir + "/old.mp4", 64, 48, VideoOptions{});
    v.write(two_colours(64, 48, {1, 2, 3}, {4, 5, 6}));
    EXPECT_THROW(v.write(two_colours(32, 48, {1, 2, 3}, {4, 5, 6})), std::invalid_argument);
  }  // destroyed without close()
  std::ifstream in(dir + "/old.mp4");
  std::string old;
  in >> old;
  EXPECT_EQ(old, "previous") << "a failed encode leaves an existing file alone";
  EXPECT_EQ(files_in(dir), std::set<std::string>{"old.mp4"});
  fs::remove_all(dir);
}

TEST(Video, UnwritableDestinationIsAClearError) {
  const std::string dir = test::temp_dir("video_unwritable");
  std::ofstream(dir + "/file") << "x";
  std::string e = error_of([&] { VideoWriter v(dir + "/file/v.mp4", 64, 48, VideoOptions{}); });
  EXPECT_EQ(e, dir + "/file/v.mp4: cannot create " + dir + "/file/v.mp4.tmp." + std::to_string(::getpid()) +
                   ": Not a directory");
  e = error_of([&] { VideoWriter v(dir + "/missing/v.mp4", 64, 48, VideoOptions{}); });
  EXPECT_NE(e.find("/missing/v.mp4: cannot create "), std::string::npos) << e;
  EXPECT_NE(e.find(": No such file or directory"), std::string::npos) << e;
  EXPECT_EQ(files_in(dir), std::set<std::string>{"file"});
  fs::remove_all(dir);
}

// Writes noise frames into `path` until the writer throws; returns the message.
std::string fill_until_error(const std::string& path, int max_frames) {
  return error_of([&] {
    VideoOptions o;
    o.crf = 0;  // lossless: about 1 byte per pixel per frame
    VideoWriter v(path, 320, 240, o);
    for (int i = 0; i < max_frames; ++i) v.write(noise(320, 240, static_cast<unsigned>(i)));
    v.close();
  });
}

TEST(Video, FileSizeLimitIsAWriteErrorWithFFmpegsText) {
  const std::string dir = test::temp_dir("video_fsize");
  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  rlimit small = old;
  small.rlim_cur = 256 * 1024;  // bytes
  auto* old_handler = std::signal(SIGXFSZ, SIG_IGN);  // write() then fails with EFBIG
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  const std::string e = fill_until_error(dir + "/v.mp4", 200);
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_EQ(e.rfind(dir + "/v.mp4: ", 0), 0u) << e;
  EXPECT_NE(e.find("File too large"), std::string::npos) << e;
  EXPECT_TRUE(files_in(dir).empty());
  fs::remove_all(dir);
}

// A real full disk: a 512 kB tmpfs in a private mount namespace of a child process (needs
// CAP_SYS_ADMIN, e.g. root in a container; skipped otherwise, the size-limit test above
// covers the same error path).
TEST(Video, FullDiskIsAWriteErrorAndLeavesNothing) {
  const std::string dir = test::temp_dir("video_full");
  const std::string log = test::temp_dir("video_full_log") + "/message";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    if (::unshare(CLONE_NEWNS) != 0 || ::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0 ||
        ::mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=512k") != 0)
      ::_exit(77);
    const std::string e = fill_until_error(dir + "/v.mp4", 200);
    std::ofstream(log) << e;
    ::_exit(files_in(dir).empty() ? 0 : 1);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  if (WEXITSTATUS(status) == 77) GTEST_SKIP() << "cannot mount a tmpfs here (needs CAP_SYS_ADMIN)";
  EXPECT_EQ(WEXITSTATUS(status), 0) << "files left on the full disk";
  std::ifstream in(log);
  const std::string e((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(e.rfind(dir + "/v.mp4: ", 0), 0u) << e;
  EXPECT_NE(e.find("No space left on device"), std::string::npos) << e;
  fs::remove_all(dir);
  fs::remove_all(fs::path(log).parent_path());
}

TEST(Video, InterruptStopsAndRemovesTheTemporary) {
  const std::string dir = test::temp_dir("video_stop");
  std::atomic<bool> stop{false};
  VideoOptions o;
  o.stop = &stop;
  const std::string e = error_of([&] {
    VideoWriter v(dir + "/v.mp4", 64, 48, o);
    for (int i = 0; i < 3; ++i) v.write(two_colours(64, 48, {1, 2, 3}, {4, 5, 6}));
    stop = true;  // what the CLI's SIGINT handler does
    v.write(two_colours(64, 48, {1, 2, 3}, {4, 5, 6}));
  });
  EXPECT_EQ(e, dir + "/v.mp4: interrupted");
  EXPECT_TRUE(files_in(dir).empty());
  stop = false;
  {  // a caller that ignores the error cannot close() its way to a file
    VideoWriter v(dir + "/u.mp4", 64, 48, o);
    stop = true;
    EXPECT_THROW(v.write(two_colours(64, 48, {1, 2, 3}, {4, 5, 6})), std::runtime_error);
    stop = false;
    EXPECT_THROW(v.close(), std::logic_error);
  }
  EXPECT_TRUE(files_in(dir).empty());
  const std::string e2 = error_of([&] {
    VideoWriter v(dir + "/w.mp4", 64, 48, o);
    v.write(two_colours(64, 48, {1, 2, 3}, {4, 5, 6}));
    stop = true;
    v.close();
  });
  EXPECT_EQ(e2, dir + "/w.mp4: interrupted");
  EXPECT_TRUE(files_in(dir).empty());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mot3d::viewer
