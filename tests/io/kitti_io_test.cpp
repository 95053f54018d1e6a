// KITTI readers/writers: frame conversion round trip and every kind of bad input.
#include "mot3d/angles.hpp"
#include "mot3d/config_fields.hpp"
#include "mot3d/io/config_yaml.hpp"
#include "mot3d/io/errors.hpp"
#include "mot3d/io/kitti.hpp"
#include "mot3d/io/limits.hpp"
#include "mot3d/io/poses.hpp"
#include "mot3d/io/state_export.hpp"
#include "shared_data.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <variant>

using namespace mot3d;
using namespace mot3d::io;

namespace {
std::string expect_parse_error(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const ParseError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ParseError";
  return "";
}
void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }
}  // namespace

TEST(KittiFrames, CameraToGroundAndBack) {
  const CameraBox c{1.5, 1.6, 3.9, -4.55, 1.86, 13.41, -2.1155};
  const Box3D g = camera_to_ground(c);
  EXPECT_DOUBLE_EQ(g.x, 13.41);   // forward
  EXPECT_DOUBLE_EQ(g.y, 4.55);    // left
  EXPECT_DOUBLE_EQ(g.z, -1.86 + 0.75);  // up, box centre
  const CameraBox back = ground_to_camera(g);
  EXPECT_NEAR(back.x, c.x, 1e-12);
  EXPECT_NEAR(back.y, c.y, 1e-12);
  EXPECT_NEAR(back.z, c.z, 1e-12);
  EXPECT_NEAR(back.ry, c.ry, 1e-12);
  // ry = -pi/2 faces camera +z (forward): yaw 0 in the ground frame.
  EXPECT_NEAR(camera_to_ground({1, 1, 1, 0, 0, 10, -kPi / 2}).yaw, 0.0, 1e-12);
  // ry = 0 faces camera +x (right): yaw -pi/2.
  EXPECT_NEAR(camera_to_ground({1, 1, 1, 0, 0, 10, 0}).yaw, -kPi / 2, 1e-12);
}

TEST(KittiFrames, ObservationAngleMatchesALabelLine) {
  // From label_02/0000.txt frame 0: alpha -1.793451 for x -4.552284, z 13.410495, ry -2.115488.
  EXPECT_NEAR(observation_angle({2, 1.82, 4.43, -4.552284, 1.858523, 13.410495, -2.115488}), -1.793451, 0.01);
}

TEST(KittiTracking, ParsesAndRoundTrips) {
  const std::string text =
      "0 -1 DontCare -1 -1 -10.000000 219.31 188.49 245.50 218.56 -1000 -1000 -1000 -10 -1 -1 -1\n"
      "0 0 Van 0 0 -1.793451 296.74 161.75 455.22 292.37 2.0 1.82 4.43 -4.55 1.85 13.41 -2.11\n"
      "1 3 Car 0 1 0.5 1 2 3 4 1.5 1.6 3.9 1 2 30 0.1 0.87\n";
  const auto objs = parse_kitti_tracking(text, "mem");
  ASSERT_EQ(objs.size(), 3u);
  EXPECT_EQ(objs[0].type, "DontCare");
  EXPECT_FALSE(objs[1].score.has_value());
  ASSERT_TRUE(objs[2].score.has_value());
  EXPECT_DOUBLE_EQ(*objs[2].score, 0.87);
  const auto again = parse_kitti_tracking(format_kitti_object(objs[2]) + "\n", "mem2");
  EXPECT_NEAR(again[0].box.z, 30, 1e-9);
  EXPECT_EQ(again[0].track_id, 3);
}

TEST(KittiTracking, BadInputNamesFileAndLine) {
  const std::string ok = "0 1 Car 0 0 0 1 2 3 4 1.5 1.6 3.9 1 2 30 0.1 0.5\n";
  EXPECT_NE(expect_parse_error([&] { parse_kitti_tracking(ok + "0 1 Car 0 0 0 1 2 3\n", "f.txt"); }).find("f.txt:2:"),
            std::string::npos);  // truncated line
  EXPECT_NE(expect_parse_error([&] { parse_kitti_tracking(ok + "1 1 Car 0 0 0 1 2 3 4 nan 1.6 3.9 1 2 30 0.1\n", "f.txt"); })
                .find("f.txt:2: field 'h' is not finite"),
            std::string::npos);
  EXPECT_NE(expect_parse_error([&] { parse_kitti_tracking(ok + "1 1 Car 0 0 0 1 2 3 4 1 1 1 inf 2 30 0.1\n", "f.txt"); })
                .find("f.txt:2:"),
            std::string::npos);
  EXPECT_NE(expect_parse_error([&] { parse_kitti_tracking(ok + "1 1 Car 0 0 0 1 2 3 4 1.5 -1.6 3.9 1 2 30 0.1\n", "f.txt"); })
                .find("negative box size"),
            std::string::npos);
  EXPECT_NE(expect_parse_error([&] { parse_kitti_tracking("3 1 Car 0 0 0 1 2 3 4 1 1 1 1 2 30 0.1\n" + ok, "f.txt"); })
                .find("f.txt:2: frames not sorted"),
            std::string::npos);
  EXPECT_NE(expect_parse_error([&] { read_kitti_tracking("/nonexistent/0000.txt"); }).find("cannot open"),
            std::string::npos);
  EXPECT_TRUE(parse_kitti_tracking("", "empty.txt").empty());  // an empty sequence is valid
}

// `mot3d run` tracks what a detection file would hold (as_written) and writes the file from
// it: the file must then read back as exactly that. A rotation printed as "-3.1416" read back
// beyond -pi, wrapped and printed as "3.1416" (found on the crowded crossing: a pedestrian's
// heading 7e-6 rad apart between `mot3d run` and its stages rerun).
TEST(KittiDetections, AsWrittenIsWhatItsFileReadsBack) {
  for (int k = -200; k <= 200; ++k) {
    KittiDetection d;
    d.frame = 3;
    d.detection.category = Category::Pedestrian;
    d.detection.score = 0.5;
    d.detection.box = {10.0, 2.0, 0.9, 0.7, 0.6, 1.7, kPi / 2 + k * 1e-6};  // ry = -yaw - pi/2 near -pi
    const KittiDetection once = as_written(d), twice = as_written(once);
    EXPECT_EQ(format_kitti_detection(twice), format_kitti_detection(once)) << "k " << k;
    EXPECT_EQ(twice.detection.box.yaw, once.detection.box.yaw) << "k " << k;
  }
}

TEST(KittiDetections, ParsesIntoTheGroundFrame) {
  const auto d = parse_kitti_detections("0,2,298.3,165.2,458.2,293.4,8.2981,1.9605,1.8137,4.7549,-4.5720,1.8435,13.5308,-2.1125,-1.7867\n", "d");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].detection.category, Category::Car);
  EXPECT_DOUBLE_EQ(d[0].detection.box.x, 13.5308);
  EXPECT_DOUBLE_EQ(d[0].detection.box.y, 4.5720);
  EXPECT_DOUBLE_EQ(d[0].detection.box.l, 4.7549);
  ASSERT_TRUE(d[0].detection.image_box.has_value());
  EXPECT_NE(expect_parse_error([] { parse_kitti_detections("0,7,1,2,3,4,1,1,1,1,1,1,1,1,1\n", "d.txt"); }).find("unknown type_id"),
            std::string::npos);
  EXPECT_NE(expect_parse_error([] { parse_kitti_detections("0,2,1,2,3,4,1,1,1,1,1,1\n", "d.txt"); }).find("d.txt:1: expected 15"),
            std::string::npos);
  EXPECT_NE(expect_parse_error([] { parse_kitti_detections("2,2,1,2,3,4,1,1,1,1,1,1,1,1,1\n1,2,1,2,3,4,1,1,1,1,1,1,1,1,1\n", "d.txt"); })
                .find("d.txt:2: frames not sorted"),
            std::string::npos);
  EXPECT_NE(expect_parse_error([] { parse_kitti_detections("0,2,1,2,3,4,1,1,-1,1,1,1,1,1,1\n", "d.txt"); }).find("negative"),
            std::string::npos);
}

TEST(KittiDetections, RealFilesParse) {
  MOT3D_REQUIRE_SHARED("data/kitti/detection/pointrcnn_Car/0000.txt");
  const auto d = read_kitti_detections(mot3d::test::shared_path("data/kitti/detection/pointrcnn_Car/0000.txt"));
  EXPECT_GT(d.size(), 100u);
  const auto c = read_kitti_calib(mot3d::test::shared_path("data/kitti/calib/0000.txt"));
  EXPECT_NEAR(c.P2(0, 0), 721.5377, 1e-3);
  // The detector's 2D box and the 3D box projected with P2 roughly agree.
  const auto proj = project_to_image(ground_to_camera(d[0].detection.box), c);
  ASSERT_TRUE(proj.has_value());
  EXPECT_NEAR(proj->x1, d[0].detection.image_box->x1, 40);
  EXPECT_NEAR(proj->y2, d[0].detection.image_box->y2, 40);
}

TEST(KittiImageBox, SeedProjectionNearTheCameraPlaneStaysReadable) {
  // A coasting box whose corners straddle the camera plane (z = 0.001 m .. 4 m) projects to
  // millions of pixels; what is written must be what the reader accepts.
  KittiCalib c;
  c.P2 << 721.5377, 0, 609.5593, 44.85728, 0, 721.5377, 172.854, 0.2163791, 0, 0, 1, 0.002745884;
  CameraBox b;
  b.h = 1.5; b.w = 1.6; b.l = 4.0; b.x = 3.0; b.y = 1.6; b.z = 2.0 - 0.002745884 + 0.001; b.ry = 1.5707963;
  const auto ib = seed_code_image_box(b, c);
  ASSERT_TRUE(ib.has_value());
  EXPECT_LE(std::abs(ib->x2), limits::kMaxPixel);
  EXPECT_DOUBLE_EQ(ib->x2, limits::kMaxPixel);  // clamped, not dropped: the box is still seen as huge
  KittiObject o;
  o.frame = 3; o.track_id = 1; o.type = "Car"; o.box = b; o.image_box = *ib; o.score = 0.5;
  const auto back = parse_kitti_tracking(format_kitti_object(o) + "\n", "r.txt");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_DOUBLE_EQ(back[0].image_box.x2, limits::kMaxPixel);
  // An ordinary box in front of the camera is not changed by the bound.
  b.z = 20.0;
  const auto far = seed_code_image_box(b, c);
  ASSERT_TRUE(far.has_value());
  EXPECT_GT(far->x1, 0.0);
  EXPECT_LT(far->x2, 1242.0);
}

TEST(AtomicWrite, NoPartialFileOnFailure) {
  const std::string dir = mot3d::test::temp_dir("atomic");
  const std::string path = dir + "/out.txt";
  {
    AtomicFile f(path);
    f.stream() << "partial";
    // destroyed without commit
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  write_file_atomic(path, "whole\n");
  std::ifstream in(path);
  std::string s;
  std::getline(in, s);
  EXPECT_EQ(s, "whole");
}

TEST(ConfigYaml, LoadsOverridesAndRejectsUnknownKeys) {
  TrackerConfig c = apply_tracker_config_yaml(kitti_preset(),
                                              "solver: hungarian\nclasses:\n  all:\n    beta: 2.0\n  Car:\n    tau_c: 0.5\n", "c.yaml");
  EXPECT_EQ(c.solver, LapSolverKind::Hungarian);
  EXPECT_DOUBLE_EQ(c.of(Category::Pedestrian).beta, 2.0);
  EXPECT_DOUBLE_EQ(c.of(Category::Car).tau_c, 0.5);
  apply_override(c, "classes.Car.process.accel=4.5");
  EXPECT_DOUBLE_EQ(c.of(Category::Car).process.accel, 4.5);
  EXPECT_NE(expect_parse_error([] { apply_tracker_config_yaml(kitti_preset(), "solver: greedy\nclasses:\n  Car:\n    betta: 1\n", "c.yaml"); })
                .find("c.yaml:4: unknown key 'classes.Car.betta' (known: beta, "),
            std::string::npos);
  EXPECT_NE(expect_parse_error([] { apply_tracker_config_yaml(kitti_preset(), "classes:\n  Bus:\n    beta: 1\n", "c.yaml"); })
                .find("c.yaml:2: unknown key 'classes.Bus' (known: Car, Cyclist, Pedestrian, all)"),
            std::string::npos);
  EXPECT_NE(expect_parse_error([] { apply_tracker_config_yaml(kitti_preset(), "solver: munkres\n", "c.yaml"); })
                .find("c.yaml:1: key 'solver': 'munkres' is not one of greedy, hungarian"),
            std::string::npos);
  EXPECT_NE(expect_parse_error([] { apply_tracker_config_yaml(kitti_preset(), "\nclasses:\n  all:\n    beta: .inf\n", "c.yaml"); })
                .find("c.yaml:4: key 'classes.all.beta': expected a number, not '.inf'"),
            std::string::npos);
  EXPECT_NE(expect_parse_error([] { apply_tracker_config_yaml(kitti_preset(), "ablation:\n  force_cv: maybe\n", "c.yaml"); })
                .find("c.yaml:2: key 'ablation.force_cv': expected true or false"),
            std::string::npos);
  EXPECT_NE(expect_parse_error([] { apply_tracker_config_yaml(kitti_preset(), "classes:\n  Car:\n    tau_c: 1.5\n", "c.yaml"); })
                .find("tau_c must be in (0, 1)"),
            std::string::npos);
  EXPECT_NE(expect_parse_error([] { apply_tracker_config_yaml(kitti_preset(), "solver: [\n", "bad.yaml"); }).find("bad.yaml:2: YAML syntax error"),
            std::string::npos);
  const TrackerConfig n = apply_tracker_config_yaml(kitti_preset(), "preset: nuscenes\n", "n.yaml");
  EXPECT_DOUBLE_EQ(n.of(Category::Car).beta, 1.35);
  EXPECT_DOUBLE_EQ(n.of(Category::Car).gate_log_affinity, -4.5);
  EXPECT_EQ(n.of(Category::Car).size_window, 5);
}

TEST(ConfigYaml, DumpRoundTrips) {
  TrackerConfig c = nuscenes_preset();
  c.of(Category::Cyclist).process.yaw = 0.77;
  c.of(Category::Cyclist).giou_weight = 0.3;
  c.of(Category::Pedestrian).position_affinity = PositionAffinity::Giou;
  c.of(Category::Pedestrian).position_giou_scale = 9.5;
  c.of(Category::Pedestrian).position_giou_min = 0.25;
  c.ablation.force_cv = true;
  c.output.box = ReportedBox::Detection;
  const TrackerConfig back = apply_tracker_config_yaml(kitti_preset(), tracker_config_to_yaml(c), "dump");
  EXPECT_EQ(back.output.box, ReportedBox::Detection);
  EXPECT_EQ(tracker_config_to_yaml(back), tracker_config_to_yaml(c));
  EXPECT_EQ(back.of(Category::Pedestrian).position_affinity, PositionAffinity::Giou);
  EXPECT_DOUBLE_EQ(back.of(Category::Pedestrian).position_giou_scale, 9.5);
  EXPECT_DOUBLE_EQ(back.of(Category::Pedestrian).position_giou_min, 0.25);
}

TEST(ConfigYaml, ShippedExamplesLoad) {
  for (const char* f : {"kitti.yaml", "ground.yaml", "seed.yaml", "nuscenes.yaml", "lidar.yaml", "kitti_train_tuned.yaml"})
    EXPECT_NO_THROW(load_tracker_config(std::string(MOT3D_SOURCE_DIR) + "/examples/config/" + f)) << f;
  EXPECT_EQ(tracker_config_to_yaml(load_tracker_config(std::string(MOT3D_SOURCE_DIR) + "/examples/config/kitti.yaml")),
            tracker_config_to_yaml(kitti_preset()));
  EXPECT_EQ(tracker_config_to_yaml(load_tracker_config(std::string(MOT3D_SOURCE_DIR) + "/examples/config/ground.yaml")),
            tracker_config_to_yaml(ground_preset()));
  EXPECT_EQ(tracker_config_to_yaml(load_tracker_config(std::string(MOT3D_SOURCE_DIR) + "/examples/config/seed.yaml")),
            tracker_config_to_yaml(seed_preset()));
  EXPECT_EQ(tracker_config_to_yaml(load_tracker_config(std::string(MOT3D_SOURCE_DIR) + "/examples/config/nuscenes.yaml")),
            tracker_config_to_yaml(nuscenes_preset()));
  EXPECT_EQ(tracker_config_to_yaml(load_tracker_config(std::string(MOT3D_SOURCE_DIR) + "/examples/config/lidar.yaml")),
            tracker_config_to_yaml(lidar_preset()));
  // lidar is ground with every class reporting detection score x confidence, the class
  // handover on and Car's confidence over its last 10 associations, nothing else.
  TrackerConfig ground_with_product = ground_preset();
  for (auto& c : ground_with_product.classes) c.score = ReportScore::Product;
  ground_with_product.class_handover_m = 1.0;
  ground_with_product.of(Category::Car).confidence_window = 10;
  EXPECT_EQ(tracker_config_to_yaml(lidar_preset()), tracker_config_to_yaml(ground_with_product));
  EXPECT_NE(tracker_config_to_yaml(lidar_preset()), tracker_config_to_yaml(ground_preset()));
}

TEST(ConfigYaml, SeedFieldsRoundTripAndBadValues) {
  TrackerConfig c = seed_preset();
  c.of(Category::Car).step.process[2] = 0.125;
  c.of(Category::Pedestrian).size_form = SizeAffinityForm::Product;
  c.output.image_box = ImageBoxSource::Detection;
  const TrackerConfig back = apply_tracker_config_yaml(kitti_preset(), tracker_config_to_yaml(c), "dump");
  EXPECT_EQ(back.of(Category::Car).step.process[2], 0.125);
  EXPECT_EQ(back.of(Category::Car).motion, MotionModelKind::SeedCtrv);
  EXPECT_EQ(tracker_config_to_yaml(back), tracker_config_to_yaml(c));
  EXPECT_NE(expect_parse_error([] {
              apply_tracker_config_yaml(seed_preset(), "classes:\n  Car:\n    step: {process: [1, 2]}\n", "x.yaml");
            }).find("x.yaml:3: key 'classes.Car.step.process': expected a list of 4 numbers"),
            std::string::npos);
  EXPECT_NE(expect_parse_error([] {
              apply_tracker_config_yaml(seed_preset(), "classes:\n  Car:\n    step: {measurement: [0, 1, 1, 1]}\n", "x.yaml");
            }).find("x.yaml:3: key 'classes.Car.step.measurement': invalid configuration: Car.step.measurement must be in (0, 1e6]"),
            std::string::npos);
}

TEST(ConfigYaml, RulesCheckedAfterReadingNameTheLineOfTheField) {
  // validate() runs on the whole configuration; its FieldError is mapped back to the line.
  EXPECT_EQ(expect_parse_error([] { apply_tracker_config_yaml(kitti_preset(), "solver: greedy\nclasses:\n  Car:\n    beta: -3\n", "x.yaml"); }),
            "x.yaml:4: key 'classes.Car.beta': invalid configuration: Car.beta must be in [0, 1e6]");
  // Set for every class under `all`: the line of the `all` entry.
  EXPECT_EQ(expect_parse_error([] { apply_tracker_config_yaml(kitti_preset(), "classes:\n  all:\n    tau_c: 1.5\n", "x.yaml"); }),
            "x.yaml:3: key 'classes.all.tau_c': invalid configuration: Car.tau_c must be in (0, 1)");
  EXPECT_EQ(expect_parse_error([] {
              apply_tracker_config_yaml(kitti_preset(), "classes:\n  Pedestrian:\n    measurement: {xy: 0.3, velocity: -1}\n", "x.yaml");
            }),
            "x.yaml:3: key 'classes.Pedestrian.measurement.velocity': invalid configuration: Pedestrian.measurement.velocity must be in [0, 1e6] m/s");
  EXPECT_EQ(expect_parse_error([] { apply_tracker_config_yaml(kitti_preset(), "classes:\n  Car:\n    giou_weight: 11\n", "x.yaml"); }),
            "x.yaml:3: key 'classes.Car.giou_weight': invalid configuration: Car.giou_weight must be in [0, 10]");
  EXPECT_EQ(expect_parse_error([] {
              apply_tracker_config_yaml(ground_preset(), "classes:\n  Car:\n    footprint_gate_speed: 101\n", "x.yaml");
            }),
            "x.yaml:3: key 'classes.Car.footprint_gate_speed': invalid configuration: Car.footprint_gate_speed must be in [0, 100] m/s");
  const TrackerConfig fg =
      apply_tracker_config_yaml(ground_preset(), "classes:\n  Pedestrian:\n    footprint_gate_speed: 0\n", "x.yaml");
  EXPECT_DOUBLE_EQ(fg.of(Category::Pedestrian).footprint_gate_speed, 0.0);
  EXPECT_DOUBLE_EQ(fg.of(Category::Car).footprint_gate_speed, 3.0);
  const TrackerConfig g = apply_tracker_config_yaml(kitti_preset(), "classes:\n  Cyclist:\n    giou_weight: 0.5\n", "x.yaml");
  EXPECT_DOUBLE_EQ(g.of(Category::Cyclist).giou_weight, 0.5);
  EXPECT_DOUBLE_EQ(g.of(Category::Car).giou_weight, 0.0);
  // The GIoU position term: a name, a bounded scale, a scale the gate can use.
  const TrackerConfig p = apply_tracker_config_yaml(
      kitti_preset(), "classes:\n  all:\n    position_affinity: giou\n    position_giou_scale: 13\n", "x.yaml");
  EXPECT_EQ(p.of(Category::Pedestrian).position_affinity, PositionAffinity::Giou);
  EXPECT_DOUBLE_EQ(p.of(Category::Car).position_giou_scale, 13.0);
  EXPECT_EQ(kitti_preset().of(Category::Car).position_affinity, PositionAffinity::Mahalanobis);
  EXPECT_EQ(seed_preset().output.box, ReportedBox::Filter);
  EXPECT_EQ(kitti_preset().output.box, ReportedBox::Detection);
  EXPECT_NE(expect_parse_error([] { apply_tracker_config_yaml(kitti_preset(), "output:\n  box: lidar\n", "x.yaml"); })
                .find("x.yaml:2: key 'output.box'"),
            std::string::npos);
  EXPECT_NE(expect_parse_error([] { apply_tracker_config_yaml(kitti_preset(), "classes:\n  Car:\n    position_affinity: iou\n", "x.yaml"); })
                .find("x.yaml:3: key 'classes.Car.position_affinity'"),
            std::string::npos);
  EXPECT_EQ(expect_parse_error([] { apply_tracker_config_yaml(kitti_preset(), "classes:\n  Car:\n    position_giou_scale: 0\n", "x.yaml"); }),
            "x.yaml:3: key 'classes.Car.position_giou_scale': invalid configuration: Car.position_giou_scale must be in (0, 100]");
  EXPECT_EQ(expect_parse_error([] {
              apply_tracker_config_yaml(kitti_preset(), "classes:\n  Cyclist:\n    position_affinity: giou\n    position_giou_min: 1\n", "x.yaml");
            }),
            "x.yaml:4: key 'classes.Cyclist.position_giou_min': invalid configuration: Cyclist.position_giou_min must be in [-1, 1)");
}

// A value within `b` (as text), other than `now`.
std::string other_number(const FieldBounds& b, double now) {
  const double lo = std::isinf(b.lo) ? b.hi - 2 : b.lo, hi = std::isinf(b.hi) ? lo + 2 : b.hi;
  for (double v : {(lo + hi) / 2, (3 * lo + hi) / 4, std::floor((lo + hi) / 2) + 1})
    if (v != now && b.contains(v)) return std::to_string(v);
  ADD_FAILURE() << "no other value in " << b.text();
  return "0";
}

TEST(ConfigYaml, EveryKeyOfTheFieldTableTakesEffectFromSet) {
  // Set with --set (which goes through the file reader), each key changes its member and
  // only its member, and the dump writes it back.
  const std::size_t cyclist = TrackerConfig::index_of(Category::Cyclist);
  for (const ConfigField& f : config_fields()) {
    SCOPED_TRACE(std::string(f.key));
    const TrackerConfig before = ground_preset();
    TrackerConfig c = before, probe = before;
    const std::size_t i = f.scope == FieldScope::Global ? 0 : cyclist;
    const FieldRef now = f.at(probe, i);
    std::string value;
    if (const auto* d = std::get_if<double*>(&now)) value = other_number(f.bounds, **d);
    if (const auto* n = std::get_if<int*>(&now)) value = std::to_string(static_cast<int>(std::stod(other_number(f.bounds, **n))));
    if (const auto* b = std::get_if<bool*>(&now)) value = **b ? "false" : "true";
    if (const auto* a = std::get_if<std::array<double, 4>*>(&now)) {
      const std::string x = other_number(f.bounds, (**a)[0]);
      value = "[" + x + ", " + x + ", " + x + ", " + x + "]";
    }
    if (const auto* ch = std::get_if<ChoiceRef>(&now)) {
      const std::string names = ch->names(), current = ch->get(ch->value);
      for (std::size_t start = 0; start <= names.size();) {
        const std::size_t end = std::min(names.find(", ", start), names.size());
        if (names.substr(start, end - start) != current) value = names.substr(start, end - start);
        start = end + 2;
      }
    }
    const std::string key = f.scope == FieldScope::PerClass ? field_key(f, i) : std::string(f.key);
    apply_override(c, key + "=" + value);
    EXPECT_NE(tracker_config_to_yaml(c), tracker_config_to_yaml(before)) << key << "=" << value;
    // The same member through the table; the other classes keep theirs for a per-class key.
    TrackerConfig changed_back = c;
    const FieldRef set = f.at(changed_back, i), old = f.at(probe, i);
    if (const auto* d = std::get_if<double*>(&set)) **d = **std::get_if<double*>(&old);
    if (const auto* n = std::get_if<int*>(&set)) **n = **std::get_if<int*>(&old);
    if (const auto* b = std::get_if<bool*>(&set)) **b = **std::get_if<bool*>(&old);
    if (const auto* a = std::get_if<std::array<double, 4>*>(&set)) **a = **std::get_if<std::array<double, 4>*>(&old);
    if (const auto* ch = std::get_if<ChoiceRef>(&set)) {
      const ChoiceRef& o = std::get<ChoiceRef>(old);
      ch->set(ch->value, o.get(o.value));
    }
    if (f.scope != FieldScope::EveryClass)
      EXPECT_EQ(tracker_config_to_yaml(changed_back), tracker_config_to_yaml(before)) << key << "=" << value;
    EXPECT_EQ(tracker_config_to_yaml(apply_tracker_config_yaml(kitti_preset(), tracker_config_to_yaml(c), "dump")),
              tracker_config_to_yaml(c));
  }
  // A key the table does not have, and a value outside its bounds, name the key.
  TrackerConfig c = kitti_preset();
  try {
    apply_override(c, "classes.Car.min_report_confidence=2");
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "--set classes.Car.min_report_confidence=2: key 'classes.Car.min_report_confidence': "
                                     "invalid configuration: Car.min_report_confidence must be in [0, 1]");
  }
  try {
    apply_override(c, "output.boxes=detection");
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("--set output.boxes=detection: unknown key 'output.boxes' (known: box, ", 0), 0u)
        << e.what();
  }
}

TEST(Poses, ReadWriteAndErrors) {
  const std::string dir = mot3d::test::temp_dir("poses");
  std::map<int, StampedPose> p{{0, {0.0, {1, 2, 0, 0.1}}}, {1, {0.1, {2, 2, 0, 0.2}}}};
  write_poses(dir + "/0000.txt", p);
  const auto back = read_poses(dir + "/0000.txt");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_NEAR(back.at(1).pose.yaw, 0.2, 1e-8);
  write(dir + "/bad.txt", "0 0.0 1 2 0 0\n1 0.0 1 2 0 0\n");
  EXPECT_NE(expect_parse_error([&] { read_poses(dir + "/bad.txt"); }).find("bad.txt:2: times must increase"), std::string::npos);
}

TEST(StateExport, RoundTrip) {
  const std::string dir = mot3d::test::temp_dir("states");
  FrameResult r;
  r.frame = 3;
  r.time = 0.3;
  TrackReport t;
  t.id = 9;
  t.category = Category::Cyclist;
  t.box = {1, 2, 3, 4, 5, 6, 0.5};
  t.confidence = 0.7;
  t.motion = MotionModelKind::CV;
  t.state = Eigen::VectorXd::LinSpaced(8, 0, 7);
  t.covariance = Eigen::MatrixXd::Identity(8, 8) * 2;
  t.predicted_cov_xy << 1, 0.5, 0.5, 2;
  r.tracks.push_back(t);
  Detection d;
  d.category = Category::Car;
  d.box = {7, 8, 9, 1, 1, 1, 0};
  StateExportWriter w(dir + "/s.jsonl");
  w.write("0000", r, {d});
  w.commit();
  const auto back = read_state_export(dir + "/s.jsonl");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].result.tracks[0].id, 9);
  EXPECT_EQ(back[0].result.tracks[0].category, Category::Cyclist);
  EXPECT_DOUBLE_EQ(back[0].result.tracks[0].covariance(7, 7), 2);
  EXPECT_DOUBLE_EQ(back[0].result.tracks[0].predicted_cov_xy(1, 0), 0.5);
  EXPECT_DOUBLE_EQ(back[0].detections[0].box.z, 9);
  EXPECT_EQ(back[0].result.tracks[0].motion, MotionModelKind::CV);
  EXPECT_DOUBLE_EQ(back[0].result.tracks[0].yaw_rate(), 7);
  write(dir + "/bad.jsonl", "{\"format\":\"mot3d-states\",\"version\":2}\n{\"sequence\":\"0000\"}\n");
  EXPECT_NE(expect_parse_error([&] { read_state_export(dir + "/bad.jsonl"); }).find("bad.jsonl:2:"), std::string::npos);
  write(dir + "/old.jsonl", "{\"format\":\"mot3d-states\",\"version\":1}\n");
  EXPECT_NE(expect_parse_error([&] { read_state_export(dir + "/old.jsonl"); })
                .find("old.jsonl:1: mot3d-states version 1 is not supported: this build reads version 2"),
            std::string::npos);
}

TEST(KittiDetections, WriteReadRoundTripAndNoTruncation) {
  const std::string dir = mot3d::test::temp_dir("dets_rt");
  KittiDetection a;
  a.frame = 7;
  a.detection.category = Category::Cyclist;
  a.detection.score = 0.8125;
  a.detection.box = {12.5, -3.25, 0.75, 1.75, 0.5, 1.5, 0.25};
  a.detection.image_box = Box2D{10, 20, 110, 220};
  KittiDetection b = a;
  b.frame = 9;
  b.detection.category = Category::Pedestrian;
  write_kitti_detections(dir + "/d.txt", {a, b});
  const auto back = read_kitti_detections(dir + "/d.txt");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].frame, 7);
  EXPECT_EQ(back[0].detection.category, Category::Cyclist);
  EXPECT_EQ(back[1].detection.category, Category::Pedestrian);
  EXPECT_NEAR(back[0].detection.box.x, 12.5, 1e-4);
  EXPECT_NEAR(back[0].detection.box.yaw, 0.25, 1e-4);
  EXPECT_NEAR(back[0].detection.score, 0.8125, 1e-9);
  EXPECT_NEAR(back[0].detection.image_box->y2, 220, 1e-9);
  // A value of any magnitude is written whole, never cut off: 15 fields, the last intact.
  KittiDetection huge = a;
  huge.detection.box.x = 1e300;
  const std::string line = format_kitti_detection(huge);
  EXPECT_EQ(std::count(line.begin(), line.end(), ','), 14);
  EXPECT_GT(line.size(), 300u);
  std::size_t longest = 0;  // the longest field: the 300-digit coordinate, whole
  for (std::size_t a = 0, b; a <= line.size(); a = b + 1) {
    b = line.find(',', a);
    if (b == std::string::npos) b = line.size();
    longest = std::max(longest, b - a);
  }
  EXPECT_GT(longest, 300u) << line;
}

TEST(KittiCalib, WriteReadRoundTripIsExact) {
  const std::string dir = mot3d::test::temp_dir("calib_rt");
  KittiCalib c;
  c.P2 << 721.5377, 0, 609.5593, 44.85728, 0, 721.5377, 172.854, 0.2163791, 0, 0, 1, 0.002745884;
  c.R_rect << 0.9999239, 0.00983776, -0.007445048, -0.009869795, 0.9999421, -0.004278459, 0.007402527,
      0.004351614, 0.9999631;
  c.Tr_velo_cam << 0, -1, 0, 0.1, 0, 0, -1, -0.2, 1, 0, 0, -0.3;
  write_kitti_calib(dir + "/0003.txt", c);
  const KittiCalib back = read_kitti_calib(dir + "/0003.txt");
  EXPECT_LT((back.P2 - c.P2).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((back.R_rect - c.R_rect).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((back.Tr_velo_cam - c.Tr_velo_cam).cwiseAbs().maxCoeff(), 1e-12);
}
