// `mot3d render` end to end, as a child process with DISPLAY unset: frames, video, figures,
// bad input (file:line, exit 1, nothing written), a GL context that cannot be created, and
// the 22 real LiDAR frames of ../shared.
#include "media_util.hpp"
#include "run_binary.hpp"
#include "shared_data.hpp"
#include "tiny_dataset.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <csignal>
#include <fcntl.h>
#include <sstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;

namespace mot3d::test {
namespace {

using Result = RunResult;

Result render(const std::string& args, const std::string& env = "") {
  return run_mot3d_headless("render --quiet " + args, temp_dir("cli_render_log") + "/log", env);
}

TEST(RenderCli, TinyDatasetToFramesVideoAndFigures) {
  const std::string d = write_tiny_dataset("cli_render");
  const std::string out = d + "/out";
  const auto r = render("--points '" + d + "/velodyne' --tracks '" + d + "/states' --gt '" + d + "/label_02' --detections '" +
                        d + "/detection' --calib '" + d + "/calib' --output '" + out + "' --video '" + out +
                        "/v.mp4' --size 320x180 --svg --trajectories");
  ASSERT_EQ(r.rc, 0) << r.log;
  for (const char* f : {"frames/000000.png", "frames/000001.png", "frames/000002.png", "svg/000001.svg",
                        "trajectories.png", "trajectories.svg", "v.mp4"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  EXPECT_EQ(count_files(out + "/frames", ".png"), 3);
  // 3 frames at the export's 2 Hz.
  const DecodedMedia v = decode_media(out + "/v.mp4");
  EXPECT_EQ(v.codec + "," + std::to_string(v.width) + "x" + std::to_string(v.height) + "," + v.pix_fmt + "," +
                std::to_string(v.frames.size()),
            "h264,320x180,yuv420p,3");
  EXPECT_EQ(v.frame_rate_num, 2 * v.frame_rate_den) << v.frame_rate_num << "/" << v.frame_rate_den;
  const std::string rgb = decode_png_rgb(out + "/frames/000001.png");
  ASSERT_EQ(rgb.size(), 320u * 180u * 3u);
  fs::remove_all(d);
}

// Two result sets side by side: one cloud, one camera, a titled panel each; the PDF says
// whose panel is whose, and a set that covers other frames is refused by name.
TEST(RenderCli, ResultSetsSideBySide) {
  const std::string d = write_tiny_dataset("cli_render_sbs");
  fs::create_directories(d + "/base");
  std::ofstream(d + "/base/0000.txt") << "0 7 Car 0 0 0 1 1 2 2 1.5 1.8 4.0 0 1.65 10 0 0.8\n"
                                   "2 7 Car 0 0 0 1 1 2 2 1.5 1.8 4.0 0 1.65 12 0 0.7\n";
  const std::string out = d + "/out";
  const auto r = render("--points '" + d + "/velodyne' --tracks ours='" + d + "/states' --tracks baseline='" + d +
                        "/base' --gt '" + d + "/label_02' --calib '" + d + "/calib' --output '" + out +
                        "' --size 640x240 --pdf");
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_EQ(count_files(out + "/frames", ".png"), 3);
  EXPECT_EQ(decode_png_rgb(out + "/frames/000001.png").size(), 640u * 240u * 3u);
  const std::string text = run_capture("pdftotext '" + out + "/pdf/000002.pdf' - 2>/dev/null");
  EXPECT_NE(text.find("ours"), std::string::npos) << text;
  EXPECT_NE(text.find("baseline"), std::string::npos) << text;
  // Without --gt or --points the two sets cover different frames (0-2 and 0).
  fs::create_directories(d + "/short");
  std::ofstream(d + "/short/0000.txt") << "0 7 Car 0 0 0 1 1 2 2 1.5 1.8 4.0 0 1.65 10 0 0.8\n";
  const auto bad = render("--tracks a='" + d + "/states' --tracks b='" + d + "/short' --output '" + d + "/bad'");
  EXPECT_EQ(bad.rc, 1);
  EXPECT_NE(bad.log.find("--tracks a (frames 0-2) and b (frames 0-0) cover different frames"), std::string::npos) << bad.log;
  EXPECT_FALSE(fs::exists(d + "/bad/frames")) << "nothing written";
  const auto twice = render("--tracks a='" + d + "/states' --tracks a='" + d + "/base' --output '" + d + "/bad'");
  EXPECT_NE(twice.log.find("the name 'a' is given twice"), std::string::npos) << twice.log;
  fs::remove_all(d);
}

// The figure docs/render.md shows: mot3d's and AB3DMOT's KITTI train results on the same
// frames, with the ground truth and each one's failures (no clouds in ../shared: boxes only).
TEST(RenderCli, Mot3dAndAb3dmotSideBySideOnKittiTrain) {
  MOT3D_REQUIRE_SHARED("reference/kitti_train/tracks/ab3dmot/0000.txt");
  const std::string d = temp_dir("cli_render_kitti_sbs");
  const std::string kitti = shared_path("data/kitti");
  ASSERT_EQ(run_mot3d("track --detections '" + kitti + "/detection' --calib '" + kitti + "/calib' --sequences 0000 --output '" +
                          d + "/ours' --quiet",
                      d + "/track.log"),
            0)
      << slurp(d + "/track.log");
  const auto r = render("--tracks mot3d='" + d + "/ours' --tracks AB3DMOT='" +
                        shared_path("reference/kitti_train/tracks/ab3dmot") + "' --gt '" + kitti + "/label_02' --calib '" +
                        kitti + "/calib' --sequence 0000 --frames 104:106 --color-by identity --output '" + d + "/r' --pdf");
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_EQ(count_files(d + "/r/frames", ".png"), 3);
  const std::string text = run_capture("pdftotext '" + d + "/r/pdf/000106.pdf' - 2>/dev/null");
  EXPECT_NE(text.find("AB3DMOT"), std::string::npos);
  EXPECT_NE(text.find("mot3d"), std::string::npos);
  // Each panel marks its own failures against the ground truth (Car, IoU 0.25): here
  // AB3DMOT's track 167 is a false positive.
  EXPECT_NE(text.find("false positive 167"), std::string::npos) << text;
  fs::remove_all(d);
}

TEST(RenderCli, BoxesOnlyAndPointsOnly) {
  const std::string d = write_tiny_dataset("cli_render_parts");
  EXPECT_EQ(render("--gt '" + d + "/label_02' --output '" + d + "/a' --size 64x64 --view bev").rc, 0);
  EXPECT_EQ(count_files(d + "/a/frames", ".png"), 3);
  const auto r = render("--points '" + d + "/velodyne/0000' --output '" + d + "/b' --size 64x64 --view chase --frames 1:2");
  EXPECT_EQ(r.rc, 0) << r.log;
  EXPECT_EQ(count_files(d + "/b/frames", ".png"), 2);
  EXPECT_TRUE(fs::exists(d + "/b/frames/000002.png"));
  fs::remove_all(d);
}

TEST(RenderCli, BadInputNamesFileAndLineAndWritesNothing) {
  const std::string d = write_tiny_dataset("cli_render_bad");
  std::ofstream(d + "/label_02/0000.txt", std::ios::app) << "3 1 Car 0 0 0 1 1 2 2 -1.5 1.8 4.0 0 1.65 9 0\n";
  const auto r = render("--gt '" + d + "/label_02' --output '" + d + "/out'");
  EXPECT_EQ(r.rc, 1) << r.log;
  EXPECT_NE(r.log.find(d + "/label_02/0000.txt:7:"), std::string::npos) << r.log;
  EXPECT_FALSE(fs::exists(d + "/out"));
  const auto s = render("--gt '" + d + "/label_02' --output '" + d + "/out' --size 12xfoo");
  EXPECT_EQ(s.rc, 1) << s.log;
  EXPECT_NE(s.log.find("--size"), std::string::npos) << s.log;
  const auto y = render("--points '" + d + "/velodyne' --output '" + d + "/out' --style '" + d + "/none.yaml'");
  EXPECT_EQ(y.rc, 1) << y.log;
  EXPECT_NE(y.log.find("none.yaml"), std::string::npos) << y.log;
  EXPECT_FALSE(fs::exists(d + "/out/frames/000000.png"));
  fs::remove_all(d);
}

#ifdef MOT3D_VIEWER_GL_OSMESA
TEST(RenderCli, NoGlContextIsAClearErrorNotACrash) {
  const std::string d = write_tiny_dataset("cli_render_nogl");
  // Mesa then offers at most OpenGL 2.1, and VTK needs a 3.2 core context.
  const auto r = render("--gt '" + d + "/label_02' --output '" + d + "/out'", "MESA_GL_VERSION_OVERRIDE=2.1");
  EXPECT_EQ(r.rc, 1) << r.log;
  EXPECT_NE(r.log.find("mot3d: error: cannot create an OSMesa OpenGL 3.2 core context"), std::string::npos) << r.log;
  EXPECT_EQ(count_files(d + "/out/frames", ".png"), 0);
  fs::remove_all(d);
}
#endif

// SIGINT while the MP4 is being encoded: the command stops at the next frame, removes the
// video's temporary and dies of the signal (exit status 130 in a shell); no MP4 appears.
TEST(RenderCli, InterruptLeavesNoVideoAndNoTemporary) {
  const std::string d = temp_dir("cli_render_sigint");
  fs::create_directories(d + "/clouds");
  for (int f = 0; f < 600; ++f) {  // enough frames to still be rendering when the signal comes
    pointcloud::PointCloud c;
    c.has_intensity = true;
    for (int i = 0; i < 100; ++i) c.push_back(5.0f + 0.1f * i, 0.01f * f, -1.6f, 0.5f);
    char name[64];
    std::snprintf(name, sizeof name, "/clouds/%06d.bin", f);
    pointcloud::write_kitti_bin(d + name, c);
  }
  const std::string out = d + "/out", clouds = d + "/clouds", video = out + "/v.mp4";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::unsetenv("DISPLAY");
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execl(MOT3D_BINARY, "mot3d", "render", "--quiet", "--points", clouds.c_str(), "--output", out.c_str(), "--video",
            video.c_str(), "--no-frames", "--size", "320x180", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // The run writes into its staging folder inside the output folder (io::OutputRun).
  const std::string temp = out + "/.mot3d-staging." + std::to_string(pid) + "/v.mp4.tmp." + std::to_string(pid);
  bool encoding = false;
  for (int i = 0; i < 6000 && !encoding; ++i) {  // up to 60 s for the renderer to start
    encoding = fs::exists(temp);
    if (!encoding) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(encoding) << "the video temporary never appeared";
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGINT)
      << (WIFEXITED(status) ? "exited " + std::to_string(WEXITSTATUS(status)) : "other signal");
  EXPECT_FALSE(fs::exists(video));
  EXPECT_FALSE(fs::exists(temp));
  if (fs::exists(out))
    for (const auto& e : fs::directory_iterator(out)) ADD_FAILURE() << "left behind: " << e.path();
  fs::remove_all(d);
}

TEST(RenderCli, RealLidarSequenceToVideo) {
  MOT3D_REQUIRE_SHARED("data/lidar_pcd/udacity_data_1");
  const std::string out = temp_dir("cli_render_udacity");
  const auto r = render("--points '" + shared_path("data/lidar_pcd/udacity_data_1") + "' --output '" + out +
                        "' --video '" + out + "/udacity.mp4' --no-frames");
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_EQ(probe_video(out + "/udacity.mp4"), "h264,1280,720,yuv420p,22");
  EXPECT_EQ(count_files(out + "/frames", ".png"), 0) << "--no-frames";
  fs::remove_all(out);
}

}  // namespace
}  // namespace mot3d::test
