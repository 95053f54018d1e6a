// `mot3d render` end to end, as a child process with DISPLAY unset: frames, video, figures,
// bad input (file:line, exit 1, nothing written), a GL context that cannot be created, and
// the 22 real LiDAR frames of ../shared.
#include "media_util.hpp"
#include "tiny_dataset.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace mot3d::test {
namespace {

struct Result {
  int rc;
  std::string log;
};

Result render(const std::string& args, const std::string& env = "") {
  const std::string log = temp_dir("cli_render_log") + "/log";
  const std::string cmd = "env -u DISPLAY " + env + " '" MOT3D_BINARY "' render --quiet " + args + " > '" + log + "' 2>&1";
  const int status = std::system(cmd.c_str());
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ss.str()};
}

int count_files(const std::string& dir, const std::string& ext) {
  if (!fs::exists(dir)) return 0;
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().extension() == ext;
  return n;
}

TEST(RenderCli, TinyDatasetToFramesVideoAndFigures) {
  MOT3D_REQUIRE_FFMPEG();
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
  EXPECT_EQ(probe_video(out + "/v.mp4"), "h264,320,180,yuv420p,3");
  const std::string fps = run_capture("ffprobe -v error -select_streams v:0 -show_entries stream=r_frame_rate -of csv=p=0 '" +
                                      out + "/v.mp4'");
  EXPECT_EQ(fps.substr(0, 3), "2/1") << fps;
  const std::string rgb = decode_png_rgb(out + "/frames/000001.png");
  ASSERT_EQ(rgb.size(), 320u * 180u * 3u);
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

TEST(RenderCli, RealLidarSequenceToVideo) {
  MOT3D_REQUIRE_SHARED("data/lidar_pcd/udacity_data_1");
  MOT3D_REQUIRE_FFMPEG();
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
