#include "mot3d/io/state_export.hpp"

#include "mot3d/io/errors.hpp"
#include "mot3d/names.hpp"
#include "json_lines.hpp"
#include "mot3d/strings.hpp"

#include <nlohmann/json.hpp>

namespace mot3d::io {

using nlohmann::json;

namespace {

json matrix_json(const Eigen::MatrixXd& m) {
  json a = json::array();
  for (int r = 0; r < m.rows(); ++r)
    for (int c = 0; c < m.cols(); ++c) a.push_back(m(r, c));
  return a;
}

}  // namespace

std::string state_export_line(const std::string& sequence, const FrameResult& result,
                              const std::vector<Detection>& detections) {
  json j;
  j["sequence"] = sequence;
  j["frame"] = result.frame;
  j["time"] = result.time;
  json dets = json::array();
  for (const auto& d : detections)
    dets.push_back({{"category", to_string(d.category)}, {"score", d.score}, {"box", detail::box_to_json(d.box)}});
  j["detections"] = std::move(dets);
  json tracks = json::array();
  for (const auto& t : result.tracks) {
    json o;
    o["id"] = t.id;
    o["category"] = to_string(t.category);
    o["box"] = detail::box_to_json(t.box);
    o["confidence"] = t.confidence;
    o["high"] = t.high_confidence;
    o["associated"] = t.associated;
    o["reported"] = t.reported;
    o["score"] = t.score;
    o["det"] = t.detection_index;
    o["birth"] = t.birth_frame;
    o["L"] = t.num_associated;
    o["W"] = t.num_missed;
    o["speed"] = t.speed;
    o["motion"] = name_in(motion_model_names(), t.motion);
    o["state"] = matrix_json(t.state);
    o["cov"] = matrix_json(t.covariance);
    o["pred_xy"] = {t.predicted_xy.x(), t.predicted_xy.y()};
    o["pred_cov"] = {t.predicted_cov_xy(0, 0), t.predicted_cov_xy(0, 1), t.predicted_cov_xy(1, 0),
                     t.predicted_cov_xy(1, 1)};
    tracks.push_back(std::move(o));
  }
  j["tracks"] = std::move(tracks);
  return j.dump();
}

StateExportWriter::StateExportWriter(const std::string& path) : file_(path) {
  json h = {{"format", "mot3d-states"},
            {"version", kStateExportVersion},
            {"frame_convention", "ground plane: x, y on the ground, z up; metres, radians"}};
  file_.stream() << h.dump() << '\n';
}

void StateExportWriter::write(const std::string& sequence, const FrameResult& result,
                              const std::vector<Detection>& detections) {
  file_.stream() << state_export_line(sequence, result, detections) << '\n';
}

void StateExportWriter::commit() { file_.commit(); }

std::vector<ExportedFrame> read_state_export(const std::string& path) {
  std::vector<ExportedFrame> out;
  detail::for_each_json_line(path, "mot3d-states", kStateExportVersion, [&](const json& j) {
    ExportedFrame f;
    f.sequence = j.at("sequence").get<std::string>();
    f.result.frame = detail::int_of(j.at("frame"), INT64_MIN, INT64_MAX);
    f.result.time = j.at("time").get<double>();
    for (const auto& d : j.at("detections")) {
      Detection det;
      det.category = category_from_string(d.at("category").get<std::string>());
      det.score = d.at("score").get<double>();
      det.box = detail::box_from_json(d.at("box"));
      f.detections.push_back(det);
    }
    for (const auto& o : j.at("tracks")) {
      TrackReport t;
      t.id = detail::int_of(o.at("id"), INT64_MIN, INT64_MAX);
      t.category = category_from_string(o.at("category").get<std::string>());
      t.box = detail::box_from_json(o.at("box"));
      t.confidence = o.at("confidence").get<double>();
      t.high_confidence = o.at("high").get<bool>();
      t.associated = o.at("associated").get<bool>();
      t.reported = o.at("reported").get<bool>();
      t.score = o.at("score").get<double>();
      t.detection_index = detail::int32_of(o.at("det"));
      t.birth_frame = detail::int_of(o.at("birth"), INT64_MIN, INT64_MAX);
      t.num_associated = detail::int32_of(o.at("L"));
      t.num_missed = detail::int32_of(o.at("W"));
      t.speed = o.at("speed").get<double>();
      const std::string motion = o.at("motion").get<std::string>();
      const auto model = parse_name(motion_model_names(), motion);
      if (!model) throw std::runtime_error("unknown motion model " + quoted_value(motion));
      t.motion = *model;
      const auto& s = o.at("state");
      t.state.resize(static_cast<Eigen::Index>(s.size()));
      for (std::size_t i = 0; i < s.size(); ++i) t.state(static_cast<Eigen::Index>(i)) = s[i].get<double>();
      const auto& c = o.at("cov");
      const auto n = t.state.size();
      if (n != state_size(t.motion)) throw std::runtime_error("state size does not match motion model " + quoted_value(motion));
      if (static_cast<Eigen::Index>(c.size()) != n * n) throw std::runtime_error("cov size != state size squared");
      t.covariance.resize(n, n);
      for (Eigen::Index r = 0; r < n; ++r)
        for (Eigen::Index k = 0; k < n; ++k) t.covariance(r, k) = c[static_cast<std::size_t>(r * n + k)].get<double>();
      const auto& p = o.at("pred_xy");
      t.predicted_xy = {p.at(0).get<double>(), p.at(1).get<double>()};
      const auto& pc = o.at("pred_cov");
      t.predicted_cov_xy << pc.at(0).get<double>(), pc.at(1).get<double>(), pc.at(2).get<double>(),
          pc.at(3).get<double>();
      f.result.tracks.push_back(std::move(t));
    }
    out.push_back(std::move(f));
  });
  return out;
}

}  // namespace mot3d::io
