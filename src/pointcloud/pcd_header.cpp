#include "pcd_header.hpp"

#include "mot3d/io/errors.hpp"
#include "mot3d/io/limits.hpp"
#include "mot3d/strings.hpp"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <fstream>
#include <set>
#include <vector>

namespace mot3d::pointcloud::detail {

using io::ParseError;
namespace limits = io::limits;

namespace {

// A PCD header is a dozen short lines; 64 KiB allows long FIELDS lists and comments.
constexpr std::size_t kMaxHeaderBytes = 64 * 1024;
constexpr std::size_t kMaxFields = 1024;
constexpr std::uint64_t kMaxCount = 1 << 16;

// PCL's header reader trims every line (boost::trim: the C locale's isspace) and then splits
// it at ' ', '\t' and '\r'; the checks here read lines the same way.
std::string pcl_trimmed(const std::string& line) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r'; };
  std::size_t b = 0, e = line.size();
  while (b < e && blank(line[b])) ++b;
  while (e > b && blank(line[e - 1])) --e;
  return line.substr(b, e - b);
}

std::vector<std::string> words(const std::string& line) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
    if (j > i) out.push_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

std::uint64_t unsigned_value(const std::string& w, std::uint64_t max, const std::string& path, std::size_t ln,
                             const std::string& key) {
  std::uint64_t v = 0;
  const auto r = std::from_chars(w.data(), w.data() + w.size(), v);
  if (w.empty() || r.ptr != w.data() + w.size() || r.ec != std::errc())
    throw ParseError(path, ln, key + ": " + quoted_value(w) + " is not a non-negative integer");
  if (v > max) throw ParseError(path, ln, key + ": " + w + " is more than " + std::to_string(max));
  return v;
}

// PCL's reader does not stop at the DATA line: it goes on skipping empty and '#' lines and
// applies the next line as a header line when it starts with a header keyword (even DATA,
// which moves the data offset). Binary data that reads like that made PCL crash (found by
// fuzzing), so it is refused here and PCL only ever sees the header checked above.
void refuse_header_like_data(const std::string& bytes, std::size_t pos, std::uint64_t file_size,
                             const std::string& path, std::size_t data_line) {
  static const char* const kKeywords[] = {"VERSION", "FIELDS", "COLUMNS", "SIZE", "TYPE", "COUNT",
                                          "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
  std::size_t ln = data_line;
  while (pos < bytes.size()) {
    ++ln;
    const std::size_t end = std::min(bytes.find('\n', pos), bytes.size());
    if (end == pos) {  // empty line: PCL skips it
      pos = end + 1;
      continue;
    }
    const std::string line = pcl_trimmed(bytes.substr(pos, end - pos));
    if (line.empty()) return;  // PCL stops at a line left empty by its trim
    if (line[0] == '#') {
      if (end == bytes.size() && end < file_size)
        throw ParseError(path, ln, "data after the DATA line starts with comment lines longer than the header limit");
      pos = end + 1;
      continue;
    }
    for (const char* k : kKeywords)
      if (line.compare(0, std::strlen(k), k) == 0)
        throw ParseError(path, ln, std::string("data after the DATA line starts like a header line ('") + k +
                                       "'), which PCL would read as one");
    return;  // PCL stops here: the data begins where the header said
  }
}

}  // namespace

PcdLayout check_pcd_header(const std::string& bytes, std::uint64_t file_size, const std::string& path) {
  std::vector<std::string> fields, sizes, types, counts;
  bool have_version = false, have_width = false, have_height = false, have_points = false, have_data = false;
  std::uint64_t width = 0, height = 0;
  PcdLayout out;
  std::set<std::string> seen;
  std::size_t pos = 0, ln = 0, fields_line = 0;
  while (!have_data) {
    const std::size_t end = bytes.find('\n', pos);
    if (end == std::string::npos)
      throw ParseError(path, 0, pos >= kMaxHeaderBytes ? "PCD header longer than 64 KiB"
                                                        : "not a PCD file: header ends before its DATA line");
    ++ln;
    std::string line = bytes.substr(pos, end - pos);
    pos = end + 1;
    if (line.empty()) continue;  // PCL skips empty lines
    if (line.find('\0') != std::string::npos) throw ParseError(path, ln, "not a PCD file: NUL byte in the header");
    // PCL trims each header line and ends its header at one left empty, so a line of blanks
    // would leave it with half a header (found by fuzzing: a crash).
    line = pcl_trimmed(line);
    if (line.empty()) throw ParseError(path, ln, "PCD header line of only blanks (PCL would end the header there)");
    const auto w = words(line);
    if (w[0][0] == '#') continue;
    const std::string& key = w[0];
    const std::vector<std::string> rest(w.begin() + 1, w.end());
    // PCL appends a repeated FIELDS line to the first one (found by fuzzing): one of each.
    if (!seen.insert(key).second) throw ParseError(path, ln, key.substr(0, 40) + " given twice");
    auto one = [&](std::uint64_t max) {
      if (rest.size() != 1) throw ParseError(path, ln, key + ": expected one value");
      return unsigned_value(rest[0], max, path, ln, key);
    };
    if (key == "VERSION") {
      // PCL reads older versions by other rules (a VERSION 0 file crashed it in fuzzing).
      if (rest.size() != 1 || (rest[0] != "0.7" && rest[0] != ".7"))
        throw ParseError(path, ln, "VERSION must be 0.7 (the only PCD version read)");
      have_version = true;
    } else if (key == "FIELDS") {
      fields = rest;
      fields_line = ln;
      for (const auto& f : fields)
        if (f.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_") != std::string::npos)
          throw ParseError(path, ln, "FIELDS: name " + quoted_value(f) + " is not [A-Za-z0-9_]+");
    } else if (key == "SIZE") {
      sizes = rest;
    } else if (key == "TYPE") {
      types = rest;
    } else if (key == "COUNT") {
      counts = rest;
    } else if (key == "WIDTH") {
      width = one(limits::kMaxCloudPoints);
      have_width = true;
    } else if (key == "HEIGHT") {
      height = one(limits::kMaxCloudPoints);
      have_height = true;
    } else if (key == "VIEWPOINT") {
      if (rest.size() != 7) throw ParseError(path, ln, "VIEWPOINT: expected 7 values (tx ty tz qw qx qy qz)");
    } else if (key == "POINTS") {
      out.points = one(limits::kMaxCloudPoints);
      have_points = true;
    } else if (key == "DATA") {
      if (rest.size() != 1 || (rest[0] != "ascii" && rest[0] != "binary" && rest[0] != "binary_compressed"))
        throw ParseError(path, ln, "DATA must be ascii, binary or binary_compressed");
      out.data = rest[0];
      have_data = true;
    } else {
      throw ParseError(path, ln, "not a PCD header line: unknown keyword " + quoted_value(key));
    }
  }
  out.data_offset = pos;
  const std::size_t data_line = ln;
  if (!have_version) throw ParseError(path, 0, "PCD header has no VERSION line");
  if (fields.empty()) throw ParseError(path, 0, "PCD header has no FIELDS line");
  if (fields.size() > kMaxFields) throw ParseError(path, fields_line, "more than 1024 FIELDS");
  if (sizes.size() != fields.size() || types.size() != fields.size() ||
      (!counts.empty() && counts.size() != fields.size()))
    throw ParseError(path, fields_line, "FIELDS, SIZE, TYPE and COUNT must list the same number of entries (" +
                                            std::to_string(fields.size()) + " fields, " +
                                            std::to_string(sizes.size()) + " sizes, " +
                                            std::to_string(types.size()) + " types, " +
                                            std::to_string(counts.size()) + " counts)");
  // Refused here rather than after PCL read the file: without x it allocated garbage sizes
  // (found by fuzzing).
  for (const char* axis : {"x", "y", "z"})
    if (std::find(fields.begin(), fields.end(), axis) == fields.end())
      throw ParseError(path, fields_line, std::string("FIELDS has no '") + axis + "' (x, y and z are needed)");
  if (!have_width || !have_height || !have_points)
    throw ParseError(path, 0, "PCD header needs WIDTH, HEIGHT and POINTS");
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const std::uint64_t size = unsigned_value(sizes[i], 8, path, fields_line, "SIZE");
    const std::string& t = types[i];
    const bool ok = (t == "F" && (size == 4 || size == 8)) ||
                    ((t == "I" || t == "U") && (size == 1 || size == 2 || size == 4));
    if (!ok)
      throw ParseError(path, fields_line, "field " + quoted_value(fields[i]) + ": SIZE " + sizes[i] +
                                              " does not match TYPE " + t.substr(0, 8) +
                                              " (F: 4 or 8 bytes, I/U: 1, 2 or 4)");
    const std::uint64_t count = counts.empty() ? 1 : unsigned_value(counts[i], kMaxCount, path, fields_line, "COUNT");
    if (count == 0) throw ParseError(path, fields_line, "field " + quoted_value(fields[i]) + ": COUNT 0");
    out.point_step += size * count;
    out.values_per_point += count;
  }
  if (width * height != out.points)
    throw ParseError(path, 0, "WIDTH x HEIGHT (" + std::to_string(width) + " x " + std::to_string(height) +
                                  ") differs from POINTS " + std::to_string(out.points));
  const std::uint64_t payload = out.points * out.point_step;  // < 2^27 * 2^40: no overflow
  const std::uint64_t avail = file_size > out.data_offset ? file_size - out.data_offset : 0;
  if (out.data == "binary") {
    if (avail < payload)
      throw ParseError(path, 0, "truncated: binary PCD data is " + std::to_string(avail) + " bytes, the header declares " +
                                    std::to_string(payload) + " (" + std::to_string(out.points) + " points x " +
                                    std::to_string(out.point_step) + " bytes)");
  } else if (out.data == "binary_compressed") {
    if (avail < 8 || bytes.size() < out.data_offset + 8)
      throw ParseError(path, 0, "binary_compressed PCD data has no size words");
    std::uint32_t compressed = 0, uncompressed = 0;
    std::memcpy(&compressed, bytes.data() + out.data_offset, 4);
    std::memcpy(&uncompressed, bytes.data() + out.data_offset + 4, 4);
    if (compressed > avail - 8)
      throw ParseError(path, 0, "truncated: binary_compressed PCD: compressed size " +
                                    std::to_string(compressed) + " bytes is more than the file holds");
    if (uncompressed != payload)
      throw ParseError(path, 0, "binary_compressed PCD: uncompressed size " + std::to_string(uncompressed) +
                                    " differs from POINTS x point step = " + std::to_string(payload));
    if (payload > 0 && compressed == 0) throw ParseError(path, 0, "binary_compressed PCD: no compressed data");
  } else if (avail < out.points * out.values_per_point) {
    // Every ascii value takes at least one character.
    throw ParseError(path, 0, "truncated: ascii PCD data is " + std::to_string(avail) + " bytes, too short for " +
                                  std::to_string(out.points) + " points");
  }
  refuse_header_like_data(bytes, out.data_offset, file_size, path, data_line);
  return out;
}

PcdLayout validate_pcd_header(const std::string& path, std::uint64_t file_size) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, 0, "cannot open point cloud file");
  std::string head(static_cast<std::size_t>(std::min<std::uint64_t>(file_size, kMaxHeaderBytes + 8)), '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return check_pcd_header(head, file_size, path);
}

}  // namespace mot3d::pointcloud::detail
