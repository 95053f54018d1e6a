#include "mot3d/io/shard_part.hpp"

#include "mot3d/io/atomic_file.hpp"
#include "mot3d/io/errors.hpp"
#include "mot3d/io/output_run.hpp"
#include "mot3d/strings.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace mot3d::io {

namespace {

constexpr int kManifestVersion = 1;

std::string shown(const std::string& folder) { return quoted_value(folder); }

std::vector<std::string> files_under(const std::string& root) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (!e.is_directory()) out.push_back(fs::relative(e.path(), root).generic_string());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> strings_of(const nlohmann::json& j, const char* key, const std::string& path) {
  if (!j.contains(key) || !j[key].is_array()) throw ParseError(path, 1, std::string("'") + key + "' must be a list");
  std::vector<std::string> out;
  for (const auto& v : j[key]) {
    if (!v.is_string()) throw ParseError(path, 1, std::string("'") + key + "' must hold strings");
    out.push_back(v.get<std::string>());
  }
  return out;
}

std::string string_of(const nlohmann::json& j, const char* key, const std::string& path) {
  if (!j.contains(key) || !j[key].is_string()) throw ParseError(path, 1, std::string("'") + key + "' must be a string");
  return j[key].get<std::string>();
}

// A file name inside a part: relative, no "..", so that a merge writes only under OUTPUT.
bool safe_relative(const std::string& rel) {
  const fs::path p(rel);
  if (rel.empty() || p.is_absolute()) return false;
  for (const auto& c : p)
    if (c == ".." || c == ".") return false;
  return true;
}

}  // namespace

std::string options_fingerprint(const std::vector<std::pair<std::string, std::string>>& options) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a 64 offset basis
  auto feed = [&](const std::string& s) {
    for (unsigned char c : s) {
      h ^= c;
      h *= 1099511628211ull;
    }
    h ^= 0xff;  // separator: ("ab","c") and ("a","bc") differ
    h *= 1099511628211ull;
  };
  for (const auto& [k, v] : options) {
    feed(k);
    feed(v);
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

void commit_part(OutputRun& run, PartManifest m) {
  m.files = files_under(run.staging());
  nlohmann::json j;
  j["mot3d_part"] = kManifestVersion;
  j["command"] = m.command;
  j["shard"] = m.shard.text();
  j["fingerprint"] = m.fingerprint;
  j["items"] = m.items;
  j["part_items"] = m.part_items;
  j["files"] = m.files;
  write_file_atomic(run.path(kPartManifestName), j.dump(1) + "\n");
  run.commit({kPartManifestName});
}

PartManifest read_part_manifest(const std::string& folder) {
  if (!fs::is_directory(folder)) throw std::runtime_error(folder + ": not a folder (a part is the folder that one --shard run wrote)");
  const std::string path = (fs::path(folder) / kPartManifestName).string();
  if (!fs::is_regular_file(path))
    throw std::runtime_error(folder + ": not a finished part (no " + std::string(kPartManifestName) +
                             "; its shard did not complete: run it again)");
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(ss.str());
  } catch (const nlohmann::json::parse_error& e) {
    throw ParseError(path, 1, std::string("not JSON: ") + e.what());
  }
  if (!j.is_object() || !j.contains("mot3d_part") || j["mot3d_part"] != kManifestVersion)
    throw ParseError(path, 1, "not a mot3d part manifest of version " + std::to_string(kManifestVersion));
  PartManifest m;
  m.command = string_of(j, "command", path);
  m.fingerprint = string_of(j, "fingerprint", path);
  try {
    m.shard = parse_shard(string_of(j, "shard", path), "shard");
  } catch (const std::invalid_argument& e) {
    throw ParseError(path, 1, e.what());
  }
  m.items = strings_of(j, "items", path);
  m.part_items = strings_of(j, "part_items", path);
  m.files = strings_of(j, "files", path);
  if (m.part_items != items_of_shard(m.items, m.shard))
    throw ParseError(path, 1, "'part_items' are not the items of shard " + m.shard.text());
  for (const auto& f : m.files)
    if (!safe_relative(f) || f == kPartManifestName) throw ParseError(path, 1, "bad file name " + quoted_value(f));
  return m;
}

void check_parts(const std::vector<std::string>& folders, const std::vector<PartManifest>& parts) {
  if (parts.empty()) throw std::invalid_argument("merge: no parts given");
  const PartManifest& a = parts.front();
  for (std::size_t i = 1; i < parts.size(); ++i) {
    const PartManifest& b = parts[i];
    const std::string pair = shown(folders[i]) + " and " + shown(folders.front());
    if (b.command != a.command)
      throw std::invalid_argument("merge: " + pair + " are parts of different commands (" + b.command + ", " + a.command + ")");
    if (b.shard.count != a.shard.count)
      throw std::invalid_argument("merge: " + pair + " split the job differently (" + std::to_string(b.shard.count) +
                                  " and " + std::to_string(a.shard.count) + " parts)");
    if (b.fingerprint != a.fingerprint)
      throw std::invalid_argument("merge: " + pair + " ran with different options (fingerprints " + b.fingerprint + ", " +
                                  a.fingerprint + ")");
    if (b.items != a.items)
      throw std::invalid_argument("merge: " + pair + " split different item lists (" + std::to_string(b.items.size()) +
                                  " and " + std::to_string(a.items.size()) + " items)");
  }
  std::map<std::size_t, std::size_t> seen;  // shard index -> position in `parts`
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const auto [it, fresh] = seen.emplace(parts[i].shard.index, i);
    if (!fresh)
      throw std::invalid_argument("merge: part " + parts[i].shard.text() + " is given twice (" + shown(folders[it->second]) +
                                  " and " + shown(folders[i]) + ")");
  }
  std::string missing;
  std::size_t n_missing = 0;
  for (std::size_t k = 0; k < a.shard.count; ++k)
    if (!seen.count(k) && ++n_missing <= 10) missing += (missing.empty() ? "" : ", ") + std::to_string(k);
  if (n_missing)
    throw std::invalid_argument("merge: " + std::to_string(n_missing) + " of " + std::to_string(a.shard.count) +
                                " parts missing (shard " + missing + (n_missing > 10 ? ", ..." : "") + " of " +
                                std::to_string(a.shard.count) + ")");
}

std::vector<PartManifest> merge_part_files(const std::vector<std::string>& folders, const std::string& output,
                                           const MergeFinish& finish) {
  std::vector<PartManifest> parts;
  for (const auto& f : folders) parts.push_back(read_part_manifest(f));
  check_parts(folders, parts);
  for (const auto& f : folders)
    if (fs::exists(output) && fs::equivalent(f, output))
      throw std::invalid_argument("merge: --output " + shown(output) + " is one of the parts");
  std::map<std::string, std::string> owner;  // file -> part folder
  for (std::size_t i = 0; i < parts.size(); ++i)
    for (const auto& rel : parts[i].files) {
      const auto [it, fresh] = owner.emplace(rel, folders[i]);
      if (!fresh)
        throw std::invalid_argument("merge: " + rel + " is in two parts (" + shown(it->second) + " and " + shown(folders[i]) + ")");
    }
  OutputRun run(output);
  for (const auto& [rel, folder] : owner) {
    const fs::path from = fs::path(folder) / rel, to = run.path(rel);
    if (!fs::is_regular_file(from))
      throw std::runtime_error(from.string() + ": listed in the part's " + kPartManifestName + " but missing");
    fs::create_directories(to.parent_path());
    fs::copy_file(from, to);
  }
  std::vector<PartManifest> ordered(parts.size());
  for (auto& p : parts) ordered[p.shard.index] = std::move(p);
  if (finish) finish(run, ordered);
  run.commit();
  return ordered;
}

}  // namespace mot3d::io
