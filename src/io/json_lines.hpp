// Shared by the JSON-lines formats (state export, association trace): a header line
// naming the format, then one JSON object per line; errors name the file and line.
#pragma once

#include "mot3d/types.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <vector>
#include <string>

namespace mot3d::io::detail {

/// Calls fn for every line after the header {"format": format, "version": version}. Any
/// exception thrown by fn becomes ParseError(path, line, what); a missing header or another
/// version is an error too.
void for_each_json_line(const std::string& path, const std::string& format, int version,
                        const std::function<void(const nlohmann::json&)>& fn);

/// An integer in [lo, hi]; a float, string or out-of-range value throws (no narrowing cast).
/// An integer in [lo, hi]; `what` names it in the message ("'frame' = -1 is outside [0, 1000000]").
std::int64_t int_of(const nlohmann::json& j, std::int64_t lo, std::int64_t hi, const char* what = nullptr);
inline int int32_of(const nlohmann::json& j) { return static_cast<int>(int_of(j, -2147483647 - 1, 2147483647)); }
std::vector<std::int64_t> ints_of(const nlohmann::json& j);

/// [x, y, z, l, w, h, yaw]
nlohmann::json box_to_json(const Box3D& b);
Box3D box_from_json(const nlohmann::json& j);

}  // namespace mot3d::io::detail
