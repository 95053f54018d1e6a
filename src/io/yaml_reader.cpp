#include "mot3d/io/yaml_reader.hpp"
#include "mot3d/strings.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace mot3d::io {

namespace {

std::size_t line_of(const YAML::Node& n) {
  if (!n.IsDefined()) return 0;
  const int line = n.Mark().line;
  return line >= 0 ? static_cast<std::size_t>(line) + 1 : 0;
}

std::string format_range(const NumberRange& r) {
  std::ostringstream o;
  o << (r.lo_open ? "(" : "[") << r.lo << ", " << r.hi << "]";
  return o.str();
}

}  // namespace

YamlReader::YamlReader(const std::string& text, std::string name) : name_(std::move(name)) {
  try {
    root_ = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ParseError(name_, e.mark.line >= 0 ? static_cast<std::size_t>(e.mark.line) + 1 : 0,
                     "YAML syntax error: " + e.msg);
  }
}

void YamlReader::fail(const YAML::Node& n, const std::string& key, const std::string& message) const {
  throw ParseError(name_, line_of(n), key.empty() ? message : "key " + quoted_value(key) + ": " + message);
}

void YamlReader::fail_file(const std::string& message) const { throw ParseError(name_, 0, message); }

void YamlReader::fail_field(const std::vector<std::string>& keys, const std::string& message) const {
  for (const std::string& dotted : keys) {
    YAML::Node n;
    n.reset(root_);  // reset rebinds; Node::operator= would assign into the tree
    bool found = n.IsDefined();
    std::size_t start = 0;
    while (found && start <= dotted.size()) {
      const std::size_t dot = std::min(dotted.find('.', start), dotted.size());
      const std::string part = dotted.substr(start, dot - start);
      start = dot + 1;
      const bool index = !part.empty() && part.size() <= 9 && part.find_first_not_of("0123456789") == std::string::npos;
      const YAML::Node& here = n;  // const access never inserts
      // Copy-constructed: assigning a missing key's (invalid) node would throw.
      const YAML::Node child = here.IsMap() ? here[part]
                               : here.IsSequence() && index && std::stoul(part) < here.size() ? here[std::stoul(part)]
                                                                                              : YAML::Node();
      found = child.IsDefined() && !child.IsNull();
      if (found) n.reset(child);
    }
    if (found) throw ParseError(name_, line_of(n), "key " + quoted_value(dotted) + ": " + message);
  }
  throw ParseError(name_, 0, message);
}

double YamlReader::number(const YAML::Node& n, const std::string& key, NumberRange range) const {
  if (!n.IsDefined() || !n.IsScalar()) fail(n, key, "expected a number");
  const std::string& s = n.Scalar();
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v))
    fail(n, key, "expected a number, not " + quoted_value(s));
  if (v < range.lo || v > range.hi || (range.lo_open && v <= range.lo))
    fail(n, key, "value " + bounded_message(s, kQuotedValueMax) + " out of range " + format_range(range));
  return v;
}

int YamlReader::integer(const YAML::Node& n, const std::string& key, int lo, int hi) const {
  const double v = number(n, key, lo, hi);
  if (v != std::floor(v)) fail(n, key, "expected an integer");
  return static_cast<int>(v);
}

bool YamlReader::boolean(const YAML::Node& n, const std::string& key) const {
  bool v = false;
  if (!n.IsDefined() || !n.IsScalar() || !YAML::convert<bool>::decode(n, v)) fail(n, key, "expected true or false");
  return v;
}

std::string YamlReader::text(const YAML::Node& n, const std::string& key) const {
  if (!n.IsDefined() || !n.IsScalar()) fail(n, key, "expected a string");
  return n.Scalar();
}

std::vector<double> YamlReader::numbers(const YAML::Node& n, const std::string& key, std::size_t count,
                                        NumberRange range) const {
  if (!n.IsDefined() || !n.IsSequence() || n.size() != count)
    fail(n, key, "expected a list of " + std::to_string(count) + " numbers");
  std::vector<double> v;
  for (const auto& e : n) v.push_back(number(e, key, range));
  return v;
}

void YamlReader::section(const YAML::Node& n, const std::string& path, const std::map<std::string, Field>& fields) const {
  if (!n.IsMap()) fail(n, path, "expected a mapping (key: value)");
  for (const auto& kv : n) {
    if (!kv.first.IsScalar()) fail(kv.first, path, "a key must be a plain name");
    const std::string& key = kv.first.Scalar();
    const std::string full = path.empty() ? key : path + "." + key;
    const auto it = fields.find(key);
    if (it == fields.end()) {
      std::string known;
      for (const auto& field : fields) known += (known.empty() ? "" : ", ") + field.first;
      throw ParseError(name_, line_of(kv.first), "unknown key " + quoted_value(full) + " (known: " + known + ")");
    }
    it->second(kv.second, full);
  }
}

YamlMap::YamlMap(const YamlReader& r, const YAML::Node& node, std::string path)
    : r_(r), node_(node), path_(std::move(path)) {
  if (!node_.IsMap()) r_.fail(node_, path_, "expected a mapping (key: value)");
  for (const auto& kv : node_)
    if (!kv.first.IsScalar()) r_.fail(kv.first, path_, "a key must be a plain name");
}

bool YamlMap::has(const std::string& k) { return get(k).IsDefined(); }

YAML::Node YamlMap::get(const std::string& k) {
  asked_.insert(k);
  const YAML::Node& n = node_;
  return n[k];
}

double YamlMap::number(const std::string& k, double def, NumberRange range) {
  const YAML::Node n = get(k);
  return n.IsDefined() ? r_.number(n, key(k), range) : def;
}

std::optional<double> YamlMap::optional_number(const std::string& k, NumberRange range) {
  const YAML::Node n = get(k);
  if (!n.IsDefined()) return std::nullopt;
  return r_.number(n, key(k), range);
}

int YamlMap::integer(const std::string& k, int def, int lo, int hi) {
  const YAML::Node n = get(k);
  return n.IsDefined() ? r_.integer(n, key(k), lo, hi) : def;
}

std::string YamlMap::text(const std::string& k, const std::string& def) {
  const YAML::Node n = get(k);
  return n.IsDefined() ? r_.text(n, key(k)) : def;
}

std::vector<double> YamlMap::numbers(const std::string& k, std::size_t count, NumberRange range) {
  return r_.numbers(get(k), key(k), count, range);
}

void YamlMap::finish() const {
  for (const auto& kv : node_) {
    const std::string& k = kv.first.Scalar();
    if (asked_.count(k)) continue;
    std::string known;
    for (const auto& a : asked_) known += (known.empty() ? "" : ", ") + a;
    throw ParseError(r_.name(), line_of(kv.first), "unknown key " + quoted_value(key(k)) + " (known: " + known + ")");
  }
}

}  // namespace mot3d::io
