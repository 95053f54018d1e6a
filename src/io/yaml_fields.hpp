// Helpers shared by the YAML readers: typed values and mappings with path:line errors,
// unknown keys rejected.
#pragma once

#include "mot3d/io/errors.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <map>
#include <string>

namespace mot3d::io::detail {

struct YamlCtx {
  std::string name;
  [[noreturn]] void fail(const YAML::Node& n, const std::string& msg) const {
    throw ParseError(name, static_cast<std::size_t>(n.Mark().line + 1), msg);
  }
  template <class T>
  T as(const YAML::Node& n, const std::string& key) const {
    try {
      return n.as<T>();
    } catch (const YAML::Exception&) {
      fail(n, "bad value for '" + key + "'");
    }
  }
  double number(const YAML::Node& n, const std::string& key) const {
    const double v = as<double>(n, key);
    if (!std::isfinite(v)) fail(n, "'" + key + "' must be finite");
    return v;
  }
};

using YamlSetter = std::function<void(const YAML::Node&)>;

/// Calls the setter of every key of the mapping `node`; an unknown key is an error.
inline void apply_yaml_map(const YamlCtx& ctx, const YAML::Node& node, const std::string& where,
                           const std::map<std::string, YamlSetter>& setters) {
  if (!node.IsMap()) ctx.fail(node, "'" + where + "' must be a mapping");
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    auto it = setters.find(key);
    if (it == setters.end()) ctx.fail(kv.first, "unknown key '" + where + (where.empty() ? "" : ".") + key + "'");
    it->second(kv.second);
  }
}

/// YAML::Load with parse errors as ParseError(name:line).
inline YAML::Node parse_yaml_text(const std::string& text, const std::string& name) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ParseError(name, static_cast<std::size_t>(e.mark.line + 1), e.msg);
  }
}

}  // namespace mot3d::io::detail
