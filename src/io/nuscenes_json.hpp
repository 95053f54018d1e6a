// Streaming access to nuScenes JSON files (private to src/io).
//
// A table is one JSON array of flat records. RecordStream reads the file in bounded
// chunks, cuts out one top-level record at a time and hands it to simdjson's On-Demand
// parser, so memory does not grow with the file size. Every error names the file, the
// line the record starts on and the record's position: "path:line: record N: message".
#pragma once

#include "mot3d/io/errors.hpp"
#include "mot3d/io/nuscenes_db.hpp"

#include <simdjson.h>

#include <cstdio>
#include <functional>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace mot3d::io::nuscenes::detail {

using simdjson::ondemand::object;
using simdjson::ondemand::value;

/// Where the record being parsed came from; builds the error messages.
struct RecordContext {
  std::string path;
  std::size_t line = 0;    ///< line of the record's opening brace (1-based)
  std::size_t index = 0;   ///< 0-based position in the array
  std::string label;       ///< names the record in messages; "record <index>" when empty
  [[noreturn]] void fail(const std::string& message) const;
};

/// Field readers with range checks; they throw ParseError through ctx.fail().
Token read_token(value v, const RecordContext& ctx, std::string_view field);
std::string read_string(value v, const RecordContext& ctx, std::string_view field);
double read_number(value v, const RecordContext& ctx, std::string_view field, double lo, double hi);
std::int64_t read_integer(value v, const RecordContext& ctx, std::string_view field, std::int64_t lo, std::int64_t hi);
bool read_bool(value v, const RecordContext& ctx, std::string_view field);
/// Exactly N numbers, each in [lo, hi].
template <std::size_t N>
std::array<double, N> read_numbers(value v, const RecordContext& ctx, std::string_view field, double lo, double hi);
/// A unit quaternion [w, x, y, z] (norm within 1e-2 of 1, as rounded files give it).
Quat read_quaternion(value v, const RecordContext& ctx, std::string_view field);
/// Size [w, l, h], each in (0, 100] metres.
Vec3 read_size(value v, const RecordContext& ctx, std::string_view field);

/// Tracks which of a record's required fields were seen.
class RequiredFields {
 public:
  RequiredFields(std::initializer_list<std::string_view> names) : names_(names), seen_(names.size(), 0) {}
  void saw(std::string_view key);
  void check(const RecordContext& ctx) const;  ///< fails naming the first missing field

 private:
  std::vector<std::string_view> names_;
  std::vector<char> seen_;
};

/// Calls `fn(record, ctx)` for every element of the top-level array in `path`.
/// Elements must be objects. Throws std::runtime_error if the file cannot be read.
void for_each_record(const std::string& path, const std::function<void(object&, const RecordContext&)>& fn);

/// Reads a whole (small or submission) file into simdjson's padded buffer.
simdjson::padded_string load_padded(const std::string& path);

/// Line (1-based) of byte `offset` in `text`.
std::size_t line_of(std::string_view text, std::size_t offset);

}  // namespace mot3d::io::nuscenes::detail
