// Strict reading of YAML files with every key optional: unknown keys are rejected (a typo
// would otherwise be silently ignored) and each error names the file, line and key.
// Shared by the style reader (viewer) and the figure spec reader.
#pragma once

#include "mot3d/io/errors.hpp"

#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <sstream>
#include <string>

namespace mot3d::io {

class YamlReader {
 public:
  using Field = std::function<void(const YAML::Node&, const std::string&)>;

  explicit YamlReader(std::string name) : name_(std::move(name)) {}

  /// Parses YAML text; a syntax error becomes ParseError(name, line, ...).
  static YAML::Node parse(const std::string& text, const std::string& name) {
    try {
      return YAML::Load(text);
    } catch (const YAML::Exception& e) {
      throw ParseError(name, e.mark.line + 1, "YAML syntax error: " + e.msg);
    }
  }

  [[noreturn]] void fail(const YAML::Node& n, const std::string& key, const std::string& msg) const {
    throw ParseError(name_, n.Mark().line + 1, "key '" + key + "': " + msg);
  }

  /// Calls the field of every key of mapping `n`; `path` is the dotted key prefix.
  void section(const YAML::Node& n, const std::string& path, const std::map<std::string, Field>& fields) const {
    if (!n.IsMap()) fail(n, path.empty() ? "(top level)" : path, "expected a mapping of keys");
    for (const auto& kv : n) {
      const std::string key = kv.first.as<std::string>();
      const std::string full = path.empty() ? key : path + "." + key;
      const auto it = fields.find(key);
      if (it == fields.end()) {
        std::string known;
        for (const auto& [k, _] : fields) known += (known.empty() ? "" : ", ") + k;
        throw ParseError(name_, kv.first.Mark().line + 1, "unknown key '" + full + "' (known: " + known + ")");
      }
      it->second(kv.second, full);
    }
  }

  double number(const YAML::Node& n, const std::string& key, double lo = -1e300, double hi = 1e300) const {
    double v = 0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v)) fail(n, key, "expected a number");
    if (v < lo || v > hi) {
      std::ostringstream os;
      os << "value " << v << " out of range [" << lo << ", " << hi << "]";
      fail(n, key, os.str());
    }
    return v;
  }
  float size(const YAML::Node& n, const std::string& key) const {
    return static_cast<float>(number(n, key, 0.1, 64));
  }
  int integer(const YAML::Node& n, const std::string& key, int lo, int hi) const {
    const double v = number(n, key, lo, hi);
    if (v != std::floor(v)) fail(n, key, "expected an integer");
    return static_cast<int>(v);
  }
  bool boolean(const YAML::Node& n, const std::string& key) const {
    bool v = false;
    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) fail(n, key, "expected true or false");
    return v;
  }
  std::string text(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "expected a string");
    return n.as<std::string>();
  }
  /// [r, g, b] with components 0..255.
  std::array<std::uint8_t, 3> rgb(const YAML::Node& n, const std::string& key) const {
    if (!n.IsSequence() || n.size() != 3) fail(n, key, "expected [r, g, b] with components 0..255");
    return {static_cast<std::uint8_t>(integer(n[0], key, 0, 255)), static_cast<std::uint8_t>(integer(n[1], key, 0, 255)),
            static_cast<std::uint8_t>(integer(n[2], key, 0, 255))};
  }
  template <class E>
  E choice(const YAML::Node& n, const std::string& key, const std::map<std::string, E>& options) const {
    const std::string s = text(n, key);
    const auto it = options.find(s);
    if (it == options.end()) {
      std::string known;
      for (const auto& [k, _] : options) known += (known.empty() ? "" : ", ") + k;
      fail(n, key, "'" + s + "' is not one of " + known);
    }
    return it->second;
  }
  /// A number, or "auto" for unset.
  std::optional<double> number_or_auto(const YAML::Node& n, const std::string& key, double lo, double hi) const {
    if (n.IsScalar() && n.as<std::string>() == "auto") return std::nullopt;
    return number(n, key, lo, hi);
  }

  const std::string& name() const { return name_; }

 private:
  std::string name_;
};

}  // namespace mot3d::io
