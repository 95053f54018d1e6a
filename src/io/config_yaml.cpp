#include "mot3d/io/config_yaml.hpp"

#include "mot3d/config_fields.hpp"
#include "mot3d/field_error.hpp"
#include "mot3d/io/errors.hpp"
#include "mot3d/io/yaml_reader.hpp"
#include "mot3d/names.hpp"
#include "text_fields.hpp"
#include "mot3d/strings.hpp"

#include <algorithm>
#include <map>
#include <variant>

namespace mot3d::io {

namespace {

using Field = YamlReader::Field;

// Reads `v` into the member `ref` of field `f` (errors: file, line, key).
void read_value(const YamlReader& r, const YAML::Node& v, const std::string& key, const ConfigField& f,
                const FieldRef& ref) {
  if (const auto* d = std::get_if<double*>(&ref)) **d = r.number(v, key);
  // Integers are checked here, before they are narrowed to int.
  if (const auto* n = std::get_if<int*>(&ref))
    **n = r.integer(v, key, static_cast<int>(f.bounds.lo), static_cast<int>(f.bounds.hi));
  if (const auto* b = std::get_if<bool*>(&ref)) **b = r.boolean(v, key);
  if (const auto* a = std::get_if<std::array<double, 4>*>(&ref)) {
    const auto x = r.numbers(v, key, 4);
    std::copy(x.begin(), x.end(), (*a)->begin());
  }
  if (const auto* c = std::get_if<ChoiceRef>(&ref)) {
    const std::string s = r.text(v, key);
    if (!c->set(c->value, s)) r.fail(v, key, quoted_value(s) + " is not one of " + c->names());
  }
}

// One mapping level of the schema: the keys below it (dotted, relative) with their readers.
struct Entry {
  std::string_view key;
  Field read;
};

std::map<std::string, Field> level(const YamlReader& r, const std::vector<Entry>& entries) {
  std::map<std::string, Field> fields;
  std::map<std::string, std::vector<Entry>> below;
  for (const Entry& e : entries) {
    const auto dot = e.key.find('.');
    if (dot == std::string_view::npos)
      fields[std::string(e.key)] = e.read;
    else
      below[std::string(e.key.substr(0, dot))].push_back({e.key.substr(dot + 1), e.read});
  }
  for (auto& [name, sub] : below)
    fields[name] = [&r, sub = std::move(sub)](const YAML::Node& n, const std::string& p) { r.section(n, p, level(r, sub)); };
  return fields;
}

// Reads field `f` into the classes `first` to `last` (the one member of a Global field: 0, 0).
Field reader_of(const YamlReader& r, TrackerConfig& t, const ConfigField& f, std::size_t first, std::size_t last) {
  return [&r, &t, &f, first, last](const YAML::Node& v, const std::string& k) {
    for (std::size_t i = first; i <= last; ++i) read_value(r, v, k, f, f.at(t, i));
  };
}

// The per-class keys, read into the classes `first` to `last` (every class for `all`).
std::map<std::string, Field> class_level(const YamlReader& r, TrackerConfig& t, std::size_t first, std::size_t last) {
  std::vector<Entry> entries;
  for (const ConfigField& f : config_fields())
    if (f.scope == FieldScope::PerClass) entries.push_back({f.key, reader_of(r, t, f, first, last)});
  return level(r, entries);
}

void apply_root(const YamlReader& r, TrackerConfig& t) {
  const YAML::Node& root = r.root();
  if (!root || root.IsNull()) return;
  std::vector<Entry> entries{{"preset", [](const YAML::Node&, const std::string&) {}}};  // read by the caller
  const std::size_t last_class = t.classes.size() - 1;
  for (const ConfigField& f : config_fields()) {
    if (f.scope == FieldScope::Global) entries.push_back({f.key, reader_of(r, t, f, 0, 0)});
    if (f.scope == FieldScope::EveryClass) entries.push_back({f.key, reader_of(r, t, f, 0, last_class)});
  }
  entries.push_back({"classes", [&r, &t, last_class](const YAML::Node& n, const std::string& p) {
                       // "all" first, then each class, whatever their order in the file.
                       std::map<std::string, Field> classes{{"all", [](const YAML::Node&, const std::string&) {}}};
                       for (const auto& [name, cat] : category_names()) {
                         const std::size_t i = TrackerConfig::index_of(cat);
                         classes[name] = [&r, &t, i](const YAML::Node& v, const std::string& k) {
                           r.section(v, k, class_level(r, t, i, i));
                         };
                       }
                       if (n.IsMap() && n["all"]) r.section(n["all"], p + ".all", class_level(r, t, 0, last_class));
                       r.section(n, p, classes);
                     }});
  r.section(root, "", level(r, entries));
}

// The YAML value of one member.
YAML::Node yaml_value(const FieldRef& ref) {
  if (const auto* d = std::get_if<double*>(&ref)) return YAML::Node(**d);
  if (const auto* n = std::get_if<int*>(&ref)) return YAML::Node(**n);
  if (const auto* b = std::get_if<bool*>(&ref)) return YAML::Node(**b);
  if (const auto* a = std::get_if<std::array<double, 4>*>(&ref)) {
    YAML::Node list(YAML::NodeType::Sequence);
    for (double x : **a) list.push_back(x);
    list.SetStyle(YAML::EmitterStyle::Flow);
    return list;
  }
  const ChoiceRef& c = std::get<ChoiceRef>(ref);
  return YAML::Node(std::string(c.get(c.value)));
}

// Sets the dotted `key` below `node`, creating the mappings on the way.
void put(YAML::Node node, std::string_view key, const YAML::Node& value) {
  const auto dot = key.find('.');
  if (dot == std::string_view::npos) {
    node[std::string(key)] = value;
    return;
  }
  put(node[std::string(key.substr(0, dot))], key.substr(dot + 1), value);
}

// What a field accepts, for the reference page.
std::string values_of(const ConfigField& f) {
  TrackerConfig probe;
  const FieldRef ref = f.at(probe, 0);
  if (std::holds_alternative<double*>(ref)) return "number " + f.bounds.text();
  if (std::holds_alternative<int*>(ref)) return "integer " + f.bounds.text();
  if (std::holds_alternative<bool*>(ref)) return "true, false";
  if (std::holds_alternative<std::array<double, 4>*>(ref)) return "4 numbers, each " + f.bounds.text();
  return std::get<ChoiceRef>(ref).names();
}

}  // namespace

TrackerConfig apply_tracker_config_yaml(const TrackerConfig& base, const std::string& yaml_text,
                                        const std::string& name) {
  const YamlReader r(yaml_text, name);
  const YAML::Node& root = r.root();
  TrackerConfig t = base;
  if (root && root.IsMap() && root["preset"]) {
    const std::string p = r.text(root["preset"], "preset");
    try {
      t = preset(p);
    } catch (const std::invalid_argument& e) {
      r.fail(root["preset"], "preset", e.what());
    }
  }
  apply_root(r, t);
  try {
    validate(t);
  } catch (const FieldError& e) {
    // A class's field may have been set for every class at once under `classes.all`.
    std::vector<std::string> keys{e.field()};
    const std::string cls = "classes.";
    if (e.field().rfind(cls, 0) == 0) {
      const auto dot = e.field().find('.', cls.size());
      if (dot != std::string::npos) keys.push_back(cls + "all" + e.field().substr(dot));
    }
    r.fail_field(keys, e.what());
  }
  return t;
}

TrackerConfig load_tracker_config(const std::string& path) {
  return apply_tracker_config_yaml(kitti_preset(), detail::read_text_file(path), path);
}

void apply_override(TrackerConfig& cfg, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) throw std::invalid_argument("--set " + assignment + ": expected key=value");
  const std::string key = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  // a.b.c=v  ->  {a: {b: {c: v}}}, then the file reader: the same keys, values and rules.
  std::string yaml, indent;
  std::size_t start = 0;
  while (true) {
    const auto dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (dot == std::string::npos) {
      yaml += indent + part + ": " + value + "\n";
      break;
    }
    yaml += indent + part + ":\n";
    indent += "  ";
    start = dot + 1;
  }
  const std::string name = "--set " + assignment;
  try {
    cfg = apply_tracker_config_yaml(cfg, yaml, name);
  } catch (const ParseError& e) {
    // The line is that of the text made up above: only the key and the message mean something.
    const std::string where = name + ":" + std::to_string(e.line()) + ": ";
    throw std::invalid_argument(name + ": " + std::string(e.what()).substr(where.size()));
  }
}

std::string tracker_config_to_yaml(const TrackerConfig& t) {
  TrackerConfig copy = t;  // ConfigField::at hands out mutable members; they are only read here
  YAML::Node root(YAML::NodeType::Map);
  for (const ConfigField& f : config_fields())
    if (f.scope == FieldScope::Global) put(root, f.key, yaml_value(f.at(copy, 0)));
  for (const auto& [name, cat] : category_names())
    for (const ConfigField& f : config_fields())
      if (f.scope == FieldScope::PerClass)
        put(root, "classes." + name + "." + std::string(f.key), yaml_value(f.at(copy, TrackerConfig::index_of(cat))));
  YAML::Emitter e;
  e << root;
  return std::string(e.c_str()) + "\n";
}

std::string tracker_config_reference() {
  std::string md =
      "# Tracker configuration keys\n\n"
      "Generated from the field table (include/core/mot3d/config_fields.hpp) by `mot3d track --config-reference`;\n"
      "do not edit by hand (the test `TrackCli.ConfigReferenceInDocsIsCurrent` fails when it is stale).\n\n"
      "A configuration file (`mot3d track --config`, `mot3d run --tracker-config`, examples/config/*.yaml) sets\n"
      "any of these keys; the others keep the values of its `preset` (kitti, ground, seed, nuscenes or lidar; default\n"
      "kitti). `mot3d track --set KEY=VALUE` sets one key after the file and the preset; an unknown key or a\n"
      "value out of bounds is an error naming it (and, in a file, its line).\n\n"
      "## Global keys\n\n| key | values | unit | meaning |\n|---|---|---|---|\n"
      "| `preset` | kitti, ground, seed, nuscenes, lidar |  | the values every other key starts from |\n";
  auto row = [](const ConfigField& f) {
    return "| `" + std::string(f.key) + "` | " + values_of(f) + " | " + std::string(f.unit) + " | " +
           std::string(f.meaning) + " |\n";
  };
  for (const ConfigField& f : config_fields())
    if (f.scope != FieldScope::PerClass) md += row(f);
  md += "\n## Per-class keys\n\n"
        "Each is set under `classes.CLASS.`, CLASS one of " + joined_names(category_names()) +
        ", or `all` for every class (applied first, then each class, whatever their order in the file); "
        "e.g. `classes.Car.beta`, `classes.all.process.accel`.\n\n"
        "| key | values | unit | meaning |\n|---|---|---|---|\n";
  for (const ConfigField& f : config_fields())
    if (f.scope == FieldScope::PerClass) md += row(f);
  return md;
}

}  // namespace mot3d::io
