// Named views of TrackReport::state / covariance; the layouts are the motion models'
// (src/core/motion/ctrv_model.hpp, cv_model.hpp), checked against them by the tests.
#include "mot3d/types.hpp"

#include "motion/ctrv_model.hpp"
#include "motion/cv_model.hpp"

#include <cmath>

namespace mot3d {

int state_index(MotionModelKind model, StateField f) {
  using motion::Ctrv;
  using motion::Cv;
  // The seed models keep the same layouts (seed_models.hpp), except that the seed CTRV's
  // last entry is its forward rate (per step), not a vertical speed.
  const bool ctrv = model == MotionModelKind::CTRV || model == MotionModelKind::SeedCtrv;
  if (model == MotionModelKind::SeedCtrv && f == StateField::Vz) return -1;
  // The two layouts are different enums: choose between them as plain indices.
  const auto pick = [ctrv](int ctrv_index, int cv_index) { return ctrv ? ctrv_index : cv_index; };
  switch (f) {
    case StateField::X: return pick(Ctrv::X, Cv::X);
    case StateField::Y: return pick(Ctrv::Y, Cv::Y);
    case StateField::Z: return pick(Ctrv::Z, Cv::Z);
    case StateField::Yaw: return pick(Ctrv::YAW, Cv::YAW);
    case StateField::V: return ctrv ? Ctrv::V : -1;
    case StateField::YawRate: return pick(Ctrv::YAW_RATE, Cv::YAW_RATE);
    case StateField::Vx: return ctrv ? -1 : Cv::VX;
    case StateField::Vy: return ctrv ? -1 : Cv::VY;
    case StateField::Vz: return pick(Ctrv::VZ, Cv::VZ);
  }
  return -1;
}

int state_size(MotionModelKind model) {
  const bool ctrv = model == MotionModelKind::CTRV || model == MotionModelKind::SeedCtrv;
  return ctrv ? static_cast<int>(motion::Ctrv::DIM) : static_cast<int>(motion::Cv::DIM);
}

namespace {

// Value of `f` and its gradient with respect to the state.
double value_and_gradient(const TrackReport& r, StateField f, Eigen::RowVectorXd* grad) {
  const Eigen::Index n = r.state.size();
  if (grad) *grad = Eigen::RowVectorXd::Zero(n);
  const int i = state_index(r.motion, f);
  if (i >= 0) {
    if (grad) (*grad)(i) = 1;
    return r.state(i);
  }
  if (f == StateField::Vz) return 0;  // the seed CTRV models no vertical speed
  if (r.motion == MotionModelKind::CV || r.motion == MotionModelKind::SeedCv) {  // V = |(vx, vy)|
    const int ix = state_index(r.motion, StateField::Vx), iy = state_index(r.motion, StateField::Vy);
    const double vx = r.state(ix), vy = r.state(iy), v = std::hypot(vx, vy);
    if (grad) {  // at rest, along the heading
      const double yaw = r.state(state_index(r.motion, StateField::Yaw));
      (*grad)(ix) = v > 0 ? vx / v : std::cos(yaw);
      (*grad)(iy) = v > 0 ? vy / v : std::sin(yaw);
    }
    return v;
  }
  // CTRV: vx = v cos(yaw), vy = v sin(yaw).
  const int iv = state_index(r.motion, StateField::V), iyaw = state_index(r.motion, StateField::Yaw);
  const double v = r.state(iv), c = std::cos(r.state(iyaw)), s = std::sin(r.state(iyaw));
  const bool along_x = f == StateField::Vx;
  if (grad) {
    (*grad)(iv) = along_x ? c : s;
    (*grad)(iyaw) = along_x ? -v * s : v * c;
  }
  return along_x ? v * c : v * s;
}

}  // namespace

double TrackReport::value(StateField f) const { return value_and_gradient(*this, f, nullptr); }

Eigen::MatrixXd TrackReport::covariance_of(const std::vector<StateField>& fields) const {
  Eigen::MatrixXd J(static_cast<Eigen::Index>(fields.size()), state.size());
  Eigen::RowVectorXd row;
  for (std::size_t k = 0; k < fields.size(); ++k) {
    value_and_gradient(*this, fields[k], &row);
    J.row(static_cast<Eigen::Index>(k)) = row;
  }
  return J * covariance * J.transpose();
}

}  // namespace mot3d
