// Scenario YAML: the examples load, units convert, motions match closed forms, and every
// error names the file and line.
#include "mot3d/io/errors.hpp"
#include "mot3d/sim/scenario_yaml.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace mot3d::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string example(const std::string& name) {
  return std::string(MOT3D_SOURCE_DIR) + "/examples/scenarios/" + name;
}

// The ParseError message for `text`, or "" if it parsed.
std::string error_of(const std::string& text) {
  try {
    parse_scenario(text, "s.yaml");
  } catch (const io::ParseError& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, ExamplesLoad) {
  const auto inter = load_scenario(example("intersection.yaml"));
  EXPECT_EQ(inter.name, "intersection");
  EXPECT_EQ(inter.num_frames(), 100);
  EXPECT_EQ(inter.actors.size(), 14u);
  EXPECT_EQ(inter.statics.size(), 8u);
  EXPECT_NEAR(inter.lidar.elevation_min, -24.9 * kPi / 180, 1e-12);
  EXPECT_EQ(inter.lidar.columns(), 1800);
  const auto cross = load_scenario(example("crosswalk.yaml"));
  int peds = 0;
  for (const auto& a : cross.actors) peds += a.type == ActorType::Pedestrian;
  EXPECT_EQ(peds, 20);  // 6 + 5 + 5 + 2 + 1 + 1 (repeat: expands copies)
  const auto occ = load_scenario(example("occlusion.yaml"));
  EXPECT_EQ(occ.actors[1].type, ActorType::Truck);
  EXPECT_EQ(occ.actors[1].shape, Shape::Truck);
}

TEST(Scenario, EmbeddedDefaultMatchesExample) {
  std::ifstream in(example("intersection.yaml"));
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(default_scenario_text(), ss.str())
      << "run src/sim/embed_default_scenario.sh after editing examples/scenarios/intersection.yaml";
  EXPECT_EQ(default_scenario().name, "intersection");
}

TEST(Scenario, RepeatShiftsCopiesInSpaceAndTime) {
  const auto s = parse_scenario(
      "actors:\n"
      "  - {name: p, type: Pedestrian, start: {x_m: 1, y_m: 2}, repeat: {count: 3, offset_m: [0.5, -1], delay_s: 2}}\n",
      "r.yaml");
  ASSERT_EQ(s.actors.size(), 3u);
  EXPECT_EQ(s.actors[2].name, "p_2");
  EXPECT_DOUBLE_EQ(s.actors[2].motion.start.x, 2.0);
  EXPECT_DOUBLE_EQ(s.actors[2].motion.start.y, 0.0);
  EXPECT_DOUBLE_EQ(s.actors[2].motion.spawn_time, 4.0);
}

TEST(Scenario, StaticRepeatAndShapes) {
  const auto s = parse_scenario(
      "static:\n"
      "  - {name: tree, shape: tree, x_m: 5, y_m: 4, size_m: [4, 4, 8], repeat: {count: 4, offset_m: [10, 0.5]}}\n"
      "  - {name: shelter, shape: shelter, x_m: 1, size_m: [4, 1.5, 2.5]}\n",
      "s.yaml");
  ASSERT_EQ(s.statics.size(), 5u);
  EXPECT_EQ(s.statics[3].name, "tree_3");
  EXPECT_DOUBLE_EQ(s.statics[3].pose.x, 35);
  EXPECT_DOUBLE_EQ(s.statics[3].pose.y, 5.5);
  EXPECT_EQ(s.statics[0].shape, Shape::Tree);
  EXPECT_EQ(s.statics[4].shape, Shape::Shelter);
}

TEST(Scenario, ScenesOfEveryExampleLoad) {
  // Every example loads and the scenery ones use the new shapes.
  int trees = 0, signs = 0, shelters = 0, vans = 0, files = 0;
  for (const char* f : {"suburban_street.yaml", "downtown_corner.yaml", "parking_lot.yaml", "highway.yaml",
                        "crowded_crossing.yaml", "tree_lined_road.yaml"}) {
    const auto s = load_scenario(example(f));
    ++files;
    for (const auto& o : s.statics) trees += o.shape == Shape::Tree, signs += o.shape == Shape::Sign, shelters += o.shape == Shape::Shelter;
    for (const auto& a : s.actors) vans += a.shape == Shape::Van;
  }
  EXPECT_EQ(files, 6);
  EXPECT_GT(trees, 0);
  EXPECT_GT(signs, 0);
  EXPECT_GT(shelters, 0);
  EXPECT_GT(vans, 0);
}

TEST(Motion, QuarterCircleMatchesClosedForm) {
  Motion m;
  m.speed = 10;
  m.segments.push_back({1.0, std::nullopt, std::nullopt, 0, kPi / 2});  // 90 deg in 1 s
  const auto s = motion_state(m, 1.0);
  ASSERT_TRUE(s);
  const double R = 10 / (kPi / 2);  // turn radius v / omega
  EXPECT_NEAR(s->pose.x, R, 1e-9);
  EXPECT_NEAR(s->pose.y, R, 1e-9);
  EXPECT_NEAR(s->pose.yaw, kPi / 2, 1e-12);
  // After the last segment: straight on at the same speed.
  const auto later = motion_state(m, 2.0);
  EXPECT_NEAR(later->pose.x, R, 1e-9);
  EXPECT_NEAR(later->pose.y, R + 10, 1e-9);
}

TEST(Motion, AccelerationStopsAndSpawn) {
  Motion m;
  m.segments.push_back({3.0, 0.0, std::nullopt, 2.0, 0});  // from rest at 2 m/s^2
  m.segments.push_back({1.0, 0.0, kPi, 0, 0});             // stop, turn around in place
  EXPECT_NEAR(motion_state(m, 3.0)->pose.x, 0.5 * 2 * 9, 1e-6);
  EXPECT_NEAR(motion_state(m, 3.0)->speed, 6, 1e-9);
  EXPECT_NEAR(motion_state(m, 3.5)->pose.x, 9, 1e-6);
  EXPECT_NEAR(motion_state(m, 3.5)->pose.yaw, kPi, 1e-12);
  Motion braking;
  braking.speed = 2;
  braking.segments.push_back({5.0, std::nullopt, std::nullopt, -1.0, 0});  // stops after 2 s
  EXPECT_NEAR(motion_state(braking, 5.0)->pose.x, 2.0, 1e-6);
  m.spawn_time = 1;
  m.despawn_time = 2;
  EXPECT_FALSE(motion_state(m, 0.5));
  EXPECT_TRUE(motion_state(m, 1.5));
  EXPECT_FALSE(motion_state(m, 2.5));
}

TEST(ScenarioErrors, NameFileAndLine) {
  EXPECT_EQ(error_of("name: x\nduration_s: 5\nbogus_key: 1\n").rfind("s.yaml:3: unknown key 'bogus_key' (known: ", 0), 0u)
      << error_of("name: x\nduration_s: 5\nbogus_key: 1\n");
  EXPECT_EQ(error_of("duration_s: abc\n").rfind("s.yaml:1: key 'duration_s': expected a number, not 'abc'", 0), 0u);
  EXPECT_EQ(error_of("duration_s: .nan\n").rfind("s.yaml:1:", 0), 0u);
  EXPECT_EQ(error_of("\n\nframe_rate_hz: -10\n").rfind("s.yaml:3: key 'frame_rate_hz': value -10 out of range (0, 1000]", 0), 0u);
  const std::string neg_size = "actors:\n  - name: a\n    type: Car\n    size_m: [4, -1, 1.5]\n";
  EXPECT_EQ(error_of(neg_size).rfind("s.yaml:4: key 'actors[0].size_m': value -1 out of range (0, inf]", 0), 0u) << error_of(neg_size);
  const std::string bad_type = "actors:\n  - {name: a, type: Bus}\n";
  EXPECT_EQ(error_of(bad_type).rfind("s.yaml:2: key 'actors[0].type': 'Bus' is not one of Car, Truck, Pedestrian, Cyclist", 0), 0u) << error_of(bad_type);
  const std::string no_dur = "ego:\n  segments:\n    - {speed_mps: 3}\n";
  EXPECT_EQ(error_of(no_dur).rfind("s.yaml:3: key 'ego.segments[0]': missing key 'duration_s'", 0), 0u) << error_of(no_dur);
  const std::string typo = "lidar:\n  beams: 64\n  azimuth_step: 0.2\n";
  EXPECT_EQ(error_of(typo).rfind("s.yaml:3: unknown key 'lidar.azimuth_step' (known: ", 0), 0u) << error_of(typo);
  const std::string frac = "lidar: {beams: 6.5}\n";
  EXPECT_EQ(error_of(frac).rfind("s.yaml:1: key 'lidar.beams': expected an integer", 0), 0u) << error_of(frac);
  const std::string list = "static:\n  - {size_m: [1, 2]}\n";
  EXPECT_EQ(error_of(list).rfind("s.yaml:2: key 'static[0].size_m': expected a list of 3 numbers", 0), 0u) << error_of(list);
  const std::string big_tree = "static:\n  - name: t\n    shape: tree\n    size_m: [4, 4, 60]\n";
  EXPECT_EQ(error_of(big_tree).rfind("s.yaml:4: key 'static[0].size_m': [4, 4, 60] m is too large for a tree (at most [20, 20, 40] m)", 0), 0u)
      << error_of(big_tree);
  const std::string wide_car = "actors:\n  - {name: c, type: Car, size_m: [4, 5, 1.5]}\n";
  EXPECT_EQ(error_of(wide_car).rfind("s.yaml:2: key 'actors[0].size_m': [4, 5, 1.5] m is too large for a car", 0), 0u)
      << error_of(wide_car);
  const std::string rep = "static:\n  - size_m: [1, 1, 1]\n    repeat: {count: 0}\n";
  EXPECT_EQ(error_of(rep).rfind("s.yaml:3: key 'static[0].repeat.count'", 0), 0u) << error_of(rep);
  const std::string delay = "static:\n  - size_m: [1, 1, 1]\n    repeat: {count: 2, delay_s: 1}\n";
  EXPECT_EQ(error_of(delay).rfind("s.yaml:3: unknown key 'static[0].repeat.delay_s'", 0), 0u) << error_of(delay);
  // Rules checked after reading (sim::validate) point at the line of the field too.
  const std::string frames = "name: x\nduration_s: 1000\nframe_rate_hz: 1000\n";
  EXPECT_EQ(error_of(frames).rfind("s.yaml:2: key 'duration_s': too many frames (duration x frame rate > 100000)", 0), 0u)
      << error_of(frames);
  const std::string range = "lidar: {min_range_m: 50, max_range_m: 10}\n";
  EXPECT_EQ(error_of(range).rfind("s.yaml:1: key 'lidar.max_range_m': must be > min_range_m", 0), 0u) << error_of(range);
}

TEST(ScenarioErrors, ActorsMayNotOverlap) {
  // Two people walking along the kerb into a parked car: the first to touch it is named, at
  // the line of the list item it was repeated from, with the time and place.
  const std::string walkers =
      "name: t\nduration_s: 5\nactors:\n  - {name: parked, type: Car, start: {x_m: 10, y_m: -4, yaw_deg: 0}}\n"
      "  - {name: walkers, type: Pedestrian, start: {x_m: 3, y_m: -4, yaw_deg: 0}, speed_mps: 1.5,\n"
      "     repeat: {count: 2, offset_m: [0, 1.0]}}\n";
  EXPECT_EQ(error_of(walkers), "s.yaml:5: key 'actors[1]': actors 'parked' and 'walkers_0' overlap by 0.06 m^2 at t = 3.10 s "
                               "(around x 8.8 m, y -4.0 m)");
  // Side by side touching, nose to tail 0.1 m apart and one gone before the other comes: fine.
  EXPECT_EQ(error_of("actors:\n  - {name: a, type: Car, start: {x_m: 10, y_m: 0}}\n"
                     "  - {name: b, type: Car, start: {x_m: 10, y_m: 1.8}}\n"
                     "  - {name: c, type: Car, start: {x_m: 14.3, y_m: 0}}\n"
                     "  - {name: d, type: Car, start: {x_m: 10, y_m: 0}, spawn_s: 2, despawn_s: 3}\n"),
            "s.yaml:5: key 'actors[3]': actors 'a' and 'd' overlap by 7.56 m^2 at t = 2.00 s (around x 10.0 m, y 0.0 m)");  // 4.2 x 1.8 m
  EXPECT_EQ(error_of("actors:\n  - {name: a, type: Car, start: {x_m: 10, y_m: 0}, despawn_s: 1.9}\n"
                     "  - {name: b, type: Car, start: {x_m: 14.3, y_m: 0}}\n"
                     "  - {name: d, type: Car, start: {x_m: 10, y_m: 0}, spawn_s: 2}\n"),
            "");
}

TEST(ScenarioErrors, NestedMappingsRejectUnknownKeysToo) {
  // Unknown keys are found after the mapping is read (no destructor throws): deep ones too,
  // and a bad value is reported before an unknown key that follows it.
  const std::string deep = "actors:\n  - type: Car\n    repeat: {count: 2, cuont: 3}\n";
  EXPECT_EQ(error_of(deep).rfind("s.yaml:3: unknown key 'actors[0].repeat.cuont' (known: ", 0), 0u) << error_of(deep);
  const std::string both = "lidar:\n  beams: many\n  bogus: 1\n";
  EXPECT_EQ(error_of(both).rfind("s.yaml:2: key 'lidar.beams': expected a number, not 'many'", 0), 0u) << error_of(both);
}

TEST(ScenarioErrors, MalformedYamlEmptyAndMissingFile) {
  const std::string broken = "name: x\nactors: [ {name: a, type: Car\nduration_s: 3\n";
  const std::string e = error_of(broken);
  EXPECT_EQ(e.rfind("s.yaml:", 0), 0u) << e;
  EXPECT_NE(e.find(':', 7), std::string::npos);
  EXPECT_NE(e.substr(7, 1), "0") << "a YAML syntax error should carry its line: " << e;
  EXPECT_EQ(error_of("").rfind("s.yaml:0: empty scenario", 0), 0u);
  EXPECT_EQ(error_of("- just\n- a list\n").rfind("s.yaml:1: expected a mapping (key: value)", 0), 0u);
  try {
    load_scenario("/nonexistent/dir/none.yaml");
    FAIL() << "no error for a missing file";
  } catch (const io::ParseError& err) {
    EXPECT_EQ(std::string(err.what()).rfind("/nonexistent/dir/none.yaml:0: cannot open", 0), 0u);
  }
}

}  // namespace
}  // namespace mot3d::sim
