// Hostile inputs to every reader: each is refused with `path:line: message` (or
// `path: message`), never crashes, never blocks, never allocates from a lying header.
// The inputs are small files under tests/data/robustness/.
#include "mot3d/io/config_yaml.hpp"
#include "mot3d/io/errors.hpp"
#include "mot3d/io/input_file.hpp"
#include "mot3d/io/kitti.hpp"
#include "mot3d/io/output_run.hpp"
#include "mot3d/pointcloud/pointcloud.hpp"
#include "mot3d/io/poses.hpp"
#include "mot3d/io/state_export.hpp"
#include "mot3d/io/text_format.hpp"
#include "mot3d/io/trace_io.hpp"
#include "shared_data.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace mot3d;

namespace {

const std::string kData = std::string(MOT3D_SOURCE_DIR) + "/tests/data/robustness/";

// The message of the ParseError thrown by fn ("" if none was thrown).
std::string error_of(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const io::ParseError& e) {
    return e.what();
  }
  return "";
}

void expect_error(const std::function<void()>& fn, const std::string& prefix, const std::string& part) {
  const std::string e = error_of(fn);
  EXPECT_EQ(e.rfind(prefix, 0), 0u) << "message: '" << e << "', expected to start with '" << prefix << "'";
  EXPECT_NE(e.find(part), std::string::npos) << "message: '" << e << "', expected to contain '" << part << "'";
}

}  // namespace

TEST(Formatting, HugeValuesAreWrittenWholeNotTruncated) {
  io::KittiObject o;
  o.type = "Car";
  o.box.x = 1e300;  // "%.6f" of it is 308 characters
  o.score = -1e300;
  const std::string s = io::format_kitti_object(o);
  EXPECT_GT(s.size(), 600u);
  EXPECT_EQ(s.find('\0'), std::string::npos);
  EXPECT_EQ(s.substr(s.size() - 7), ".000000");
  EXPECT_EQ(s.rfind("0 -1 Car ", 0), 0u);
  EXPECT_EQ(io::format_text("%s-%d", std::string(1000, 'a').c_str(), 7).size(), 1002u);
}

TEST(DetectionReader, MagnitudesAndFramesAreBounded) {
  expect_error([] { io::read_kitti_detections(kData + "huge_coordinate/0000.txt"); },
               kData + "huge_coordinate/0000.txt:2: ", "field 'x' = 1e308 is outside");
  expect_error([] { io::read_kitti_detections(kData + "frame_1e9/0000.txt"); }, kData + "frame_1e9/0000.txt:2: ",
               "field 'frame' = 1000000000 is outside [0, 1000000]");
  expect_error([] { io::read_kitti_detections(kData + "frame_overflow/0000.txt"); },
               kData + "frame_overflow/0000.txt:2: ", "is outside");
  expect_error([] { io::parse_kitti_detections("0,2,0,0,1,1,0.5,1.5,1.6,200,0,0,10,0,0\n", "d.txt"); }, "d.txt:1: ",
               "field 'l' = 200 is outside [-100, 100]");
  expect_error([] { io::parse_kitti_detections("0,1e30,0,0,1,1,0.5,1.5,1.6,2,0,0,10,0,0\n", "d.txt"); }, "d.txt:1: ",
               "field 'type_id' is not an integer");
  expect_error([] { io::parse_kitti_detections("0,2,0,0,1,1,1e9,1.5,1.6,2,0,0,10,0,0\n", "d.txt"); }, "d.txt:1: ",
               "field 'score'");
}

TEST(LabelReader, DontCarePlaceholdersPassButHugeValuesDoNot) {
  const auto ok = io::parse_kitti_tracking(
      "0 -1 DontCare -1 -1 -10 1 2 3 4 -1 -1 -1 -1000 -1000 -1000 -10\n", "l.txt");
  ASSERT_EQ(ok.size(), 1u);
  EXPECT_EQ(ok[0].box.x, -1000);
  expect_error([] { io::parse_kitti_tracking("0 1 Car 0 1e300 0 1 2 3 4 1 1 1 0 0 10 0\n", "l.txt"); }, "l.txt:1: ",
               "field 'occluded'");
  expect_error([] { io::parse_kitti_tracking("0 1 Car 0 0 0 1 2 3 4 1 1 1 0 0 10 0 1e300\n", "l.txt"); }, "l.txt:1: ",
               "field 'score'");
  expect_error([] { io::parse_kitti_tracking("0 99999999999 Car 0 0 0 1 2 3 4 1 1 1 0 0 10 0\n", "l.txt"); },
               "l.txt:1: ", "field 'track_id'");
}

TEST(PoseReader, WorldCoordinatesAreBounded) {
  const std::string dir = test::temp_dir("poses_bound");
  std::ofstream(dir + "/p.txt") << "0 0 0 0 0 0\n1 0.1 1e300 0 0 0\n";
  expect_error([&] { io::read_poses(dir + "/p.txt"); }, dir + "/p.txt:2: ", "field 'x'");
}

TEST(InputFiles, DirectoriesAndFifosAreRefusedWithoutBlocking) {
  const std::string dir = test::temp_dir("nonregular");
  expect_error([&] { io::read_kitti_detections(dir); }, dir + ":0: ", "not a regular file (a directory)");
  const std::string fifo = dir + "/fifo.txt";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Without O_NONBLOCK this open would wait for a writer forever.
  expect_error([&] { io::read_kitti_detections(fifo); }, fifo + ":0: ", "not a regular file (a FIFO)");
  expect_error([&] { pointcloud::read_point_cloud(dir + "/x.pcd"); }, dir + "/x.pcd:0: ", "cannot open");
  expect_error([&] { io::read_kitti_tracking("/dev/null"); }, "/dev/null:0: ", "a device");
  expect_error([&] { io::load_tracker_config(fifo); }, fifo + ":0: ", "a FIFO");
}

TEST(PcdReader, HeadersAreValidatedBeforePclReadsAByte) {
  const std::string c = kData + "clouds/";
  expect_error([&] { pointcloud::read_point_cloud(c + "one_byte.pcd"); }, c + "one_byte.pcd:0: ", "not a PCD file");
  expect_error([&] { pointcloud::read_point_cloud(c + "size_type_mismatch.pcd"); }, c + "size_type_mismatch.pcd:",
               "SIZE 1 does not match TYPE F");
  expect_error([&] { pointcloud::read_point_cloud(c + "short_binary.pcd"); }, c + "short_binary.pcd:0: ",
               "the header declares 16000");
  expect_error([&] { pointcloud::read_point_cloud(c + "count_mismatch.pcd"); }, c + "count_mismatch.pcd:",
               "must list the same number of entries");
  expect_error([&] { pointcloud::read_point_cloud(c + "points_mismatch.pcd"); }, c + "points_mismatch.pcd:0: ",
               "differs from POINTS");
  expect_error([&] { pointcloud::read_point_cloud(c + "huge_points.pcd"); }, c + "huge_points.pcd:", "is more than");
  expect_error([&] { pointcloud::read_point_cloud(c + "compressed_lies.pcd"); }, c + "compressed_lies.pcd:0: ",
               "compressed size");
  expect_error([&] { pointcloud::read_point_cloud(c + "no_data_line.pcd"); }, c + "no_data_line.pcd:0: ", "DATA line");
  // Found by fuzz_pcd: VERSION 0 made PCL read the data by older rules and crash.
  expect_error([&] { pointcloud::read_point_cloud(c + "fuzz_version0_crash.pcd"); }, c + "fuzz_version0_crash.pcd:2: ",
               "VERSION must be 0.7");
  // Found by fuzz_pcd: a second FIELDS line made PCL throw std::length_error.
  expect_error([&] { pointcloud::read_point_cloud(c + "fuzz_fields_twice.pcd"); }, c + "fuzz_fields_twice.pcd:3: ",
               "FIELDS given twice");
  // Found by fuzz_pcd: without a 'z' field PCL requested a garbage-sized allocation.
  expect_error([&] { pointcloud::read_point_cloud(c + "fuzz_no_lowercase_z.pcd"); }, c + "fuzz_no_lowercase_z.pcd:2: ",
               "FIELDS has no 'z'");
  const auto good = pointcloud::read_point_cloud(c + "good_ascii.pcd");
  ASSERT_EQ(good.size(), 2u);
  EXPECT_EQ(good.z[1], 6.0f);
  EXPECT_EQ(good.intensity[0], 0.5f);
}

TEST(PcdReader, DataThatReadsLikeHeaderLinesIsRefusedBeforePcl) {
  // Found by fuzz_pcd: binary data starting "# ..." then "FIELDS0.7" after the DATA line;
  // PCL parsed those as header lines and crashed (SEGV).
  const std::string c = kData + "clouds/";
  expect_error([&] { pointcloud::read_point_cloud(c + "fuzz_header_after_data.pcd"); }, c + "fuzz_header_after_data.pcd:11: ",
               "starts like a header line ('FIELDS')");
  // A binary payload that merely starts with '#' or a blank line still reads.
  const std::string dir = test::temp_dir("pcd_hash_data");
  pointcloud::PointCloud cloud;
  cloud.push_back(35.0f / 256 + 1e-7f, 0, 0, 0);  // whatever its bytes, the writer's own file must read
  pointcloud::write_pcd(dir + "/c.pcd", cloud, pointcloud::PcdEncoding::Binary);
  EXPECT_EQ(pointcloud::read_point_cloud(dir + "/c.pcd").size(), 1u);
}

TEST(PcdReader, HeaderLinesAreReadAsPclReadsThem) {
  // PCL trims every header line and ends its header at a line left empty. Found by fuzz_pcd:
  // a line of one blank before VERSION ended PCL's header there, and PCL crashed (SEGV).
  const std::string c = kData + "clouds/";
  expect_error([&] { pointcloud::read_point_cloud(c + "fuzz_blank_led_header_line.pcd"); }, c + "fuzz_blank_led_header_line.pcd:7: ",
               "line of only blanks");
  // Also found: a form feed before FIELDS in the data after DATA; trimmed, PCL applied it.
  expect_error([&] { pointcloud::read_point_cloud(c + "fuzz_formfeed_header_after_data.pcd"); },
               c + "fuzz_formfeed_header_after_data.pcd:12: ", "starts like a header line ('FIELDS')");
  // What PCL trims away is accepted: CRLF line ends, indented lines.
  const std::string dir = test::temp_dir("pcd_crlf");
  std::ofstream(dir + "/crlf.pcd") << "VERSION 0.7\r\nFIELDS x y z\r\n  SIZE 4 4 4\r\nTYPE F F F\r\nWIDTH 1\r\n"
                                      "HEIGHT 1\r\nPOINTS 1\r\nDATA ascii\r\n1 2 3\r\n";
  const pointcloud::PointCloud crlf = pointcloud::read_point_cloud(dir + "/crlf.pcd");
  ASSERT_EQ(crlf.size(), 1u);
  EXPECT_EQ(crlf.z[0], 3.0f);
}

TEST(PcdReader, ItsOwnBinaryOutputStillReads) {
  const std::string dir = test::temp_dir("pcd_roundtrip");
  pointcloud::PointCloud cloud;
  for (int i = 0; i < 100; ++i) cloud.push_back(i, -i, 0.5f * i, 0.01f * i);
  for (auto enc : {pointcloud::PcdEncoding::Ascii, pointcloud::PcdEncoding::Binary, pointcloud::PcdEncoding::BinaryCompressed}) {
    pointcloud::write_pcd(dir + "/c.pcd", cloud, enc);
    const auto back = pointcloud::read_point_cloud(dir + "/c.pcd");
    ASSERT_EQ(back.size(), 100u);
    EXPECT_EQ(back.y[99], -99.0f);
  }
}

TEST(BinReader, SizeMustBeAMultipleOfTheRecord) {
  const std::string c = kData + "clouds/";
  expect_error([&] { pointcloud::read_point_cloud(c + "seventeen_bytes.bin"); }, c + "seventeen_bytes.bin:0: ",
               "not a multiple of 16");
}

TEST(PlyReader, AVertexCountTheFileCannotHoldIsRefused) {
  const std::string c = kData + "clouds/";
  const std::string e = error_of([&] { pointcloud::read_point_cloud(c + "lying_vertex_count.ply"); });
  EXPECT_EQ(e.rfind(c + "lying_vertex_count.ply:", 0), 0u) << e;
}

TEST(PlyReader, AListInTheVertexElementIsRefusedBeforePcl) {
  // Found by fuzz_ply: PCL's reader aborted on an assertion for this file.
  const std::string c = kData + "clouds/";
  expect_error([&] { pointcloud::read_point_cloud(c + "fuzz_vertex_list_assert.ply"); }, c + "fuzz_vertex_list_assert.ply:4: ",
               "in element vertex: point clouds need scalar vertex properties");
}

TEST(ConfigYaml, SizesAreBoundedAndErrorsCarryTheLine) {
  const std::string c = kData + "config/";
  expect_error([&] { io::load_tracker_config(c + "history_length.yaml"); }, c + "history_length.yaml:2: ",
               "key 'history_length': value 100000000 out of range [2, 10000]");
  expect_error([&] { io::load_tracker_config(c + "size_window.yaml"); }, c + "size_window.yaml:3: ",
               "key 'classes.Car.size_window': value 5000000 out of range [1, 1000]");
  expect_error([&] { io::load_tracker_config(c + "bad_conversion.yaml"); }, c + "bad_conversion.yaml:1: ",
               "history_length");
  expect_error([&] { io::load_tracker_config(c + "max_dt.yaml"); }, c + "max_dt.yaml:", "max_dt");
}

TEST(JsonLines, FloatsInIntegerFieldsAreRefusedNotCast) {
  const std::string j = kData + "json/";
  expect_error([&] { io::read_state_export(j + "float_frame.jsonl"); }, j + "float_frame.jsonl:2: ",
               "expected an integer");
  expect_error([&] { io::read_trace(j + "float_det.trace.jsonl"); }, j + "float_det.trace.jsonl:2: ",
               "expected an integer");
}

TEST(OutputRun, StagesCommitsAndLocks) {
  const std::string dir = test::temp_dir("output_run");
  {
    io::OutputRun run(dir + "/out");
    std::ofstream(run.path("a.txt")) << "a";
    fs::create_directories(run.staging() + "/sub");
    std::ofstream(run.path("sub/b.txt")) << "b";
    EXPECT_FALSE(fs::exists(dir + "/out/a.txt"));
    // A second run into the same folder fails at once.
    try {
      io::OutputRun second(dir + "/out");
      ADD_FAILURE() << "second run got the lock";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("another mot3d run is writing into this output folder"), std::string::npos)
          << e.what();
    }
    run.commit();
  }
  EXPECT_TRUE(fs::exists(dir + "/out/a.txt"));
  EXPECT_TRUE(fs::exists(dir + "/out/sub/b.txt"));
  {
    io::OutputRun failed(dir + "/out");
    std::ofstream(failed.path("a.txt")) << "new";
  }  // not committed: nothing replaced, nothing left
  std::ifstream in(dir + "/out/a.txt");
  std::string content;
  in >> content;
  EXPECT_EQ(content, "a");
  for (const auto& e : fs::directory_iterator(dir + "/out"))
    EXPECT_EQ(e.path().filename().string().find(".mot3d-staging"), std::string::npos) << e.path();
}

// The last guard: whatever a reader puts into a ParseError, what() stays a few lines long.
TEST(ParseErrorBound, EveryMessageIsAFewLinesLong) {
  const mot3d::io::ParseError e("f.txt", 3, std::string(1 << 20, 'm'));
  EXPECT_EQ(std::string(e.what()),
            "f.txt:3: " + std::string(mot3d::io::ParseError::kMaxMessage, 'm') + "... (1048576 characters)");
}
