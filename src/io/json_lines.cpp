#include "json_lines.hpp"

#include "mot3d/io/errors.hpp"
#include "text_fields.hpp"
#include "mot3d/strings.hpp"

#include <cstdint>
#include <stdexcept>

namespace mot3d::io::detail {

void for_each_json_line(const std::string& path, const std::string& format, int version,
                        const std::function<void(const nlohmann::json&)>& fn) {
  const std::string text = read_text_file(path);
  bool header = false;
  for_each_line(text, [&](std::size_t ln, std::string_view line) {
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(line);
    } catch (const std::exception& e) {
      throw ParseError(path, ln, "invalid JSON: " + bounded_message(e.what(), 2 * kQuotedValueMax));
    }
    try {
      if (!header) {
        if (!j.is_object() || j.value("format", "") != format)
          throw std::runtime_error("not a " + format + " file (missing header line)");
        const nlohmann::json& v = j.contains("version") ? j.at("version") : nlohmann::json();
        if (!v.is_number_integer() || v.get<long long>() != version)
          throw std::runtime_error(format + " version " + (v.is_null() ? std::string("(none)") : v.is_number() ? v.dump() : quoted_value(v.dump())) +
                                   " is not supported: this build reads version " + std::to_string(version) +
                                   " only (write the file again with this build)");
        header = true;
        return;
      }
      fn(j);
    } catch (const ParseError&) {
      throw;
    } catch (const std::exception& e) {
      throw ParseError(path, ln, e.what());
    }
  });
  if (!header) throw ParseError(path, 0, "empty file (no " + format + " header)");
}

std::int64_t int_of(const nlohmann::json& j, std::int64_t lo, std::int64_t hi, const char* what) {
  const std::string name = what ? "'" + std::string(what) + "' " : std::string();
  const auto out_of_range = [&](const std::string& v) {
    return std::runtime_error(what ? name + "= " + v + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]"
                                   : "integer " + v + " out of range");
  };
  std::int64_t v = 0;
  if (j.is_number_unsigned()) {
    const auto u = j.get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(hi)) throw out_of_range(std::to_string(u));
    v = static_cast<std::int64_t>(u);
  } else if (j.is_number_integer()) {
    v = j.get<std::int64_t>();
  } else {
    throw std::runtime_error(name + "expected an integer, got " + std::string(j.type_name()));
  }
  if (v < lo || v > hi) throw out_of_range(std::to_string(v));
  return v;
}

std::vector<std::int64_t> ints_of(const nlohmann::json& j) {
  if (!j.is_array()) throw std::runtime_error("expected an array of integers");
  std::vector<std::int64_t> out;
  out.reserve(j.size());
  for (const auto& e : j) out.push_back(int_of(e, INT64_MIN, INT64_MAX));
  return out;
}

nlohmann::json box_to_json(const Box3D& b) { return nlohmann::json::array({b.x, b.y, b.z, b.l, b.w, b.h, b.yaw}); }

Box3D box_from_json(const nlohmann::json& j) {
  if (!j.is_array() || j.size() != 7) throw std::runtime_error("box must be [x,y,z,l,w,h,yaw]");
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>(), j[3].get<double>(),
          j[4].get<double>(), j[5].get<double>(), j[6].get<double>()};
}

}  // namespace mot3d::io::detail
