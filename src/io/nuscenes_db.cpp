// Loader of the nuScenes tables. Tables are read in dependency order so that most
// references are resolved while streaming, naming the offending record's line.
#include "mot3d/io/nuscenes_db.hpp"

#include "nuscenes_json.hpp"
#include "mot3d/strings.hpp"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <limits>
#include <stdexcept>

namespace mot3d::io::nuscenes {

using detail::object;
using detail::RecordContext;
using detail::RequiredFields;

namespace {

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

constexpr double kMaxCoordinate = 1e7;  // metres; nuScenes maps are a few km across
constexpr std::int64_t kMaxTimestamp = std::numeric_limits<std::int64_t>::max() / 2;

using TokenIndex = std::unordered_map<Token, int, TokenHash>;

int lookup(const TokenIndex& index, const Token& t) {
  const auto it = index.find(t);
  return it == index.end() ? -1 : it->second;
}

void add_unique(TokenIndex& index, const Token& t, int i, const RecordContext& ctx, const char* table) {
  if (!t.set) ctx.fail("empty 'token'");
  if (!index.emplace(t, i).second) ctx.fail(std::string("duplicate ") + table + " token " + t.str());
}

struct Loader {
  std::string dir;
  Database& db;
  TokenIndex log_idx, scene_idx, category_idx, attribute_idx, instance_idx, calib_idx, keyframe_by_pose;
  std::unordered_map<std::string, int> visibility_idx;
  std::vector<int> calib_sensor;               // calibrated_sensor -> sensor
  std::vector<Vec3> calib_t;
  std::vector<Quat> calib_r;
  std::vector<std::string> sensor_channel;
  TokenIndex sensor_idx;
  std::vector<std::pair<Token, Token>> annotation_links;  // prev, next until resolved
  // Per instance, as instance.json gives them (unset / -1 when the field is absent).
  std::vector<std::pair<Token, Token>> instance_ends;      // first, last annotation
  std::vector<int> instance_count;                         // nbr_annotations

  std::string path(const char* table) const { return dir + "/" + table + ".json"; }

  void categories() {
    detail::for_each_record(path("category"), [&](object& o, const RecordContext& ctx) {
      Category c;
      RequiredFields req{"token", "name"};
      for (auto f : o) {
        const std::string_view k = f.unescaped_key();
        req.saw(k);
        if (k == "token") c.token = detail::read_token(f.value(), ctx, k);
        else if (k == "name") c.name = detail::read_string(f.value(), ctx, k);
        else if (k == "description") c.description = detail::read_string(f.value(), ctx, k);
        else if (k == "index") c.index = static_cast<int>(detail::read_integer(f.value(), ctx, k, 0, 1 << 20));
      }
      req.check(ctx);
      add_unique(category_idx, c.token, static_cast<int>(db.categories.size()), ctx, "category");
      db.categories.push_back(std::move(c));
    });
  }

  void attributes() {
    detail::for_each_record(path("attribute"), [&](object& o, const RecordContext& ctx) {
      Attribute a;
      RequiredFields req{"token", "name"};
      for (auto f : o) {
        const std::string_view k = f.unescaped_key();
        req.saw(k);
        if (k == "token") a.token = detail::read_token(f.value(), ctx, k);
        else if (k == "name") a.name = detail::read_string(f.value(), ctx, k);
        else if (k == "description") a.description = detail::read_string(f.value(), ctx, k);
      }
      req.check(ctx);
      add_unique(attribute_idx, a.token, static_cast<int>(db.attributes.size()), ctx, "attribute");
      db.attributes.push_back(std::move(a));
    });
  }

  void visibilities() {
    detail::for_each_record(path("visibility"), [&](object& o, const RecordContext& ctx) {
      Visibility v;
      RequiredFields req{"token", "level"};
      for (auto f : o) {
        const std::string_view k = f.unescaped_key();
        req.saw(k);
        if (k == "token") v.token = detail::read_string(f.value(), ctx, k);
        else if (k == "level") v.level = detail::read_string(f.value(), ctx, k);
        else if (k == "description") v.description = detail::read_string(f.value(), ctx, k);
      }
      req.check(ctx);
      if (!visibility_idx.emplace(v.token, static_cast<int>(db.visibilities.size())).second)
        ctx.fail("duplicate visibility token " + quoted_value(v.token));
      db.visibilities.push_back(std::move(v));
    });
  }

  void sensors() {
    detail::for_each_record(path("sensor"), [&](object& o, const RecordContext& ctx) {
      Token t;
      std::string channel;
      RequiredFields req{"token", "channel"};
      for (auto f : o) {
        const std::string_view k = f.unescaped_key();
        req.saw(k);
        if (k == "token") t = detail::read_token(f.value(), ctx, k);
        else if (k == "channel") channel = detail::read_string(f.value(), ctx, k);
      }
      req.check(ctx);
      add_unique(sensor_idx, t, static_cast<int>(sensor_channel.size()), ctx, "sensor");
      sensor_channel.push_back(std::move(channel));
    });
    detail::for_each_record(path("calibrated_sensor"), [&](object& o, const RecordContext& ctx) {
      Token t, sensor;
      Vec3 tr{};
      Quat rot{1, 0, 0, 0};
      RequiredFields req{"token", "sensor_token", "translation", "rotation"};
      for (auto f : o) {
        const std::string_view k = f.unescaped_key();
        req.saw(k);
        if (k == "token") t = detail::read_token(f.value(), ctx, k);
        else if (k == "sensor_token") sensor = detail::read_token(f.value(), ctx, k);
        else if (k == "translation") tr = detail::read_numbers<3>(f.value(), ctx, k, -100, 100);
        else if (k == "rotation") rot = detail::read_quaternion(f.value(), ctx, k);
      }
      req.check(ctx);
      const int s = lookup(sensor_idx, sensor);
      if (s < 0) ctx.fail("'sensor_token' " + sensor.str() + " is not in sensor.json");
      add_unique(calib_idx, t, static_cast<int>(calib_sensor.size()), ctx, "calibrated_sensor");
      calib_sensor.push_back(s);
      calib_t.push_back(tr);
      calib_r.push_back(rot);
    });
  }

  // Only the tokens: a scene's log must exist, as in the devkit's schema.
  void logs() {
    int n = 0;
    detail::for_each_record(path("log"), [&](object& o, const RecordContext& ctx) {
      Token t;
      RequiredFields req{"token"};
      for (auto f : o) {
        const std::string_view k = f.unescaped_key();
        req.saw(k);
        if (k == "token") t = detail::read_token(f.value(), ctx, k);
      }
      req.check(ctx);
      add_unique(log_idx, t, n++, ctx, "log");
    });
  }

  void scenes() {
    detail::for_each_record(path("scene"), [&](object& o, const RecordContext& ctx) {
      Scene s;
      RequiredFields req{"token", "log_token", "name", "first_sample_token", "last_sample_token", "nbr_samples"};
      for (auto f : o) {
        const std::string_view k = f.unescaped_key();
        req.saw(k);
        if (k == "token") s.token = detail::read_token(f.value(), ctx, k);
        else if (k == "log_token") s.log_token = detail::read_token(f.value(), ctx, k);
        else if (k == "name") s.name = detail::read_string(f.value(), ctx, k);
        else if (k == "description") s.description = detail::read_string(f.value(), ctx, k);
        else if (k == "first_sample_token") s.first_sample = detail::read_token(f.value(), ctx, k);
        else if (k == "last_sample_token") s.last_sample = detail::read_token(f.value(), ctx, k);
        else if (k == "nbr_samples") s.nbr_samples = static_cast<int>(detail::read_integer(f.value(), ctx, k, 1, 100000));
      }
      req.check(ctx);
      if (lookup(log_idx, s.log_token) < 0) ctx.fail("'log_token' " + s.log_token.str() + " is not in log.json");
      add_unique(scene_idx, s.token, static_cast<int>(db.scenes.size()), ctx, "scene");
      db.scenes.push_back(std::move(s));
    });
  }

  void samples() {
    detail::for_each_record(path("sample"), [&](object& o, const RecordContext& ctx) {
      Sample s;
      RequiredFields req{"token", "timestamp", "prev", "next", "scene_token"};
      for (auto f : o) {
        const std::string_view k = f.unescaped_key();
        req.saw(k);
        if (k == "token") s.token = detail::read_token(f.value(), ctx, k);
        else if (k == "timestamp") s.timestamp_us = detail::read_integer(f.value(), ctx, k, 0, kMaxTimestamp);
        else if (k == "prev") s.prev = detail::read_token(f.value(), ctx, k);
        else if (k == "next") s.next = detail::read_token(f.value(), ctx, k);
        else if (k == "scene_token") s.scene_token = detail::read_token(f.value(), ctx, k);
      }
      req.check(ctx);
      s.scene = lookup(scene_idx, s.scene_token);
      if (s.scene < 0) ctx.fail("'scene_token' " + s.scene_token.str() + " is not in scene.json");
      add_unique(db.sample_by_token, s.token, static_cast<int>(db.samples.size()), ctx, "sample");
      db.samples.push_back(std::move(s));
    });
  }

  // Only LIDAR_TOP keyframes are kept; their ego poses are picked up afterwards.
  void sample_data() {
    detail::for_each_record(path("sample_data"), [&](object& o, const RecordContext& ctx) {
      LidarKeyframe kf;
      Token pose, calib;
      bool key = false;
      RequiredFields req{"token", "sample_token", "ego_pose_token", "calibrated_sensor_token", "timestamp",
                         "is_key_frame", "filename"};
      for (auto f : o) {
        const std::string_view k = f.unescaped_key();
        req.saw(k);
        if (k == "token") kf.token = detail::read_token(f.value(), ctx, k);
        else if (k == "sample_token") kf.sample_token = detail::read_token(f.value(), ctx, k);
        else if (k == "ego_pose_token") pose = detail::read_token(f.value(), ctx, k);
        else if (k == "calibrated_sensor_token") calib = detail::read_token(f.value(), ctx, k);
        else if (k == "timestamp") kf.timestamp_us = detail::read_integer(f.value(), ctx, k, 0, kMaxTimestamp);
        else if (k == "is_key_frame") key = detail::read_bool(f.value(), ctx, k);
        else if (k == "filename") kf.filename = detail::read_string(f.value(), ctx, k);
      }
      req.check(ctx);
      const int c = lookup(calib_idx, calib);
      if (c < 0) ctx.fail("'calibrated_sensor_token' " + calib.str() + " is not in calibrated_sensor.json");
      // Every record, sweep or keyframe, belongs to a sample; sweeps are not read further.
      kf.sample = lookup(db.sample_by_token, kf.sample_token);
      if (kf.sample < 0) ctx.fail("'sample_token' " + kf.sample_token.str() + " is not in sample.json");
      if (!key || sensor_channel[static_cast<std::size_t>(calib_sensor[static_cast<std::size_t>(c)])] != "LIDAR_TOP")
        return;
      Sample& s = db.samples[static_cast<std::size_t>(kf.sample)];
      if (s.lidar_top >= 0) ctx.fail("sample " + s.token.str() + " has a second LIDAR_TOP keyframe");
      kf.sensor_translation = calib_t[static_cast<std::size_t>(c)];
      kf.sensor_rotation = calib_r[static_cast<std::size_t>(c)];
      s.lidar_top = static_cast<int>(db.keyframes.size());
      if (!keyframe_by_pose.emplace(pose, s.lidar_top).second)
        ctx.fail("ego pose " + pose.str() + " is shared by two LIDAR_TOP keyframes");
      db.keyframes.push_back(std::move(kf));
    });
    for (const Sample& s : db.samples)
      if (s.lidar_top < 0)
        throw ParseError(path("sample_data"), 0, "sample " + s.token.str() + " has no LIDAR_TOP keyframe");
  }

  void ego_poses() {
    std::vector<char> found(db.keyframes.size(), 0);
    detail::for_each_record(path("ego_pose"), [&](object& o, const RecordContext& ctx) {
      Token t;
      Vec3 tr{};
      Quat rot{1, 0, 0, 0};
      RequiredFields req{"token", "translation", "rotation"};
      for (auto f : o) {
        const std::string_view k = f.unescaped_key();
        req.saw(k);
        if (k == "token") t = detail::read_token(f.value(), ctx, k);
        else if (k == "translation") tr = detail::read_numbers<3>(f.value(), ctx, k, -kMaxCoordinate, kMaxCoordinate);
        else if (k == "rotation") rot = detail::read_quaternion(f.value(), ctx, k);
      }
      req.check(ctx);
      const int kf = lookup(keyframe_by_pose, t);
      if (kf < 0) return;
      db.keyframes[static_cast<std::size_t>(kf)].ego_translation = tr;
      db.keyframes[static_cast<std::size_t>(kf)].ego_rotation = rot;
      found[static_cast<std::size_t>(kf)] = 1;
    });
    for (const auto& [token, kf] : keyframe_by_pose)
      if (!found[static_cast<std::size_t>(kf)])
        throw ParseError(path("ego_pose"), 0, "ego pose " + token.str() + " of LIDAR_TOP keyframe " +
                                                  db.keyframes[static_cast<std::size_t>(kf)].token.str() + " is missing");
  }

  void instances() {
    detail::for_each_record(path("instance"), [&](object& o, const RecordContext& ctx) {
      Instance in;
      Token first, last;
      int count = -1;
      RequiredFields req{"token", "category_token"};
      for (auto f : o) {
        const std::string_view k = f.unescaped_key();
        req.saw(k);
        if (k == "token") in.token = detail::read_token(f.value(), ctx, k);
        else if (k == "category_token") in.category_token = detail::read_token(f.value(), ctx, k);
        else if (k == "nbr_annotations") count = static_cast<int>(detail::read_integer(f.value(), ctx, k, 0, 1 << 24));
        else if (k == "first_annotation_token") first = detail::read_token(f.value(), ctx, k);
        else if (k == "last_annotation_token") last = detail::read_token(f.value(), ctx, k);
      }
      in.nbr_annotations = std::max(count, 0);
      instance_ends.emplace_back(first, last);
      instance_count.push_back(count);
      req.check(ctx);
      in.category = lookup(category_idx, in.category_token);
      if (in.category < 0) ctx.fail("'category_token' " + in.category_token.str() + " is not in category.json");
      add_unique(instance_idx, in.token, static_cast<int>(db.instances.size()), ctx, "instance");
      db.instances.push_back(in);
    });
  }

  void annotations() {
    std::error_code ec;
    const auto bytes = std::filesystem::file_size(path("sample_annotation"), ec);
    if (!ec) {  // compact records are ~250 bytes: reserving for that avoids regrowth
      const std::size_t guess = static_cast<std::size_t>(bytes / 250);
      db.annotations.reserve(guess);
      annotation_links.reserve(guess);
      db.annotation_by_token.reserve(guess);
      db.annotation_attributes.reserve(guess);
    }
    detail::for_each_record(path("sample_annotation"), [&](object& o, const RecordContext& ctx) {
      Annotation a;
      Token prev, next;
      std::string visibility;
      RequiredFields req{"token", "sample_token", "instance_token", "translation", "size", "rotation",
                         "num_lidar_pts", "num_radar_pts"};
      a.attributes_begin = static_cast<std::uint32_t>(db.annotation_attributes.size());
      for (auto f : o) {
        const std::string_view k = f.unescaped_key();
        req.saw(k);
        if (k == "token") a.token = detail::read_token(f.value(), ctx, k);
        else if (k == "sample_token") a.sample_token = detail::read_token(f.value(), ctx, k);
        else if (k == "instance_token") a.instance_token = detail::read_token(f.value(), ctx, k);
        else if (k == "visibility_token") visibility = detail::read_string(f.value(), ctx, k);
        else if (k == "translation") a.translation = detail::read_numbers<3>(f.value(), ctx, k, -kMaxCoordinate, kMaxCoordinate);
        else if (k == "size") a.size = detail::read_size(f.value(), ctx, k);
        else if (k == "rotation") a.rotation = detail::read_quaternion(f.value(), ctx, k);
        else if (k == "prev") prev = detail::read_token(f.value(), ctx, k);
        else if (k == "next") next = detail::read_token(f.value(), ctx, k);
        else if (k == "num_lidar_pts") a.num_lidar_pts = static_cast<int>(detail::read_integer(f.value(), ctx, k, 0, 1 << 30));
        else if (k == "num_radar_pts") a.num_radar_pts = static_cast<int>(detail::read_integer(f.value(), ctx, k, 0, 1 << 30));
        else if (k == "attribute_tokens") {
          simdjson::ondemand::array arr;
          if (f.value().get_array().get(arr)) ctx.fail("'attribute_tokens' must be an array");
          for (auto e : arr) {
            const Token t = detail::read_token(e.value(), ctx, k);
            const int ai = lookup(attribute_idx, t);
            if (ai < 0) ctx.fail("attribute " + t.str() + " is not in attribute.json");
            if (a.attributes_count == 255) ctx.fail("too many attributes");
            db.annotation_attributes.push_back(ai);
            ++a.attributes_count;
          }
        }
      }
      req.check(ctx);
      a.sample = lookup(db.sample_by_token, a.sample_token);
      if (a.sample < 0) ctx.fail("'sample_token' " + a.sample_token.str() + " is not in sample.json");
      a.instance = lookup(instance_idx, a.instance_token);
      if (a.instance < 0) ctx.fail("'instance_token' " + a.instance_token.str() + " is not in instance.json");
      a.category = db.instances[static_cast<std::size_t>(a.instance)].category;
      if (!visibility.empty()) {
        const auto it = visibility_idx.find(visibility);
        if (it == visibility_idx.end()) ctx.fail("'visibility_token' " + quoted_value(visibility) + " is not in visibility.json");
        a.visibility = it->second;
      }
      const int i = static_cast<int>(db.annotations.size());
      add_unique(db.annotation_by_token, a.token, i, ctx, "sample_annotation");
      db.samples[static_cast<std::size_t>(a.sample)].annotations.push_back(i);
      annotation_links.emplace_back(prev, next);
      db.annotations.push_back(a);
    });
    const std::string p = path("sample_annotation");
    for (std::size_t i = 0; i < db.annotations.size(); ++i) {
      Annotation& a = db.annotations[i];
      const auto& [prev, next] = annotation_links[i];
      if (prev.set && (a.prev = db.annotation_index(prev)) < 0)
        throw ParseError(p, 0, "sample_annotation " + a.token.str() + ": 'prev' " + prev.str() + " does not exist");
      if (next.set && (a.next = db.annotation_index(next)) < 0)
        throw ParseError(p, 0, "sample_annotation " + a.token.str() + ": 'next' " + next.str() + " does not exist");
    }
    annotation_links = {};
  }

  // Each instance's annotations form one chain: prev and next agree both ways, stay within
  // the instance and its scene, move forward in time, do not loop, and match the instance's
  // first/last_annotation_token and nbr_annotations where instance.json gives them.
  void annotation_chains() {
    const std::string p = path("sample_annotation");
    auto name = [&](int i) { return "sample_annotation " + db.annotations[static_cast<std::size_t>(i)].token.str(); };
    const auto& A = db.annotations;
    for (std::size_t i = 0; i < A.size(); ++i) {
      const Annotation& a = A[i];
      if (a.next < 0) continue;
      const Annotation& n = A[static_cast<std::size_t>(a.next)];
      if (n.prev != static_cast<int>(i))
        throw ParseError(p, 0, name(static_cast<int>(i)) + ": its 'next' " + n.token.str() + " has 'prev' " +
                                   (n.prev < 0 ? std::string("\"\"") : A[static_cast<std::size_t>(n.prev)].token.str()));
      if (n.instance != a.instance)
        throw ParseError(p, 0, name(static_cast<int>(i)) + ": its 'next' " + n.token.str() + " is of another instance");
      const Sample& s = db.samples[static_cast<std::size_t>(a.sample)];
      const Sample& t = db.samples[static_cast<std::size_t>(n.sample)];
      if (t.scene != s.scene || t.timestamp_us <= s.timestamp_us)
        throw ParseError(p, 0, name(static_cast<int>(i)) + ": its 'next' " + n.token.str() +
                                   " is not in a later sample of the same scene");
    }
    for (std::size_t i = 0; i < A.size(); ++i)
      if (A[i].prev >= 0 && A[static_cast<std::size_t>(A[i].prev)].next != static_cast<int>(i))
        throw ParseError(p, 0, name(static_cast<int>(i)) + ": its 'prev' " + A[static_cast<std::size_t>(A[i].prev)].token.str() +
                                   " does not name it as 'next'");
    // Links agree both ways and time increases along them, so no chain loops; count and
    // ends per instance.
    std::vector<int> count(db.instances.size(), 0), heads(db.instances.size(), 0);
    std::vector<int> first(db.instances.size(), -1), last(db.instances.size(), -1);
    for (std::size_t i = 0; i < A.size(); ++i) {
      const auto in = static_cast<std::size_t>(A[i].instance);
      ++count[in];
      if (A[i].prev < 0) ++heads[in], first[in] = static_cast<int>(i);
      if (A[i].next < 0) last[in] = static_cast<int>(i);
    }
    const std::string ip = path("instance");
    for (std::size_t k = 0; k < db.instances.size(); ++k) {
      const std::string who = "instance " + db.instances[k].token.str();
      if (heads[k] > 1)
        throw ParseError(ip, 0, who + ": its annotations form " + std::to_string(heads[k]) + " chains, not one");
      if (instance_count[k] >= 0 && instance_count[k] != count[k])
        throw ParseError(ip, 0, who + ": nbr_annotations is " + std::to_string(instance_count[k]) + " but " +
                                    std::to_string(count[k]) + " annotations name it");
      const auto& [want_first, want_last] = instance_ends[k];
      auto token_of = [&](int i) { return i < 0 ? Token{} : A[static_cast<std::size_t>(i)].token; };
      if (want_first.set && want_first != token_of(first[k]))
        throw ParseError(ip, 0, who + ": first_annotation_token " + want_first.str() + " is not the first of its chain");
      if (want_last.set && want_last != token_of(last[k]))
        throw ParseError(ip, 0, who + ": last_annotation_token " + want_last.str() + " is not the last of its chain");
    }
    instance_ends = {};
    instance_count = {};
  }

  // Scene order: first_sample_token -> next -> ... -> last_sample_token. The whole chain is
  // checked: 'prev' and 'next' agree both ways, the first sample has no 'prev' and the last no
  // 'next', no sample is visited twice, nbr_samples is the chain's length, and every sample
  // of sample.json lies on its own scene's chain.
  void scene_chains() {
    const std::string p = path("scene");
    std::vector<char> on_chain(db.samples.size(), 0);
    for (Scene& s : db.scenes) {
      const std::string who = "scene " + quoted_value(s.name);
      int cur = db.sample_index(s.first_sample);
      if (cur < 0) throw ParseError(p, 0, who + ": first sample " + s.first_sample.str() + " does not exist");
      if (db.samples[static_cast<std::size_t>(cur)].prev.set)
        throw ParseError(p, 0, who + ": first sample " + s.first_sample.str() + " has a 'prev' (" +
                                   db.samples[static_cast<std::size_t>(cur)].prev.str() + ")");
      for (;;) {
        const Sample& smp = db.samples[static_cast<std::size_t>(cur)];
        if (&db.scenes[static_cast<std::size_t>(smp.scene)] != &s)
          throw ParseError(p, 0, who + ": sample " + smp.token.str() + " belongs to another scene");
        if (on_chain[static_cast<std::size_t>(cur)])
          throw ParseError(p, 0, who + ": the sample chain loops back to " + smp.token.str());
        on_chain[static_cast<std::size_t>(cur)] = 1;
        s.samples.push_back(cur);
        if (smp.token == s.last_sample) {
          if (smp.next.set)
            throw ParseError(p, 0, who + ": last sample " + smp.token.str() + " has a 'next' (" + smp.next.str() + ")");
          break;
        }
        if (!smp.next.set)
          throw ParseError(p, 0, who + ": sample chain ends before last_sample_token " + s.last_sample.str());
        const int nxt = db.sample_index(smp.next);
        if (nxt < 0) throw ParseError(p, 0, who + ": 'next' sample " + smp.next.str() + " does not exist");
        const Sample& after = db.samples[static_cast<std::size_t>(nxt)];
        if (after.prev != smp.token)
          throw ParseError(p, 0, who + ": sample " + after.token.str() + " follows " + smp.token.str() + " but its 'prev' is " +
                                     (after.prev.set ? after.prev.str() : std::string("\"\"")));
        if (after.timestamp_us <= smp.timestamp_us)
          throw ParseError(p, 0, who + ": sample " + smp.next.str() + " is not later than its 'prev'");
        cur = nxt;
      }
      if (static_cast<int>(s.samples.size()) != s.nbr_samples)
        throw ParseError(p, 0, who + ": nbr_samples is " + std::to_string(s.nbr_samples) + " but the chain has " +
                                   std::to_string(s.samples.size()) + " samples");
    }
    for (std::size_t i = 0; i < db.samples.size(); ++i)
      if (!on_chain[i])
        throw ParseError(path("sample"), 0, "sample " + db.samples[i].token.str() + " of scene " +
                                                quoted_value(db.scenes[static_cast<std::size_t>(db.samples[i].scene)].name) +
                                                " is not on the scene's chain from first_sample_token to last_sample_token");
  }
};

}  // namespace

std::string Token::str() const {
  if (!set) return "";
  static const char* hex = "0123456789abcdef";
  std::string s(32, '0');
  for (std::size_t i = 0; i < 16; ++i) {
    s[2 * i] = hex[bytes[i] >> 4];
    s[2 * i + 1] = hex[bytes[i] & 15];
  }
  return s;
}

bool parse_token(std::string_view text, Token& out) {
  out = Token{};
  if (text.empty()) return true;
  if (text.size() != 32) return false;
  for (std::size_t i = 0; i < 16; ++i) {
    const int hi = hex_digit(text[2 * i]), lo = hex_digit(text[2 * i + 1]);
    if (hi < 0 || lo < 0) return false;
    out.bytes[i] = static_cast<std::uint8_t>(hi * 16 + lo);
  }
  out.set = true;
  return true;
}

std::size_t TokenHash::operator()(const Token& t) const noexcept {
  std::uint64_t a = 0, b = 0;
  std::memcpy(&a, t.bytes.data(), 8);
  std::memcpy(&b, t.bytes.data() + 8, 8);
  return static_cast<std::size_t>(a ^ (b * 0x9E3779B97F4A7C15ull));  // tokens are random hex already
}

int Database::sample_index(const Token& t) const { return lookup(sample_by_token, t); }

int Database::sample_index(std::string_view token) const {
  Token t;
  if (!parse_token(token, t) || !t.set) return -1;
  return sample_index(t);
}

int Database::annotation_index(const Token& t) const { return lookup(annotation_by_token, t); }

int Database::scene_index_by_name(const std::string& name) const {
  for (std::size_t i = 0; i < scenes.size(); ++i)
    if (scenes[i].name == name) return static_cast<int>(i);
  return -1;
}

const Category* Database::category_of(const Annotation& a) const {
  return a.category < 0 ? nullptr : &categories[static_cast<std::size_t>(a.category)];
}

Database load_database(const std::string& dataroot, const std::string& version) {
  const std::string dir = dataroot + "/" + version;
  if (!std::filesystem::is_directory(dir)) throw std::runtime_error(dir + ": no such database folder");
  Database db;
  db.dataroot = dataroot;
  db.version = version;
  Loader l{dir, db, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}};
  l.categories();
  l.attributes();
  l.visibilities();
  l.sensors();
  l.logs();
  l.scenes();
  l.samples();
  l.sample_data();
  l.ego_poses();
  l.instances();
  l.annotations();
  l.scene_chains();
  l.annotation_chains();
  return db;
}

std::vector<int> scenes_by_name(const Database& db, const std::vector<std::string>& names) {
  std::vector<int> out;
  for (const auto& n : names) {
    const int i = db.scene_index_by_name(n);
    if (i < 0) throw std::invalid_argument("scene " + quoted_value(n) + " is not in " + db.dataroot + "/" + db.version + "/scene.json");
    out.push_back(i);
  }
  return out;
}

std::vector<int> select_scenes(const Database& db, const std::vector<std::string>& names, const std::string& split) {
  if (!names.empty() && !split.empty()) throw std::invalid_argument("a scene list and a split exclude each other");
  if (!names.empty()) return scenes_by_name(db, names);
  if (!split.empty()) return scenes_by_name(db, read_split(db.dataroot, db.version, split));
  std::vector<int> all(db.scenes.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  return all;
}

std::vector<std::string> read_split(const std::string& dataroot, const std::string& version, const std::string& name) {
  const std::string p = dataroot + "/" + version + "/splits.json";
  if (!std::filesystem::exists(p))
    throw std::runtime_error(p + ": no split file (a JSON object {\"" + name + "\": [scene names]})");
  simdjson::padded_string text = detail::load_padded(p);
  simdjson::ondemand::parser parser;
  std::vector<std::string> out;
  try {
    auto doc = parser.iterate(text);
    simdjson::ondemand::object obj = doc.get_object();
    bool found = false;
    for (auto f : obj) {
      const std::string_view k = f.unescaped_key();
      if (k != name) continue;
      found = true;
      for (auto e : f.value().get_array()) out.emplace_back(std::string_view(e.get_string()));
    }
    if (!found) throw ParseError(p, 0, "no split named " + quoted_value(name));
  } catch (const simdjson::simdjson_error& e) {
    throw ParseError(p, 0, std::string("malformed split file: ") + e.what());
  }
  return out;
}

}  // namespace mot3d::io::nuscenes
