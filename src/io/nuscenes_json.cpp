#include "nuscenes_json.hpp"
#include "mot3d/strings.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace mot3d::io::nuscenes::detail {

void RecordContext::fail(const std::string& message) const {
  throw ParseError(path, line, (label.empty() ? "record " + std::to_string(index) : label) + ": " + message);
}

Token read_token(value v, const RecordContext& ctx, std::string_view field) {
  std::string_view s;
  if (v.get_string().get(s)) ctx.fail(quoted_value(field) + " must be a string");
  Token t;
  if (!parse_token(s, t)) ctx.fail(quoted_value(field) + " is not a token (32 hex digits or \"\"): " + quoted_value(s));
  return t;
}

std::string read_string(value v, const RecordContext& ctx, std::string_view field) {
  std::string_view s;
  if (v.get_string().get(s)) ctx.fail(quoted_value(field) + " must be a string");
  return std::string(s);
}

double read_number(value v, const RecordContext& ctx, std::string_view field, double lo, double hi) {
  double d = 0;
  if (v.get_double().get(d)) ctx.fail(quoted_value(field) + " must be a number");
  if (!std::isfinite(d) || d < lo || d > hi)
    ctx.fail(quoted_value(field) + " = " + std::to_string(d) + " is outside [" + std::to_string(lo) + ", " +
             std::to_string(hi) + "]");
  return d;
}

std::int64_t read_integer(value v, const RecordContext& ctx, std::string_view field, std::int64_t lo,
                          std::int64_t hi) {
  std::int64_t i = 0;
  if (v.get_int64().get(i)) ctx.fail(quoted_value(field) + " must be an integer");
  if (i < lo || i > hi)
    ctx.fail(quoted_value(field) + " = " + std::to_string(i) + " is outside [" + std::to_string(lo) + ", " +
             std::to_string(hi) + "]");
  return i;
}

bool read_bool(value v, const RecordContext& ctx, std::string_view field) {
  bool b = false;
  if (v.get_bool().get(b)) ctx.fail(quoted_value(field) + " must be true or false");
  return b;
}

template <std::size_t N>
std::array<double, N> read_numbers(value v, const RecordContext& ctx, std::string_view field, double lo, double hi) {
  simdjson::ondemand::array arr;
  if (v.get_array().get(arr)) ctx.fail(quoted_value(field) + " must be an array of " + std::to_string(N) + " numbers");
  std::array<double, N> out{};
  std::size_t n = 0;
  for (auto element : arr) {
    value e;
    if (element.get(e)) ctx.fail(quoted_value(field) + ": malformed array");
    if (n >= N) ctx.fail(quoted_value(field) + " must have " + std::to_string(N) + " numbers, has more");
    out[n++] = read_number(e, ctx, field, lo, hi);
  }
  if (n != N) ctx.fail(quoted_value(field) + " must have " + std::to_string(N) + " numbers, has " + std::to_string(n));
  return out;
}
template std::array<double, 2> read_numbers<2>(value, const RecordContext&, std::string_view, double, double);
template std::array<double, 3> read_numbers<3>(value, const RecordContext&, std::string_view, double, double);
template std::array<double, 4> read_numbers<4>(value, const RecordContext&, std::string_view, double, double);

Quat read_quaternion(value v, const RecordContext& ctx, std::string_view field) {
  const Quat q = read_numbers<4>(v, ctx, field, -1.01, 1.01);
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (std::abs(norm - 1.0) > 1e-2) ctx.fail(quoted_value(field) + " is not a unit quaternion (norm " + std::to_string(norm) + ")");
  return q;
}

Vec3 read_size(value v, const RecordContext& ctx, std::string_view field) {
  const Vec3 s = read_numbers<3>(v, ctx, field, 0.0, 100.0);
  for (double x : s)
    if (!(x > 0)) ctx.fail(quoted_value(field) + " must be positive (width, length, height in metres)");
  return s;
}

void RequiredFields::saw(std::string_view key) {
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == key) seen_[i] = 1;
}

void RequiredFields::check(const RecordContext& ctx) const {
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (!seen_[i]) ctx.fail("missing field " + quoted_value(names_[i]));
}

std::size_t line_of(std::string_view text, std::size_t offset) {
  return 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + std::min(offset, text.size()), '\n'));
}

simdjson::padded_string load_padded(const std::string& path) {
  simdjson::padded_string s;
  if (simdjson::padded_string::load(path).get(s)) throw std::runtime_error(path + ": cannot read file");
  return s;
}

namespace {

// Cuts top-level records out of a JSON array read in chunks. Strings are tracked so
// that braces inside them do not count.
class RecordCutter {
 public:
  explicit RecordCutter(const std::string& path) : path_(path), in_(path, std::ios::binary) {
    if (!in_) throw std::runtime_error(path + ": cannot read file");
    // Chunks of 1 MiB, or the whole file when it is smaller (most tables but the
    // annotations are): a small table costs no 1 MiB buffer.
    std::error_code ec;
    const auto bytes = std::filesystem::file_size(path, ec);
    buf_.resize(ec ? kChunk : static_cast<std::size_t>(std::min<std::uintmax_t>(kChunk, bytes + 1)));
  }

  // Next record's text into `out` (without padding); false at the closing ']'.
  bool next(std::string& out, std::size_t& line) {
    out.clear();
    // Between records: whitespace, '[' once, ',' between records, ']' at the end.
    for (;;) {
      int c = get();
      if (c < 0) fail(started_ ? "unexpected end of file (missing ']')" : "empty file, expected a JSON array");
      if (c == ' ' || c == '\t' || c == '\r') continue;
      if (c == '\n') { ++line_; continue; }
      if (!started_) {
        if (c != '[') fail("expected a JSON array ('[')");
        started_ = true;
        continue;
      }
      if (c == ']') {
        for (int d = get(); d >= 0; d = get())
          if (d == '\n') ++line_;
          else if (d != ' ' && d != '\t' && d != '\r') fail("content after the closing ']'");
        return false;
      }
      if (c == ',') {
        if (!need_comma_) fail("unexpected ','");
        need_comma_ = false;
        continue;
      }
      if (c != '{') fail("expected a record ('{'), found " + quoted_value(std::string(1, static_cast<char>(c))));
      if (need_comma_) fail("missing ',' between records");
      line = line_;
      out.push_back('{');
      break;
    }
    // Inside the record: copy spans between the bytes that matter (quotes, escapes,
    // brackets, newlines), which are found through a lookup table.
    int depth = 1;
    bool in_string = false;
    while (depth > 0) {
      if (pos_ == len_ && !refill()) fail("unexpected end of file inside a record");
      const char* p = buf_.data() + pos_;
      const char* end = buf_.data() + len_;
      const char* q = p;
      while (q < end && !special(*q)) ++q;
      out.append(p, q);
      pos_ += static_cast<std::size_t>(q - p);
      if (q == end) continue;
      const char c = *q;
      out.push_back(c);
      ++pos_;
      if (c == '\n') {
        ++line_;
      } else if (in_string) {
        if (c == '"') in_string = false;
        else if (c == '\\') {  // the escaped byte is copied as is
          if (pos_ == len_ && !refill()) fail("unexpected end of file inside a string");
          out.push_back(buf_[pos_++]);
        }
      } else if (c == '"') {
        in_string = true;
      } else if (c == '{' || c == '[') {
        ++depth;
      } else if (c == '}' || c == ']') {
        --depth;
      }
    }
    need_comma_ = true;
    return true;
  }

 private:
  [[noreturn]] void fail(const std::string& m) { throw ParseError(path_, line_, m); }
  bool refill() {
    if (!in_) return false;
    in_.read(buf_.data(), static_cast<std::streamsize>(buf_.size()));
    len_ = static_cast<std::size_t>(in_.gcount());
    pos_ = 0;
    return len_ > 0;
  }
  int get() {
    if (pos_ == len_ && !refill()) return -1;
    return static_cast<unsigned char>(buf_[pos_++]);
  }
  static bool special(char c) {
    static const auto table = [] {
      std::array<bool, 256> t{};
      for (unsigned char x : {'"', '\\', '{', '}', '[', ']', '\n'}) t[x] = true;
      return t;
    }();
    return table[static_cast<unsigned char>(c)];
  }

  std::string path_;
  std::ifstream in_;
  static constexpr std::size_t kChunk = 1 << 20;
  std::vector<char> buf_;
  std::size_t pos_ = 0, len_ = 0, line_ = 1;
  bool started_ = false, need_comma_ = false;
};

}  // namespace

void for_each_record(const std::string& path, const std::function<void(object&, const RecordContext&)>& fn) {
  RecordCutter cutter(path);
  simdjson::ondemand::parser parser;
  std::string text;
  RecordContext ctx;
  ctx.path = path;
  std::size_t line = 0;
  while (cutter.next(text, line)) {
    ctx.line = line;
    const std::size_t len = text.size();
    text.append(simdjson::SIMDJSON_PADDING, ' ');
    simdjson::ondemand::document doc;
    if (auto err = parser.iterate(text.data(), len, text.size()).get(doc))
      ctx.fail(std::string("malformed JSON: ") + simdjson::error_message(err));
    object obj;
    if (doc.get_object().get(obj)) ctx.fail("not a JSON object");
    try {
      fn(obj, ctx);
    } catch (const simdjson::simdjson_error& e) {
      ctx.fail(std::string("malformed JSON: ") + e.what());
    }
    ++ctx.index;
  }
}

}  // namespace mot3d::io::nuscenes::detail
