#include "mot3d/io/trace_io.hpp"

#include "mot3d/io/errors.hpp"
#include "mot3d/names.hpp"
#include "json_lines.hpp"
#include "mot3d/io/limits.hpp"
#include "mot3d/strings.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace mot3d::io {

using nlohmann::json;

namespace {

json labels_json(const std::vector<TraceLabel>& labels) {
  json out = json::array();
  for (const auto& l : labels) out.push_back(to_string(l));
  return out;
}

// Only finite numbers are written; a reader of the trace may rely on that.
double finite(const json& j, const char* what) {
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw std::runtime_error(std::string("'") + what + "' is not finite");
  return v;
}

std::vector<TraceLabel> labels_from(const json& j) {
  std::vector<TraceLabel> out;
  for (const auto& l : j) {
    const std::string s = l.get<std::string>();
    const auto label = trace_label_from_string(s);
    if (!label) throw std::runtime_error("label " + quoted_value(s) + " is neither t<tracklet id> nor d<detection index>");
    if (label->value > (label->kind == TraceLabel::Kind::Tracklet ? limits::kMaxTrackId : INT32_MAX))
      throw std::runtime_error("label " + quoted_value(s) + ": number out of range");
    out.push_back(*label);
  }
  return out;
}

json matrix_json(const TraceMatrix& m) {
  json entries = json::array();
  for (const auto& e : m.entries)
    entries.push_back({e.row, e.col, e.position, e.size, e.cost, name_in(trace_block_names(), e.block)});
  json asg = json::array();
  for (const auto& [r, c] : m.assignment) asg.push_back({r, c});
  return {{"rows", labels_json(m.row_labels)}, {"cols", labels_json(m.col_labels)}, {"entries", std::move(entries)},
          {"assignment", std::move(asg)}, {"gated_out", m.gated_out}};
}

TraceMatrix matrix_from(const json& j) {
  TraceMatrix m;
  m.row_labels = labels_from(j.at("rows"));
  m.col_labels = labels_from(j.at("cols"));
  const auto rows = static_cast<int>(m.row_labels.size()), cols = static_cast<int>(m.col_labels.size());
  for (const auto& e : j.at("entries")) {
    const std::string name = e.at(5).get<std::string>();
    const auto block = parse_name(trace_block_names(), name);
    if (!block) throw std::runtime_error("unknown block " + quoted_value(name) + " (" + joined_names(trace_block_names()) + ")");
    TraceEntry te{detail::int32_of(e.at(0)), detail::int32_of(e.at(1)), finite(e.at(2), "entry position"),
                  finite(e.at(3), "entry size"), finite(e.at(4), "entry cost"), *block};
    if (te.row < 0 || te.row >= rows || te.col < 0 || te.col >= cols)
      throw std::runtime_error("entry (" + std::to_string(te.row) + ", " + std::to_string(te.col) + ") outside the matrix");
    m.entries.push_back(te);
  }
  for (const auto& a : j.at("assignment")) {
    const int r = static_cast<int>(detail::int_of(a.at(0), 0, rows - 1, "assignment row"));
    const int c = static_cast<int>(detail::int_of(a.at(1), 0, cols - 1, "assignment column"));
    m.assignment.emplace_back(r, c);
  }
  m.gated_out = static_cast<int>(detail::int_of(j.at("gated_out"), 0, INT32_MAX, "gated_out"));
  return m;
}

json vector_json(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

}  // namespace

TraceEvent trace_event_from_string(const std::string& s) {
  if (const auto e = parse_name(trace_event_names(), s)) return *e;
  throw std::invalid_argument("unknown trace event " + quoted_value(s) + " (" + joined_names(trace_event_names()) + ")");
}

std::string trace_line(const std::string& sequence, const FrameTrace& t) {
  json j;
  j["sequence"] = sequence;
  j["frame"] = t.frame;
  j["time"] = t.time;
  json tracklets = json::array();
  for (const auto& k : t.tracklets) {
    std::vector<double> cov(k.covariance.data(), k.covariance.data() + k.covariance.size());  // symmetric
    tracklets.push_back({{"id", k.id},
                         {"category", to_string(k.category)},
                         {"high", k.high},
                         {"confidence", k.confidence},
                         {"box", detail::box_to_json(k.predicted_box)},
                         {"state", vector_json(k.state)},
                         {"cov", cov}});
  }
  j["tracklets"] = std::move(tracklets);
  json cats = json::array();
  for (const auto& c : t.categories)
    cats.push_back({{"category", to_string(c.category)}, {"local", matrix_json(c.local)}, {"global", matrix_json(c.global)}});
  j["categories"] = std::move(cats);
  json decisions = json::array();
  for (const auto& d : t.decisions)
    decisions.push_back({{"event", to_string(d.event)}, {"category", to_string(d.category)}, {"track", d.track_id},
                         {"other", d.other_id}, {"det", d.detection}, {"position", d.position}, {"size", d.size}});
  j["decisions"] = std::move(decisions);
  return j.dump();
}

TraceWriter::TraceWriter(const std::string& path) : file_(path) {
  file_.stream() << json{{"format", "mot3d-trace"}, {"version", kTraceVersion}}.dump() << '\n';
}

void TraceWriter::write(const std::string& sequence, const FrameTrace& trace) {
  file_.stream() << trace_line(sequence, trace) << '\n';
}

void TraceWriter::commit() { file_.commit(); }

std::vector<TracedFrame> read_trace(const std::string& path) {
  std::vector<TracedFrame> out;
  detail::for_each_json_line(path, "mot3d-trace", kTraceVersion, [&](const json& j) {
    TracedFrame f;
    f.sequence = j.at("sequence").get<std::string>();
    FrameTrace& t = f.trace;
    t.frame = detail::int_of(j.at("frame"), 0, limits::kMaxFrame, "frame");
    t.time = finite(j.at("time"), "time");
    for (const auto& k : j.at("tracklets")) {
      TraceTracklet tt;
      tt.id = detail::int_of(k.at("id"), 0, limits::kMaxTrackId, "id");
      tt.category = category_from_string(k.at("category").get<std::string>());
      tt.high = k.at("high").get<bool>();
      tt.confidence = finite(k.at("confidence"), "confidence");
      tt.predicted_box = detail::box_from_json(k.at("box"));
      const auto s = k.at("state").get<std::vector<double>>();
      tt.state = Eigen::Map<const Eigen::VectorXd>(s.data(), static_cast<Eigen::Index>(s.size()));
      const auto c = k.at("cov").get<std::vector<double>>();
      if (c.size() != s.size() * s.size()) throw std::runtime_error("cov size != state size squared");
      tt.covariance = Eigen::Map<const Eigen::MatrixXd>(c.data(), static_cast<Eigen::Index>(s.size()),
                                                        static_cast<Eigen::Index>(s.size()));
      t.tracklets.push_back(std::move(tt));
    }
    for (const auto& c : j.at("categories")) {
      CategoryTrace ct;
      ct.category = category_from_string(c.at("category").get<std::string>());
      ct.local = matrix_from(c.at("local"));
      ct.global = matrix_from(c.at("global"));
      t.categories.push_back(std::move(ct));
    }
    for (const auto& d : j.at("decisions")) {
      TraceDecision td;
      td.event = trace_event_from_string(d.at("event").get<std::string>());
      td.category = category_from_string(d.at("category").get<std::string>());
      td.track_id = detail::int_of(d.at("track"), 0, limits::kMaxTrackId, "track");
      td.other_id = detail::int_of(d.at("other"), -1, limits::kMaxTrackId, "other");
      td.detection = static_cast<int>(detail::int_of(d.at("det"), -1, INT32_MAX, "det"));
      td.position = finite(d.at("position"), "position");
      td.size = finite(d.at("size"), "size");
      t.decisions.push_back(td);
    }
    out.push_back(std::move(f));
  });
  return out;
}

}  // namespace mot3d::io
