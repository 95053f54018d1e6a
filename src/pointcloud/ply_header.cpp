#include "ply_header.hpp"

#include "mot3d/io/errors.hpp"
#include "mot3d/io/limits.hpp"
#include "mot3d/strings.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <sstream>
#include <vector>

namespace mot3d::pointcloud::detail {

using io::ParseError;
namespace limits = io::limits;

namespace {

constexpr std::size_t kMaxHeaderBytes = 64 * 1024;

// Bytes of one scalar of a PLY type, 0 if unknown.
std::uint64_t type_size(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

}  // namespace

void check_ply_header(const std::string& bytes, std::uint64_t file_size, const std::string& path) {
  std::size_t pos = 0, ln = 0;
  bool ascii = false, have_format = false, have_element = false;
  // Smallest size of one record of each element: bytes (binary) or values (ascii).
  std::vector<std::pair<std::uint64_t, std::uint64_t>> elements;  // count, min record
  std::string element;  // name of the element the properties belong to
  while (true) {
    const std::size_t end = bytes.find('\n', pos);
    if (end == std::string::npos)
      throw ParseError(path, 0, pos >= kMaxHeaderBytes ? "PLY header longer than 64 KiB"
                                                        : "not a PLY file: no end_header line");
    ++ln;
    std::string line = bytes.substr(pos, end - pos);
    pos = end + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream ss(line);
    std::vector<std::string> w;
    for (std::string s; ss >> s;) w.push_back(s);
    if (ln == 1) {
      if (w.size() != 1 || w[0] != "ply") throw ParseError(path, 1, "not a PLY file (first line must be 'ply')");
      continue;
    }
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") break;
    if (w[0] == "format") {
      if (w.size() != 3 || (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian"))
        throw ParseError(path, ln, "format must be ascii, binary_little_endian or binary_big_endian");
      ascii = w[1] == "ascii";
      have_format = true;
    } else if (w[0] == "element") {
      std::uint64_t n = 0;
      const auto r = w.size() == 3 ? std::from_chars(w[2].data(), w[2].data() + w[2].size(), n)
                                   : std::from_chars_result{nullptr, std::errc::invalid_argument};
      if (w.size() != 3 || r.ec != std::errc() || r.ptr != w[2].data() + w[2].size())
        throw ParseError(path, ln, "expected 'element NAME COUNT'");
      if (n > limits::kMaxCloudPoints)
        throw ParseError(path, ln, "element " + w[1].substr(0, 40) + ": count " + w[2] + " is more than " +
                                       std::to_string(limits::kMaxCloudPoints));
      elements.emplace_back(n, 0);
      element = w[1];
      have_element = true;
    } else if (w[0] == "property") {
      if (!have_element) throw ParseError(path, ln, "property before any element");
      const bool list = w.size() == 5 && w[1] == "list";
      if (!list && w.size() != 3) throw ParseError(path, ln, "expected 'property TYPE NAME' or 'property list N T NAME'");
      // PCL stores one fixed-size record per point: a list in the vertex element, whose length
      // may vary per vertex, trips an assertion inside PCL (found by fuzzing).
      if (list && element == "vertex")
        throw ParseError(path, ln, "list property " + quoted_value(w[4]) + " in element vertex: point clouds need scalar vertex properties");
      const std::string& t = list ? w[2] : w[1];
      if (type_size(t) == 0 || (list && type_size(w[3]) == 0))
        throw ParseError(path, ln, "unknown property type " + quoted_value(type_size(t) == 0 ? t : w[3]));
      elements.back().second += ascii ? 1 : type_size(t);  // a list holds at least its count
    } else {
      throw ParseError(path, ln, "not a PLY header line: unknown keyword " + quoted_value(w[0]));
    }
  }
  if (!have_format) throw ParseError(path, 0, "PLY header has no format line");
  std::uint64_t need = 0;
  for (const auto& [count, record] : elements) need += count * std::max<std::uint64_t>(record, 1);
  const std::uint64_t avail = file_size > pos ? file_size - pos : 0;
  if (avail < need)
    throw ParseError(path, 0, "PLY data is " + std::to_string(avail) + " bytes, the header declares at least " +
                                  std::to_string(need) + (ascii ? " values" : " bytes"));
}

void validate_ply_header(const std::string& path, std::uint64_t file_size) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, 0, "cannot open point cloud file");
  std::string head(static_cast<std::size_t>(std::min<std::uint64_t>(file_size, kMaxHeaderBytes)), '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  check_ply_header(head, file_size, path);
}

}  // namespace mot3d::pointcloud::detail
