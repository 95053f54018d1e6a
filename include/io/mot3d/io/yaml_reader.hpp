// The one strict YAML reader behind every YAML input (tracker config, render style,
// scenario). Every error is a ParseError "file:line: key 'a.b': message"; a key that is
// not known is an error (a typo would otherwise be silently ignored), naming the known ones.
#pragma once

#include "mot3d/io/errors.hpp"

#include <yaml-cpp/yaml.h>

#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace mot3d::io {

/// Allowed values of a number: [lo, hi], or (lo, hi] with lo_open.
struct NumberRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
};

class YamlReader {
 public:
  /// Parses `text`; a syntax error reads "name:line: YAML syntax error: ...".
  YamlReader(const std::string& text, std::string name);

  const YAML::Node& root() const { return root_; }
  const std::string& name() const { return name_; }

  /// "name:line: key 'key': message" (without the key part when key is empty).
  [[noreturn]] void fail(const YAML::Node& n, const std::string& key, const std::string& message) const;
  /// "name:0: message", for what concerns the whole file.
  [[noreturn]] void fail_file(const std::string& message) const;
  /// For a rule checked after reading (mot3d::FieldError): "name:line: message" at the line
  /// of the first of `keys` (dotted paths, list items by index) that the file sets; at line
  /// 0 when it sets none of them (the value came from a preset or default).
  [[noreturn]] void fail_field(const std::vector<std::string>& keys, const std::string& message) const;

  /// Whole-scalar finite number within `range`.
  double number(const YAML::Node& n, const std::string& key, NumberRange range = {}) const;
  double number(const YAML::Node& n, const std::string& key, double lo, double hi) const {
    return number(n, key, NumberRange{lo, hi, false});
  }
  int integer(const YAML::Node& n, const std::string& key, int lo, int hi) const;
  bool boolean(const YAML::Node& n, const std::string& key) const;
  std::string text(const YAML::Node& n, const std::string& key) const;
  /// A list of exactly `count` numbers, e.g. size_m: [4.2, 1.8, 1.5].
  std::vector<double> numbers(const YAML::Node& n, const std::string& key, std::size_t count,
                              NumberRange range = {}) const;
  /// One of the names in `options` (a name table such as names.hpp's).
  template <class E>
  E choice(const YAML::Node& n, const std::string& key, const std::vector<std::pair<std::string, E>>& options) const {
    const std::string s = text(n, key);
    std::string known;
    for (const auto& [name, value] : options) {
      if (name == s) return value;
      known += (known.empty() ? "" : ", ") + name;
    }
    fail(n, key, "'" + s + "' is not one of " + known);
  }

  /// Value of one key of a mapping: (value node, full key such as "points.size_px").
  using Field = std::function<void(const YAML::Node& value, const std::string& key)>;
  /// Calls the field of every key of the mapping `n` at `path` ("" = top level), in
  /// document order; a key without a field is an error.
  void section(const YAML::Node& n, const std::string& path, const std::map<std::string, Field>& fields) const;

 private:
  YAML::Node root_;
  std::string name_;
};

/// A mapping read key by key (`get`, `number`, ... remember each key asked for), then
/// `finish()`, which rejects the keys never asked for.
class YamlMap {
 public:
  YamlMap(const YamlReader& r, const YAML::Node& node, std::string path);
  YamlMap(const YamlMap&) = delete;

  bool has(const std::string& key);
  YAML::Node get(const std::string& key);  ///< an undefined node when absent
  std::string key(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }
  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }
  const YamlReader& reader() const { return r_; }
  [[noreturn]] void fail(const std::string& k, const std::string& message) { r_.fail(get(k), key(k), message); }
  [[noreturn]] void fail_here(const std::string& message) const { r_.fail(node_, path_, message); }

  double number(const std::string& k, double def, NumberRange range = {});
  std::optional<double> optional_number(const std::string& k, NumberRange range = {});
  int integer(const std::string& k, int def, int lo, int hi);
  std::string text(const std::string& k, const std::string& def);
  std::vector<double> numbers(const std::string& k, std::size_t count, NumberRange range = {});

  /// If `k` is present: reads it as a mapping with fn(YamlMap&), then finish()es it.
  template <class Fn>
  bool mapping(const std::string& k, Fn&& fn) {
    if (!has(k)) return false;
    YamlMap m(r_, get(k), key(k));
    fn(m);
    m.finish();
    return true;
  }

  void finish() const;

 private:
  const YamlReader& r_;
  YAML::Node node_;
  std::string path_;
  std::set<std::string> asked_;
};

}  // namespace mot3d::io
