// Tracker configuration: plain structs carrying the paper's / seed code's defaults.
// Every field's YAML key, bounds, unit and meaning: config_fields.hpp, whose table
// generates docs/config.md. YAML loading lives in src/io (config_yaml), never in the core.
#pragma once

#include "mot3d/types.hpp"

#include <array>
#include <stdexcept>
#include <string>

namespace mot3d {

/// Size affinity form: product of the relative differences (paper eq. 11) or their sum (seed code).
enum class SizeAffinityForm { Product, Sum };
/// How the box size follows the detections.
enum class SizeUpdate {
  WindowMean,  ///< mean of the last size_window detected sizes
  Recursive,   ///< (detected + n * mean of the last n estimated sizes) / (n + 1), n <= size_window (seed code)
};
/// Tracklet-to-tracklet affinity of the re-identification (global block A).
enum class TrackletAffinity {
  Filter,        ///< propagate both filters (process noise); S = both covariances
  MeanVelocity,  ///< seed code: propagate with the tracklet's mean velocity; S = the target's covariance only
};
/// Position term of the tracklet-detection affinities (local stage and global block C).
enum class PositionAffinity {
  Mahalanobis,  ///< -d^2/2, d the Mahalanobis distance of z = [x, y, z, yaw] under S = H P H' + R (paper)
  Giou,         ///< position_giou_scale * (3D GIoU - 1) of the predicted box and the detection, in [-2 s, 0],
                ///< pairs gated at GIoU > position_giou_min
};
/// Linear assignment solver used by both association stages.
enum class LapSolverKind { Hungarian, Greedy };
/// Cost of terminating a low-confidence tracklet in the global association (block B).
enum class TerminationCost {
  Paper,     ///< -log(1 - conf)                 (paper eq. 5)
  SeedCode,  ///< -log(max(c - conf, 1e-20)), c = ClassConfig::termination_constant
};
/// Score written to result files for each reported box.
/// MeanDetection: mean score of the detections associated so far (what the KITTI evaluator
/// ranks by anyway, since it averages per track).
enum class ReportScore { Detection, Confidence, Product, MeanDetection };

/// Process noise, continuous-time spectral densities. Discretised per step with dt.
struct ProcessNoise {
  double accel = 2.0;         ///< longitudinal (CTRV) or planar per-axis (CV) acceleration, m/s^2
  double yaw_accel = 1.0;     ///< yaw acceleration, rad/s^2
  double vertical_accel = 0.5;///< vertical acceleration, m/s^2
  double position = 0.05;     ///< extra position random walk, m/sqrt(s) (model mismatch)
  double yaw = 0.05;          ///< extra yaw random walk, rad/sqrt(s)
  /// Position random walk added (in quadrature) when tracking in the sensor frame, i.e.
  /// when Tracker::step gets no ego pose: it stands in for the ego vehicle's own motion,
  /// which the model does not know. m/sqrt(s).
  double sensor_frame_position = 0.0;
};

/// Measurement noise of z = [x, y, z, yaw] (standard deviations).
struct MeasurementNoise {
  double xy = 0.3;   ///< metres
  double z = 0.3;    ///< metres
  double yaw = 0.3;  ///< radians
  /// m/s, of a detection's own velocity estimate (Detection::velocity), per axis; 0: such
  /// estimates are ignored. Used by the CTRV and CV filters (not the seed models): at birth
  /// it replaces the unknown initial speed, then it is a second measurement at each update.
  double velocity = 0.0;
};

/// Initial standard deviations of the unmeasured states at birth.
struct InitialUncertainty {
  double speed = 10.0;     ///< m/s (CTRV v, CV vx and vy)
  double yaw_rate = 1.0;   ///< rad/s
  double vertical = 1.0;   ///< m/s
};

/// Noise of the seed-code filters (SeedCtrv / SeedCv): variances per filter step, given in
/// KITTI camera axes (x right, y down, z forward, yaw about y) as that code sets them.
struct StepNoise {
  double step_seconds = 0.1;                         ///< one filter step, seconds
  std::array<double, 4> initial{0.1, 0.1, 0.1, 1.0}; ///< P0 of x, y, z (m^2) and yaw (rad^2)
  double initial_rate = 10.0;                        ///< P0 of every rate state ((m or rad)/step)^2
  std::array<double, 4> process{0.1, 0.1, 0.01, 0.1};      ///< Q of x, y, z (m^2), yaw (rad^2) per step
  std::array<double, 4> process_rate{0.1, 0.1, 0.01, 0.1}; ///< Q of dx, dy, dz, dyaw per step (SeedCv)
  double process_speed = 0.2;                        ///< Q of the CTRV speed per step (m/step)^2 (SeedCtrv)
  std::array<double, 4> measurement{0.1, 0.1, 0.1, 1.0};   ///< R of x, y, z (m^2), yaw (rad^2)
};

/// Everything that may differ between object classes.
struct ClassConfig {
  MotionModelKind motion = MotionModelKind::CTRV;
  ProcessNoise process;
  MeasurementNoise measurement;
  InitialUncertainty initial;
  StepNoise step;                      ///< used by SeedCtrv / SeedCv only
  SizeAffinityForm size_form = SizeAffinityForm::Product;
  SizeUpdate size_update = SizeUpdate::WindowMean;
  TrackletAffinity tracklet_affinity = TrackletAffinity::Filter;
  double beta = 5.35;                  ///< confidence decay with missed/length (eq. 2)
  double tau_c = 0.45;                 ///< high when confidence > tau_c (strictly), else low
  double gate_log_affinity = -6.5;     ///< pairs with affinity <= gate are infeasible
  /// Weight w of the overlap term w * (3D GIoU - 1) added to tracklet-detection affinities,
  /// in [0, 10]; 0 (every preset) leaves the paper's affinity as it is.
  double giou_weight = 0.0;
  /// Mahalanobis (every preset) or Giou: the position term of tracklet-detection affinities
  /// becomes s * (GIoU - 1), s = position_giou_scale, and such a pair is feasible only if
  /// GIoU > position_giou_min (and, as every pair, if its affinity is above the gate).
  /// Tracklet-tracklet affinities keep theirs.
  PositionAffinity position_affinity = PositionAffinity::Mahalanobis;
  /// s of PositionAffinity::Giou, affinity units per unit of GIoU, in (0, 100]. Matched pairs'
  /// Mahalanobis terms are mostly in [-0.5, 0] on KITTI, GIoU mostly in [0.5, 0.9]: s ~ 1 keeps
  /// the confidence (sum of exp(affinity)) and the costs against termination on that scale.
  double position_giou_scale = 1.0;
  /// GIoU a tracklet-detection pair must exceed under PositionAffinity::Giou, in [-1, 1); the
  /// gate of this mode (with s <= 3.25 the -6.5 affinity gate never binds, as s (GIoU - 1) > -2 s).
  double position_giou_min = -0.5;
  /// Footprint gate, m/s; 0 (the default) leaves it off. With ego poses, a tracklet-detection
  /// pair is infeasible when the detection's centre lies farther from the predicted centre
  /// (bird's-eye view) than half the tracklet's footprint diagonal plus this speed times the
  /// time since the tracklet's last association. Two objects do not overlap, so such a detection
  /// is another object's. The speed stands for the velocity error a prediction may carry.
  /// Without ego poses the apparent motion includes the ego's own, and the gate is not applied.
  double footprint_gate_speed = 0.0;
  int size_window = 15;                ///< size = mean of the last N associated sizes
  /// Associations whose mean exp(affinity) is the confidence (paper eq. 2 with a window): a
  /// tracklet that associated badly once (a car turning out of its space) is trusted again
  /// after this many good ones. 0: its whole life, as the paper.
  int confidence_window = 0;
  double termination_constant = 0.6;   ///< c of TerminationCost::SeedCode
  double birth_confidence_factor = 0.9;///< a newborn tracklet starts at this * tau_c (low)
  double min_report_confidence = 0.0;  ///< OutputPolicy: per-class minimum confidence
  double max_missed_seconds = 5.0;     ///< hard cap: tracklets unseen longer are dropped (memory bound)
  ReportScore score = ReportScore::Product;  ///< score written for this class's boxes
};

/// 2D image box written with each result (KITTI format; read by the evaluator's 25 px and
/// DontCare rules).
enum class ImageBoxSource {
  Detection,   ///< the associated detection's box; coasting: the reported 3D box projected, clipped
  Projection,  ///< always the reported 3D box projected, unclipped, as the seed code does (P2 * R0_rect)
};

/// 3D box written with each result.
enum class ReportedBox {
  Filter,     ///< the filter's estimate (position, yaw) with the tracklet's size window
  Detection,  ///< the box of the detection associated this frame; coasting: the filter's
  /// The filter's and the associated detection's boxes blended: the filter weighted by the
  /// tracklet's confidence c, the detection by 1 - c (yaw across the nearer of the detection's
  /// two headings); coasting: the filter's.
  Blend,
};

/// Which tracklets are reported in a FrameResult / written to result files.
struct OutputPolicy {
  ImageBoxSource image_box = ImageBoxSource::Detection;
  ReportedBox box = ReportedBox::Filter;  ///< applied where results are written (pipeline)
  bool skip_newborn = true;        ///< do not report a tracklet born this frame
  bool only_associated = true;     ///< report only tracklets that got a detection this frame
  bool only_high = false;          ///< report only high-confidence tracklets
};

/// Switches of the paper's table-3 ablation study.
struct Ablation {
  bool reidentification = true;  ///< global-association merge of low into high tracklets (block A)
  bool local_stage = true;       ///< false: global association only (every tracklet is "low")
  bool force_cv = false;         ///< constant velocity for every class
  bool size_affinity = true;     ///< add the size term to the affinity
};

struct TrackerConfig {
  std::array<ClassConfig, kNumCategories> classes{};  ///< indexed by Category
  LapSolverKind solver = LapSolverKind::Greedy;
  TerminationCost termination = TerminationCost::SeedCode;
  OutputPolicy output;
  Ablation ablation;
  int history_length = 32;        ///< bounded per-tracklet history (states kept)
  double max_dt = 10.0;           ///< seconds; larger gaps reset prediction (treated as this)
  bool report_prediction = true;  ///< fill TrackReport::predicted_* (one step ahead)
  /// Seconds, horizon of that prediction; kOneFramePeriod (every preset): one frame period,
  /// set from the input's frame rate by resolved_for_frame_rate() (a Tracker given it as is
  /// predicts over the time since its previous step).
  double predict_dt = kOneFramePeriod;
  static constexpr double kOneFramePeriod = 0.0;
  /// Duplicate suppression before association: of two detections of one class whose
  /// bird's-eye footprints overlap with IoU above this, the lower-scored one is dropped
  /// (greedy, by score). 0 = off (every preset).
  double detection_nms_iou = 0.0;
  /// Metres. A Pedestrian or Cyclist detection whose centre lies this close to the predicted
  /// position of a high-confidence tracklet of the other of those two classes, and to none of
  /// its own class, is associated as that tracklet's class: one frame's shape cannot tell a
  /// cyclist end on from a person, the tracklet's history can. 0 = off (every preset but
  /// lidar).
  double class_handover_m = 0.0;

  /// Category::Unknown has no configuration (it is never tracked): std::invalid_argument.
  const ClassConfig& of(Category c) const { return classes[index_of(c)]; }
  ClassConfig& of(Category c) { return classes[index_of(c)]; }
  static std::size_t index_of(Category c) {
    const auto i = static_cast<std::size_t>(c);
    if (i >= static_cast<std::size_t>(kNumCategories)) throw std::invalid_argument("no class configuration for Category::Unknown");
    return i;
  }
};

/// The default for KITTI-style sequences without ego poses (10 Hz): the seed code's rules
/// (seed_preset()) with the detector's own 2D boxes in the results, the one change that won
/// the leave-one-sequence-out cross-validation (bench/RESULTS.md).
TrackerConfig kitti_preset();
/// Ground-frame CTRV (Car) / CV (Pedestrian, Cyclist) filters with the paper's association
/// values (beta 5.35, tau_c 0.45, gate -6.5, size window 15, termination constant 0.6) and
/// noise chosen on the KITTI train split; the default when ego poses are given (better
/// than kitti_preset() on the simulator scenes, worse on KITTI without poses).
TrackerConfig ground_preset();
/// Paper / seed-code values for nuScenes (2 Hz keyframes): beta 1.35, tau_c 0.45,
/// gate -4.5, size window 5, termination constant 0.05; detection velocities used
/// (MeasurementNoise::velocity 0.5 m/s).
TrackerConfig nuscenes_preset();
/// The seed paper's own code on KITTI (quan-dao/track_with_confidence): its filters
/// (SeedCtrv for Car and Cyclist, SeedCv for Pedestrian) with its per-step noise values,
/// sum size affinity, recursive size update, mean-velocity re-identification, greedy LAP,
/// gate -6.5, termination constant 0.6, detection score, no sensor-frame random walk.
TrackerConfig seed_preset();
/// `mot3d run`'s tracker on the detections of the point-cloud detector (mot3d::detect):
/// ground_preset() with every class reporting detection score x tracklet confidence, and the
/// Pedestrian/Cyclist class handover at 1 m (TrackerConfig::class_handover_m). That
/// detector's score grades one frame's shape and point count; the confidence adds how long
/// the tracklet has held, so that short tracks on clutter and half-seen objects rank below
/// long ones; and its class for a cyclist end on is often Pedestrian, which the tracklet's
/// history corrects (leave one scene out on the simulator scenes, bench/RESULTS.md).
TrackerConfig lidar_preset();
/// Preset by name ("kitti", "ground", "seed", "nuscenes" or "lidar"); throws std::invalid_argument otherwise.
TrackerConfig preset(const std::string& name);
/// The preset used when none is named: "ground" when the sequences come with ego poses (the
/// filters then run in a world frame), else "kitti".
std::string default_preset_name(bool with_ego_poses);

/// Throws std::invalid_argument naming the first field that is out of range.
void validate(const TrackerConfig& config);

/// `config` with predict_dt == kOneFramePeriod replaced by 1 / frame_rate_hz (seconds); an
/// explicit predict_dt is kept. Throws std::invalid_argument unless frame_rate_hz > 0.
TrackerConfig resolved_for_frame_rate(TrackerConfig config, double frame_rate_hz);

}  // namespace mot3d
