// Scenario tests of the whole tracker on small synthetic sequences built here.
#include "mot3d/angles.hpp"
#include "mot3d/footprint.hpp"
#include "mot3d/trace.hpp"
#include "mot3d/tracker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <set>

using namespace mot3d;

namespace {

constexpr double kDt = 0.1;  // seconds, 10 Hz

struct Truth {
  double x, y, yaw;
};

Detection car_at(const Truth& t, std::mt19937& rng, double sigma = 0.05) {
  std::normal_distribution<double> n(0.0, sigma);
  Detection d;
  d.category = Category::Car;
  d.box = {t.x + n(rng), t.y + n(rng), 0.8, 4.2 + n(rng), 1.8, 1.6, wrap_angle(t.yaw + 0.2 * n(rng))};
  d.score = 5.0;
  return d;
}

// For each truth object, the set of reported IDs of the tracks nearest to it (< 1.5 m).
std::map<int, std::set<std::int64_t>> ids_per_object(
    const std::vector<std::vector<Truth>>& truth, Tracker& tracker,
    const std::function<bool(int frame, int object)>& visible, std::mt19937& rng) {
  std::map<int, std::set<std::int64_t>> ids;
  for (std::size_t f = 0; f < truth.size(); ++f) {
    std::vector<Detection> dets;
    for (std::size_t o = 0; o < truth[f].size(); ++o)
      if (visible(static_cast<int>(f), static_cast<int>(o))) dets.push_back(car_at(truth[f][o], rng));
    const FrameResult r = tracker.step(static_cast<std::int64_t>(f), f * kDt, dets);
    for (const auto& t : r.tracks) {
      if (!t.reported) continue;
      for (std::size_t o = 0; o < truth[f].size(); ++o)
        if (std::hypot(t.box.x - truth[f][o].x, t.box.y - truth[f][o].y) < 1.5) ids[static_cast<int>(o)].insert(t.id);
    }
  }
  return ids;
}

}  // namespace

TEST(TrackerScenario, TwoCrossingCarsKeepTheirIds) {
  // Car 0 drives north, car 1 drives east; they pass the origin 0.4 s apart.
  std::vector<std::vector<Truth>> truth;
  for (int f = 0; f < 60; ++f) {
    const double t = f * kDt;
    truth.push_back({{0.0, -20 + 10 * t, kPi / 2}, {-24 + 10 * t, 0.0, 0.0}});
  }
  std::mt19937 rng(1);
  Tracker tracker(ground_preset());
  const auto ids = ids_per_object(truth, tracker, [](int, int) { return true; }, rng);
  ASSERT_EQ(ids.size(), 2u);
  EXPECT_EQ(ids.at(0).size(), 1u);
  EXPECT_EQ(ids.at(1).size(), 1u);
  EXPECT_NE(*ids.at(0).begin(), *ids.at(1).begin());
}

TEST(TrackerScenario, GiouPositionAffinityScoresThePredictedBoxAndKeepsCrossingCarsApart) {
  std::vector<std::vector<Truth>> truth;
  for (int f = 0; f < 60; ++f) {
    const double t = f * kDt;
    truth.push_back({{0.0, -20 + 10 * t, kPi / 2}, {-24 + 10 * t, 0.0, 0.0}});
  }
  TrackerConfig cfg = ground_preset();
  ClassConfig& car = cfg.of(Category::Car);
  car.position_affinity = PositionAffinity::Giou;
  car.position_giou_scale = 2.0;
  std::mt19937 rng(1);
  Tracker tracker(cfg);
  FrameTrace trace;
  std::map<int, std::set<std::int64_t>> ids;
  int local_entries = 0;
  for (int f = 0; f < static_cast<int>(truth.size()); ++f) {
    std::vector<Detection> dets;
    for (const Truth& o : truth[static_cast<std::size_t>(f)]) dets.push_back(car_at(o, rng));
    const FrameResult r = tracker.step(f, f * kDt, dets, std::nullopt, &trace);
    for (const auto& t : r.tracks)
      for (std::size_t o = 0; o < 2; ++o)
        if (t.reported && std::hypot(t.box.x - truth[static_cast<std::size_t>(f)][o].x, t.box.y - truth[static_cast<std::size_t>(f)][o].y) < 1.5)
          ids[static_cast<int>(o)].insert(t.id);
    // Every local entry's position term is s * (GIoU - 1) of that tracklet's predicted box.
    for (const CategoryTrace& c : trace.categories) {
      const TraceMatrix& m = c.local;
      for (const TraceEntry& e : m.entries) {
        const std::int64_t id = m.row_labels[static_cast<std::size_t>(e.row)].value;
        const Detection& d = dets[static_cast<std::size_t>(m.col_labels[static_cast<std::size_t>(e.col)].value)];
        for (const TraceTracklet& t : trace.tracklets)
          if (t.id == id) {
            const double giou = giou_3d(t.predicted_box, d.box);
            EXPECT_GT(giou, car.position_giou_min);
            EXPECT_NEAR(e.position, 2.0 * (giou - 1.0), 1e-9);
            ++local_entries;
          }
      }
    }
  }
  EXPECT_GT(local_entries, 100);
  ASSERT_EQ(ids.size(), 2u);
  EXPECT_EQ(ids.at(0).size(), 1u);
  EXPECT_EQ(ids.at(1).size(), 1u);
  EXPECT_NE(*ids.at(0).begin(), *ids.at(1).begin());
}

TEST(TrackerScenario, OccludedCarKeepsItsIdThroughFiveMissedFrames) {
  std::vector<std::vector<Truth>> truth;
  for (int f = 0; f < 80; ++f) truth.push_back({{5 + 8 * f * kDt, 3.0, 0.0}});
  std::mt19937 rng(2);
  Tracker tracker(ground_preset());
  const auto ids = ids_per_object(truth, tracker, [](int f, int) { return f < 40 || f >= 45; }, rng);
  ASSERT_EQ(ids.count(0), 1u);
  EXPECT_EQ(ids.at(0).size(), 1u) << "the ID changed across the occlusion";
}

TEST(TrackerScenario, TrackThatDroppedToLowConfidenceIsExtendedByTheGlobalStage) {
  // A young track (20 frames) misses 3 frames: its confidence falls below tau_c, so on
  // reappearance the local stage does not see it; the global stage's C block extends
  // it with the left-over detection and the ID survives.
  std::vector<std::vector<Truth>> truth;
  for (int f = 0; f < 50; ++f) truth.push_back({{5 + 8 * f * kDt, 3.0, 0.0}});
  std::mt19937 rng(3);
  Tracker tracker(ground_preset());
  FrameTrace trace;
  std::set<std::int64_t> ids;
  bool extended_globally = false, was_low = false;
  for (int f = 0; f < 50; ++f) {
    std::vector<Detection> dets;
    if (f < 20 || f >= 23) dets.push_back(car_at(truth[static_cast<std::size_t>(f)][0], rng, 0.02));
    const FrameResult r = tracker.step(f, f * kDt, dets, std::nullopt, &trace);
    if (f == 23)
      for (const auto& t : trace.tracklets) was_low |= !t.high;
    for (const auto& d : trace.decisions) extended_globally |= (f == 23 && d.event == TraceEvent::Extend);
    for (const auto& t : r.tracks)
      if (t.reported) ids.insert(t.id);
  }
  EXPECT_TRUE(was_low);
  EXPECT_TRUE(extended_globally);
  EXPECT_EQ(ids.size(), 1u);
}

TEST(TrackerScenario, CtrvPredictsATurningCarBetterThanCv) {
  // v = 10 m/s, yaw rate 0.5 rad/s.
  auto run = [](bool force_cv) {
    TrackerConfig cfg = ground_preset();
    cfg.ablation.force_cv = force_cv;
    Tracker tracker(cfg);
    std::mt19937 rng(4);
    double err = 0;
    int n = 0;
    Eigen::Vector2d pred(0, 0);
    for (int f = 0; f < 80; ++f) {
      const double t = f * kDt, w = 0.5, v = 10;
      const Truth truth{v / w * std::sin(w * t), v / w * (1 - std::cos(w * t)), wrap_angle(w * t)};
      if (f >= 40) {
        err += std::hypot(pred.x() - truth.x, pred.y() - truth.y);
        ++n;
      }
      const FrameResult r = tracker.step(f, t, {car_at(truth, rng, 0.05)});
      for (const auto& tr : r.tracks)
        if (tr.associated) pred = tr.predicted_xy;
    }
    return err / n;
  };
  const double ctrv = run(false), cv = run(true);
  EXPECT_LT(ctrv, cv) << "CTRV " << ctrv << " m vs CV " << cv << " m";
  EXPECT_LT(ctrv, 0.15);
}

TEST(TrackerScenario, EgoMotionGivesTheSameWorldTrack) {
  // One car seen (a) in the world frame (identity pose) and (b) from a moving, turning
  // ego with poses: the reported boxes, mapped to the world, agree.
  Tracker world_tracker(ground_preset()), ego_tracker(ground_preset());
  std::mt19937 rng(5);
  for (int f = 0; f < 40; ++f) {
    const double t = f * kDt;
    Detection d = car_at({20 + 6 * t, 4 - 2 * t, -0.3}, rng);
    const EgoPose pose{3 * t, 1 * t, 0.2, 0.02 * f};
    Detection e = d;  // into the ego frame: inverse of the pose
    const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
    const double dx = d.box.x - pose.x, dy = d.box.y - pose.y;
    e.box.x = c * dx + s * dy;
    e.box.y = -s * dx + c * dy;
    e.box.z = d.box.z - pose.z;
    e.box.yaw = wrap_angle(d.box.yaw - pose.yaw);
    const FrameResult a = world_tracker.step(f, t, {d}, EgoPose{});  // world frame = identity pose
    const FrameResult b = ego_tracker.step(f, t, {e}, pose);
    ASSERT_EQ(a.tracks.size(), b.tracks.size());
    const Box3D& wb = a.tracks[0].box;
    const Box3D& eb = b.tracks[0].box;
    EXPECT_NEAR(pose.x + c * eb.x - s * eb.y, wb.x, 1e-6);
    EXPECT_NEAR(pose.y + s * eb.x + c * eb.y, wb.y, 1e-6);
    EXPECT_NEAR(wrap_angle(eb.yaw + pose.yaw), wb.yaw, 1e-6);
    EXPECT_NEAR(a.tracks[0].confidence, b.tracks[0].confidence, 1e-9);
  }
}

TEST(TrackerScenario, LargeAndVariableTimeStepsStayFinite) {
  Tracker tracker(ground_preset());
  std::mt19937 rng(6);
  double t = 0;
  for (int f = 0; f < 50; ++f) {
    t += (f % 10 == 9) ? 3.0 : 0.05 + 0.1 * (f % 3);
    const FrameResult r = tracker.step(f, t, {car_at({2.0 * t, 0, 0}, rng)});
    for (const auto& tr : r.tracks) {
      ASSERT_TRUE(tr.state.allFinite());
      ASSERT_TRUE(tr.covariance.allFinite());
      ASSERT_GE(tr.confidence, 0.0);
      ASSERT_LE(tr.confidence, 1.0);
    }
  }
}

TEST(TrackerInput, RejectsBadFramesAndBoxes) {
  Tracker tracker(ground_preset());
  std::mt19937 rng(7);
  tracker.step(0, 0.0, {car_at({0, 0, 0}, rng)});
  EXPECT_THROW(tracker.step(0, 0.0, {}), std::invalid_argument);    // not increasing
  EXPECT_THROW(tracker.step(1, -1.0, {}), std::invalid_argument);   // time backwards
  Detection nan = car_at({1, 0, 0}, rng);
  nan.box.x = std::nan("");
  EXPECT_THROW(tracker.step(2, 0.2, {nan}), std::invalid_argument);
  Detection inf = car_at({1, 0, 0}, rng);
  inf.box.yaw = INFINITY;
  EXPECT_THROW(tracker.step(3, 0.3, {inf}), std::invalid_argument);
  Detection neg = car_at({1, 0, 0}, rng);
  neg.box.w = -1;
  EXPECT_THROW(tracker.step(4, 0.4, {neg}), std::invalid_argument);
  EXPECT_THROW(tracker.step(5, std::nan(""), {}), std::invalid_argument);
  EXPECT_NO_THROW(tracker.step(6, 0.6, {}));  // an empty frame is fine
}

TEST(TrackerOutput, NewbornTracksAreNotReportedByDefault) {
  Tracker tracker(ground_preset());
  std::mt19937 rng(8);
  FrameResult r = tracker.step(0, 0.0, {car_at({0, 0, 0}, rng)});
  ASSERT_EQ(r.tracks.size(), 1u);
  EXPECT_FALSE(r.tracks[0].reported);
  EXPECT_FALSE(r.tracks[0].high_confidence);
  r = tracker.step(1, 0.1, {car_at({1, 0, 0}, rng)});
  ASSERT_EQ(r.tracks.size(), 1u);
  EXPECT_TRUE(r.tracks[0].reported);
  EXPECT_EQ(r.tracks[0].num_associated, 2);
}

TEST(TrackerOutput, ClassesNeverAssociateAcrossCategories) {
  Tracker tracker(ground_preset());
  std::mt19937 rng(9);
  for (int f = 0; f < 10; ++f) {
    Detection d = car_at({0.5 * f, 0, 0}, rng);
    if (f % 2) d.category = Category::Pedestrian;
    const FrameResult r = tracker.step(f, f * kDt, {d});
    for (const auto& t : r.tracks)
      if (t.associated) {
        EXPECT_EQ(t.category, d.category);
      }
  }
}

TEST(TrackerOutput, ResetMakesSequencesIndependentOfOrder) {
  auto run = [](Tracker& t, double x0) {
    std::mt19937 rng(10);
    std::vector<std::int64_t> ids;
    for (int f = 0; f < 5; ++f)
      for (const auto& r : t.step(f, f * kDt, {car_at({x0 + f, 0, 0}, rng)}).tracks) ids.push_back(r.id);
    return ids;
  };
  Tracker a(ground_preset()), b(ground_preset());
  run(a, 50);  // a has already tracked another sequence
  a.reset();
  EXPECT_EQ(run(a, 0), run(b, 0));
}

TEST(TrackerScenario, SensorFrameNoiseOnlyWithoutEgoPoses) {
  // The sensor-frame random walk widens the prediction only when no pose is given.
  TrackerConfig cfg = ground_preset();
  Tracker with_pose(cfg), without(cfg);
  std::mt19937 rng(12);
  for (int f = 0; f < 5; ++f) {
    const Detection d = car_at({10.0 + f, 0, 0}, rng);
    with_pose.step(f, f * kDt, {d}, EgoPose{});
    without.step(f, f * kDt, {d});
  }
  const auto a = with_pose.step(5, 0.5, {}, EgoPose{});  // coasting: prediction only
  const auto b = without.step(5, 0.5, {});
  ASSERT_EQ(a.tracks.size(), 1u);
  ASSERT_EQ(b.tracks.size(), 1u);
  const double q = cfg.of(Category::Car).process.sensor_frame_position;
  // Over one 0.1 s step (prediction to the frame, then to the next one) the position
  // variance grows by at least q^2 * 0.1 m^2 more without poses.
  EXPECT_GT(b.tracks[0].covariance(0, 0) - a.tracks[0].covariance(0, 0), 0.9 * q * q * 0.1);
}

TEST(TrackerScenario, DetectionVelocityKeepsTwoPassingCyclistsApartAtTwoHertz) {
  // Two cyclists (CV model) first seen as they pass each other on paths 1.5 m apart,
  // 6 m/s in opposite directions, at 2 Hz (3 m per frame). Without velocities a newborn
  // track has no speed, and in the second frame the other cyclist's detection is the
  // nearer one (2.1 m against 3 m): the ids swap. With the detector's velocities the
  // first prediction lands on the right one, so each keeps one id.
  auto run = [](bool use_velocity) {
    TrackerConfig cfg = nuscenes_preset();
    cfg.output.skip_newborn = false;
    for (auto& c : cfg.classes) c.measurement.velocity = use_velocity ? 0.5 : 0.0;
    Tracker tracker(cfg);
    std::mt19937 rng(3);
    std::map<int, std::set<std::int64_t>> ids;
    for (int f = 0; f < 8; ++f) {
      const double t = 0.5 * f;
      std::vector<Detection> dets;
      for (int o = 0; o < 2; ++o) {
        const double dir = o == 0 ? 1.0 : -1.0;
        std::normal_distribution<double> n(0.0, 0.05);
        Detection d;
        d.category = Category::Cyclist;
        d.score = 0.8;
        d.box = {dir * (-0.75 + 6 * t) + n(rng), o * 1.5 + n(rng), 0.8, 1.8, 0.6, 1.7, o == 0 ? 0.0 : kPi};
        d.velocity = Eigen::Vector2d(dir * 6.0, 0.0);
        dets.push_back(d);
      }
      for (const auto& r : tracker.step(f, t, dets, EgoPose{}).tracks)
        if (r.reported && r.detection_index >= 0) ids[r.detection_index].insert(r.id);
    }
    return ids;
  };
  const auto with = run(true);
  ASSERT_EQ(with.size(), 2u);
  EXPECT_EQ(with.at(0).size(), 1u);
  EXPECT_EQ(with.at(1).size(), 1u);
  EXPECT_NE(*with.at(0).begin(), *with.at(1).begin());
  const auto without = run(false);  // the case the velocity is for: ids break without it
  EXPECT_GT(without.at(0).size() + without.at(1).size(), 2u);
}

TEST(TrackerScenario, DetectionVelocityIsRotatedWithTheEgoPose) {
  // The same moving car given in the world frame and from a turned ego: the reported
  // world speeds agree, which they cannot unless the velocity is rotated with the box.
  TrackerConfig cfg = nuscenes_preset();
  for (auto& c : cfg.classes) c.measurement.velocity = 0.3;
  Tracker world_tracker(cfg), ego_tracker(cfg);
  const EgoPose pose{5, -2, 0, 1.2};
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  for (int f = 0; f < 4; ++f) {
    const double t = 0.5 * f;
    Detection d;
    d.category = Category::Car;
    d.score = 0.9;
    d.box = {10 + 8 * t, 3, 0.8, 4.2, 1.8, 1.6, 0.0};
    d.velocity = Eigen::Vector2d(8, 0);
    Detection e = d;
    const double dx = d.box.x - pose.x, dy = d.box.y - pose.y;
    e.box.x = c * dx + s * dy;
    e.box.y = -s * dx + c * dy;
    e.box.yaw = wrap_angle(-pose.yaw);
    e.velocity = Eigen::Vector2d(c * 8, -s * 8);
    const FrameResult a = world_tracker.step(f, t, {d}, EgoPose{});
    const FrameResult b = ego_tracker.step(f, t, {e}, pose);
    ASSERT_EQ(a.tracks.size(), 1u);
    ASSERT_EQ(b.tracks.size(), 1u);
    EXPECT_NEAR(a.tracks[0].speed, b.tracks[0].speed, 1e-6);
    EXPECT_NEAR(a.tracks[0].speed, 8.0, 0.3);
  }
}

TEST(TrackerInput, RejectsNonFiniteDetectionVelocity) {
  Tracker tracker(nuscenes_preset());
  Detection d;
  d.category = Category::Car;
  d.box = {1, 2, 0.8, 4, 2, 1.5, 0};
  d.velocity = Eigen::Vector2d(std::nan(""), 0);
  EXPECT_THROW(tracker.step(0, 0.0, {d}, EgoPose{}), std::invalid_argument);
}

TEST(TrackerScenario, FootprintGateKeepsAPedestrianOffItsNeighboursDetection) {
  // A pedestrian walks +x at 1.3 m/s for 1 s; then its detection is missing for a frame while a
  // second pedestrian appears 1.2 m beside its prediction. Within the loose Mahalanobis gate of
  // `ground`, the track takes that detection; the footprint gate (0.46 m + 3 m/s * 0.1 s)
  // leaves it to a new track. Without ego poses the gate is not applied.
  auto ped = [](double x, double y) {
    Detection d;
    d.category = Category::Pedestrian;
    d.box = {x, y, 0.9, 0.7, 0.6, 1.75, 0.0};
    d.score = 0.8;
    return d;
  };
  auto jumps = [&](double gate_speed, bool with_pose) {
    TrackerConfig cfg = ground_preset();
    cfg.of(Category::Pedestrian).footprint_gate_speed = gate_speed;
    Tracker tracker(cfg);
    std::int64_t id = -1;
    for (int f = 0; f <= 11; ++f) {
      const double x = 1.3 * f * kDt;
      std::vector<Detection> dets;
      if (f <= 10) dets.push_back(ped(x, 0.0));
      else dets.push_back(ped(x, 1.2));  // frame 11: only the neighbour, beside the prediction
      const FrameResult r = with_pose ? tracker.step(f, f * kDt, dets, EgoPose{}) : tracker.step(f, f * kDt, dets);
      if (f == 10) {
        EXPECT_EQ(r.tracks.size(), 1u);
        id = r.tracks.at(0).id;
      }
      if (f == 11)
        for (const auto& t : r.tracks)
          if (t.id == id) return t.associated;
    }
    ADD_FAILURE() << "the track ended";
    return false;
  };
  EXPECT_TRUE(jumps(0.0, true)) << "without the gate the track takes the neighbour's detection";
  EXPECT_FALSE(jumps(3.0, true)) << "the footprint gate leaves it to a new track";
  EXPECT_TRUE(jumps(3.0, false)) << "without ego poses the gate is off";
  EXPECT_EQ(ground_preset().of(Category::Pedestrian).footprint_gate_speed, 3.0);
  EXPECT_EQ(seed_preset().of(Category::Pedestrian).footprint_gate_speed, 0.0);
}

TEST(TrackerScenario, ClassHandoverKeepsACyclistSeenAsAPersonOnItsTrack) {
  // A cyclist rides +x at 4 m/s for 1 s; in frames 11-13 the detector calls it a Pedestrian
  // (end on, far), then a Cyclist again. With the handover (lidar) the Cyclist track takes
  // those detections and keeps its id; without it (ground) it misses them and a Pedestrian
  // track is born. A Pedestrian detection beside a Pedestrian track stays a Pedestrian.
  auto small = [](Category c, double x, double y) {
    Detection d;
    d.category = c;
    d.box = {x, y, 0.9, 1.8, 0.6, 1.7, 0.0};
    d.score = 0.8;
    return d;
  };
  struct Outcome {
    bool cyclist_track_associated_throughout = true;
    std::set<std::int64_t> cyclist_ids;
    int pedestrian_reports = 0;
  };
  auto ride = [&](const TrackerConfig& cfg) {
    Tracker tracker(cfg);
    Outcome out;
    for (int f = 0; f <= 16; ++f) {
      const bool as_person = f >= 11 && f <= 13;
      const FrameResult r = tracker.step(f, f * kDt, {small(as_person ? Category::Pedestrian : Category::Cyclist, 0.4 * f, 0.0)},
                                         EgoPose{});
      bool associated = false;
      for (const auto& t : r.tracks) {
        if (t.category == Category::Cyclist) {
          out.cyclist_ids.insert(t.id);
          associated = associated || t.associated;
        }
        if (t.category == Category::Pedestrian) ++out.pedestrian_reports;
      }
      if (f >= 2 && !associated) out.cyclist_track_associated_throughout = false;
    }
    return out;
  };
  const Outcome with = ride(lidar_preset()), without = ride(ground_preset());
  EXPECT_TRUE(with.cyclist_track_associated_throughout);
  EXPECT_EQ(with.cyclist_ids.size(), 1u);
  EXPECT_EQ(with.pedestrian_reports, 0);
  EXPECT_FALSE(without.cyclist_track_associated_throughout) << "ground has no handover";
  EXPECT_EQ(ground_preset().class_handover_m, 0.0);

  // Own class first: a Pedestrian track walking beside the cyclist keeps its detections.
  TrackerConfig cfg = lidar_preset();
  Tracker tracker(cfg);
  for (int f = 0; f <= 15; ++f) {
    const FrameResult r = tracker.step(
        f, f * kDt, {small(Category::Cyclist, 0.4 * f, 0.0), small(Category::Pedestrian, 0.4 * f, 0.8)}, EgoPose{});
    if (f < 3) continue;
    int associated_people = 0;
    for (const auto& t : r.tracks) associated_people += t.category == Category::Pedestrian && t.associated;
    EXPECT_EQ(associated_people, 1) << "frame " << f;
  }
}
