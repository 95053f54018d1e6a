#include "mot3d/io/nuscenes_submission.hpp"

#include "mot3d/io/atomic_file.hpp"
#include "nuscenes_json.hpp"
#include "mot3d/strings.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace mot3d::io::nuscenes {

namespace {

using detail::RecordContext;

bool in_list(const std::vector<std::string>& list, std::string_view s) {
  for (const auto& x : list)
    if (x == s) return true;
  return false;
}

const std::vector<std::string>& attribute_names() {
  static const std::vector<std::string> names{"",
                                              "cycle.with_rider",
                                              "cycle.without_rider",
                                              "pedestrian.moving",
                                              "pedestrian.sitting_lying_down",
                                              "pedestrian.standing",
                                              "vehicle.moving",
                                              "vehicle.parked",
                                              "vehicle.stopped"};
  return names;
}

constexpr double kMaxCoordinate = 1e7;  // metres
constexpr double kMaxSpeed = 1e3;       // m/s

SubmissionBox read_box(simdjson::ondemand::object obj, const RecordContext& ctx, SubmissionKind kind,
                       const Token& key) {
  SubmissionBox b;
  const bool det = kind == SubmissionKind::Detection;
  detail::RequiredFields req = det ? detail::RequiredFields{"sample_token", "translation", "size", "rotation",
                                                             "velocity", "detection_name", "detection_score"}
                                   : detail::RequiredFields{"sample_token", "translation", "size", "rotation",
                                                             "velocity", "tracking_id", "tracking_name",
                                                             "tracking_score"};
  for (auto f : obj) {
    const std::string_view k = f.unescaped_key();
    req.saw(k);
    simdjson::ondemand::value v = f.value();
    if (k == "sample_token") {
      if (detail::read_token(v, ctx, k) != key) ctx.fail("'sample_token' differs from its key in 'results'");
    } else if (k == "translation") {
      b.translation = detail::read_numbers<3>(v, ctx, k, -kMaxCoordinate, kMaxCoordinate);
    } else if (k == "size") {
      b.size = detail::read_size(v, ctx, k);
    } else if (k == "rotation") {
      b.rotation = detail::read_quaternion(v, ctx, k);
    } else if (k == "velocity") {
      // The devkit accepts NaN velocities (written as NaN by numpy); JSON null stands for them here.
      simdjson::ondemand::array arr;
      if (v.get_array().get(arr)) ctx.fail("'velocity' must be an array of 2 numbers");
      std::size_t n = 0;
      for (auto e : arr) {
        simdjson::ondemand::value ev = e.value();
        if (n >= 2) ctx.fail("'velocity' must have 2 numbers");
        if (ev.is_null()) b.velocity[n++] = std::nan("");
        else b.velocity[n++] = detail::read_number(ev, ctx, k, -kMaxSpeed, kMaxSpeed);
      }
      if (n != 2) ctx.fail("'velocity' must have 2 numbers");
    } else if ((det && k == "detection_name") || (!det && k == "tracking_name")) {
      b.name = detail::read_string(v, ctx, k);
      if (!in_list(det ? detection_classes() : tracking_classes(), b.name))
        ctx.fail(std::string(k) + " " + quoted_value(b.name) + " is not a nuScenes " + (det ? "detection" : "tracking") + " class");
    } else if ((det && k == "detection_score") || (!det && k == "tracking_score")) {
      b.score = detail::read_number(v, ctx, k, -1e300, 1e300);
    } else if (!det && k == "tracking_id") {
      std::int64_t i = 0;
      if (v.get_int64().get(i) == simdjson::SUCCESS) b.tracking_id = std::to_string(i);
      else b.tracking_id = detail::read_string(v, ctx, k);
    } else if (det && k == "attribute_name") {
      b.attribute_name = detail::read_string(v, ctx, k);
      if (!in_list(attribute_names(), b.attribute_name)) ctx.fail("attribute_name " + quoted_value(b.attribute_name) + " is unknown");
    }
  }
  req.check(ctx);
  return b;
}

void append_number(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

void append_string(std::string& out, const std::string& s) {
  out += '"';
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += c;
    }
  }
  out += '"';
}

template <std::size_t N>
void append_array(std::string& out, const std::array<double, N>& a) {
  out += '[';
  for (std::size_t i = 0; i < N; ++i) {
    if (i) out += ',';
    append_number(out, a[i]);
  }
  out += ']';
}

}  // namespace

const std::vector<std::string>& tracking_classes() {
  static const std::vector<std::string> c{"bicycle", "bus", "car", "motorcycle", "pedestrian", "trailer", "truck"};
  return c;
}

const std::vector<std::string>& detection_classes() {
  static const std::vector<std::string> c{"car",        "truck",   "bus",     "trailer",    "construction_vehicle",
                                          "pedestrian", "motorcycle", "bicycle", "traffic_cone", "barrier"};
  return c;
}

std::string tracking_class_of_category(const std::string& c) {
  if (c == "vehicle.bicycle") return "bicycle";
  if (c == "vehicle.bus.bendy" || c == "vehicle.bus.rigid") return "bus";
  if (c == "vehicle.car") return "car";
  if (c == "vehicle.motorcycle") return "motorcycle";
  if (c == "human.pedestrian.adult" || c == "human.pedestrian.child" || c == "human.pedestrian.construction_worker" ||
      c == "human.pedestrian.police_officer")
    return "pedestrian";
  if (c == "vehicle.trailer") return "trailer";
  if (c == "vehicle.truck") return "truck";
  return "";
}

const std::vector<SubmissionBox>* Submission::find(const Token& sample) const {
  const auto it = index.find(sample);
  return it == index.end() ? nullptr : &boxes[static_cast<std::size_t>(it->second)];
}

void Submission::add_sample(const Token& sample, std::vector<SubmissionBox> b) {
  if (!index.emplace(sample, static_cast<int>(samples.size())).second)
    throw std::invalid_argument("sample " + sample.str() + " appears twice in the submission");
  samples.push_back(sample);
  boxes.push_back(std::move(b));
}

Submission read_submission(const std::string& path, SubmissionKind kind, int max_boxes_per_sample) {
  simdjson::padded_string text = detail::load_padded(path);
  const std::string_view view(text.data(), text.size());
  simdjson::ondemand::parser parser;
  Submission sub;
  sub.kind = kind;
  RecordContext ctx;
  ctx.path = path;
  ctx.line = 1;
  // Line of the parser's position, counted incrementally (positions only move forward).
  std::size_t counted_to = 0;
  auto where = [&](simdjson::ondemand::document& doc) {
    const char* loc = nullptr;
    if (doc.current_location().get(loc) != simdjson::SUCCESS) return;
    const std::size_t off = std::min(static_cast<std::size_t>(loc - text.data()), view.size());
    if (off <= counted_to) return;
    ctx.line += static_cast<std::size_t>(std::count(view.begin() + static_cast<std::ptrdiff_t>(counted_to),
                                                    view.begin() + static_cast<std::ptrdiff_t>(off), '\n'));
    counted_to = off;
  };
  simdjson::ondemand::document doc;
  if (auto err = parser.iterate(text).get(doc)) throw ParseError(path, 1, std::string("malformed JSON: ") + simdjson::error_message(err));
  bool have_meta = false, have_results = false;
  try {
    simdjson::ondemand::object top = doc.get_object();
    for (auto f : top) {
      const std::string_view k = f.unescaped_key();
      if (k == "meta") {
        have_meta = true;
        for (auto m : f.value().get_object()) {
          const std::string_view mk = m.unescaped_key();
          bool b = false;
          if (m.value().get_bool().get(b)) throw ParseError(path, 0, "meta." + std::string(mk) + " must be true or false");
          sub.meta.emplace_back(std::string(mk), b);
        }
      } else if (k == "results") {
        have_results = true;
        for (auto s : f.value().get_object()) {
          const std::string_view key = s.unescaped_key();
          where(doc);
          Token token;
          if (!parse_token(key, token) || !token.set)
            throw ParseError(path, ctx.line, "results key " + quoted_value(key) + " is not a sample token");
          std::vector<SubmissionBox> boxes;
          ctx.index = 0;
          for (auto e : s.value().get_array()) {
            where(doc);
            if (static_cast<int>(boxes.size()) >= max_boxes_per_sample)
              throw ParseError(path, ctx.line, "sample " + token.str() + " has more than " +
                                                   std::to_string(max_boxes_per_sample) + " boxes");
            simdjson::ondemand::object o;
            if (e.get_object().get(o)) throw ParseError(path, ctx.line, "sample " + token.str() + ": box is not an object");
            ctx.label = "sample " + token.str() + ": box " + std::to_string(ctx.index);
            boxes.push_back(read_box(o, ctx, kind, token));
            ++ctx.index;
          }
          if (sub.index.count(token)) throw ParseError(path, ctx.line, "sample " + token.str() + " appears twice in 'results'");
          sub.add_sample(token, std::move(boxes));
        }
      }
    }
  } catch (const simdjson::simdjson_error& e) {
    where(doc);
    throw ParseError(path, ctx.line, std::string("malformed JSON: ") + e.what());
  }
  if (!have_meta) throw ParseError(path, 0, "missing 'meta'");
  if (!have_results) throw ParseError(path, 0, "missing 'results'");
  return sub;
}

std::string tracking_submission_json(const Submission& sub) {
  std::unordered_map<std::string, const std::string*> class_of_id;
  std::string out;
  out += "{\"meta\":{";
  for (std::size_t i = 0; i < sub.meta.size(); ++i) {
    if (i) out += ',';
    append_string(out, sub.meta[i].first);
    out += sub.meta[i].second ? ":true" : ":false";
  }
  out += "},\"results\":{";
  for (std::size_t s = 0; s < sub.samples.size(); ++s) {
    const std::string token = sub.samples[s].str();
    const auto& boxes = sub.boxes[s];
    if (boxes.size() > 500) throw std::invalid_argument("sample " + token + " has more than 500 boxes");
    if (s) out += ',';
    append_string(out, token);
    out += ":[";
    for (std::size_t b = 0; b < boxes.size(); ++b) {
      const SubmissionBox& x = boxes[b];
      if (!in_list(tracking_classes(), x.name)) throw std::invalid_argument(quoted_value(x.name) + " is not a tracking class");
      if (!std::isfinite(x.score)) throw std::invalid_argument("track " + x.tracking_id + ": score is not finite");
      auto [it, fresh] = class_of_id.emplace(x.tracking_id, &x.name);
      if (!fresh && *it->second != x.name)
        throw std::invalid_argument("track " + x.tracking_id + " is both " + *it->second + " and " + x.name);
      if (b) out += ',';
      out += "{\"sample_token\":";
      append_string(out, token);
      out += ",\"translation\":";
      append_array(out, x.translation);
      out += ",\"size\":";
      append_array(out, x.size);
      out += ",\"rotation\":";
      append_array(out, x.rotation);
      out += ",\"velocity\":";
      append_array(out, x.velocity);
      out += ",\"tracking_id\":";
      append_string(out, x.tracking_id);
      out += ",\"tracking_name\":";
      append_string(out, x.name);
      out += ",\"tracking_score\":";
      append_number(out, x.score);
      out += '}';
    }
    out += ']';
  }
  out += "}}\n";
  return out;
}

void write_tracking_submission(const std::string& path, const Submission& sub) {
  write_file_atomic(path, tracking_submission_json(sub));
}

Submission read_submission(const std::string& path, SubmissionKind kind, const Database& db) {
  Submission sub = read_submission(path, kind);
  std::size_t missing = 0;
  const Token* first = nullptr;
  for (const Token& t : sub.samples)
    if (db.sample_index(t) < 0) {
      ++missing;
      if (!first) first = &t;
    }
  if (first)
    throw ParseError(path, 0, "sample " + first->str() + " is not in " + db.dataroot + "/" + db.version + " (" +
                                  std::to_string(missing) + " of the " + std::to_string(sub.samples.size()) +
                                  " samples of the submission are not)");
  return sub;
}

std::vector<int> submission_sample_indices(const Database& db, const Submission& submission) {
  std::vector<int> out;
  out.reserve(submission.samples.size());
  for (const Token& t : submission.samples) {
    const int i = db.sample_index(t);
    if (i < 0) throw std::invalid_argument("submission sample " + t.str() + " is not in the database");
    out.push_back(i);
  }
  return out;
}

}  // namespace mot3d::io::nuscenes
