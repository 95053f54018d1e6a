// The run description, the work list and the shard parts of a cross-validation.
#include "mot3d/eval/crossval_parts.hpp"

#include "mot3d/io/sequence.hpp"
#include "mot3d/io/errors.hpp"
#include "mot3d/io/input_file.hpp"
#include "mot3d/io/limits.hpp"
#include "mot3d/io/text_format.hpp"
#include "mot3d/strings.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <map>

namespace mot3d::eval {

namespace {

using nlohmann::ordered_json;

ordered_json run_to_json(const CrossvalRun& r) {
  const CrossvalSetup& s = r.setup;
  ordered_json folds = ordered_json::array();
  for (const auto& f : s.folds) folds.push_back({{"name", f.name}, {"sequences", f.sequences}});
  ordered_json cells = ordered_json::array();
  for (const auto& c : s.cells) cells.push_back(cell_name(c));
  ordered_json cands = ordered_json::array();
  for (const auto& c : r.candidates) {
    ordered_json cj{{"label", c.label}};
    if (c.is_results()) cj["results"] = c.results_dir;
    else cj["config"] = c.config_yaml;
    cands.push_back(cj);
  }
  return ordered_json{{"gt", s.gt_dir},
                      {"detections", r.detections},
                      {"calib", r.calib},
                      {"poses", r.poses},
                      {"frame_rate", r.frame_rate},
                      {"sequences", s.sequences},
                      {"groups", s.groups},
                      {"folds", folds},
                      {"cells", cells},
                      {"base", s.base},
                      {"bootstrap", {{"resamples", s.bootstrap.resamples}, {"seed", s.bootstrap.seed}}},
                      {"candidates", cands}};
}

CrossvalRun run_from_json(const ordered_json& j, const std::string& source) {
  CrossvalRun r;
  CrossvalSetup& s = r.setup;
  s.gt_dir = j.at("gt").get<std::string>();
  r.detections = j.at("detections").get<std::string>();
  r.calib = j.at("calib").get<std::string>();
  r.poses = j.at("poses").get<std::string>();
  r.frame_rate = j.at("frame_rate").get<double>();
  s.sequences = j.at("sequences").get<std::vector<std::string>>();
  s.groups = j.at("groups").get<bool>();
  for (const auto& f : j.at("folds"))
    s.folds.push_back({f.at("name").get<std::string>(), f.at("sequences").get<std::vector<std::string>>()});
  for (const auto& c : j.at("cells")) s.cells.push_back(parse_cell(c.get<std::string>(), source));
  s.base = j.at("base").get<std::size_t>();
  s.bootstrap.resamples = j.at("bootstrap").at("resamples").get<int>();
  s.bootstrap.seed = j.at("bootstrap").at("seed").get<std::uint64_t>();
  for (const auto& c : j.at("candidates")) {
    CrossvalCandidateSpec spec;
    spec.label = c.at("label").get<std::string>();
    if (c.contains("results")) spec.results_dir = c.at("results").get<std::string>();
    else spec.config_yaml = c.at("config").get<std::string>();
    r.candidates.push_back(std::move(spec));
  }
  if (r.candidates.empty() || s.base >= r.candidates.size()) throw io::ParseError(source, 0, "no candidate or no base");
  return r;
}

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

}  // namespace

std::string crossval_run_json(const CrossvalRun& run) { return run_to_json(run).dump(); }

CrossvalRun crossval_run_from_json(const std::string& text, const std::string& source) {
  try {
    return run_from_json(ordered_json::parse(text), source);
  } catch (const nlohmann::json::exception& e) {
    throw io::ParseError(source, 0, std::string("not a cross-validation run description: ") + e.what());
  } catch (const std::invalid_argument& e) {
    throw io::ParseError(source, 0, e.what());
  }
}

std::string crossval_fingerprint(const CrossvalRun& run) {
  return io::format_text("%016llx", static_cast<unsigned long long>(fnv1a(crossval_run_json(run))));
}

std::vector<CrossvalItem> crossval_items(const CrossvalRun& run) {
  std::vector<CrossvalItem> out;
  for (std::size_t c = 0; c < run.candidates.size(); ++c)
    for (std::size_t s = 0; s < run.setup.sequences.size(); ++s) out.push_back({c, s});
  return out;
}

std::string crossval_part_file_name(const Shard& shard) {
  return "crossval-part-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) + ".json";
}

std::string crossval_part_json(const CrossvalPart& part) {
  ordered_json items = ordered_json::array();
  for (const auto& it : crossval_items(part.run))
    items.push_back({part.run.candidates[it.candidate].label, part.run.setup.sequences[it.sequence]});
  ordered_json results = ordered_json::array();
  for (const auto& [k, text] : part.results) results.push_back({{"item", k}, {"results", text}});
  ordered_json j{{"format", "mot3d-crossval-part"},
                 {"version", 1},
                 {"shard", part.shard.text()},
                 {"fingerprint", part.fingerprint},
                 {"run", run_to_json(part.run)},
                 {"items", items},
                 {"results", results}};
  return j.dump(1) + "\n";
}

CrossvalPart read_crossval_part(const std::string& path) {
  const std::string text = io::read_input_file(path, io::limits::kMaxTextFileBytes);
  CrossvalPart p;
  p.path = path;
  try {
    const ordered_json j = ordered_json::parse(text);
    if (j.at("format").get<std::string>() != "mot3d-crossval-part")
      throw io::ParseError(path, 0, "not a mot3d crossval part (format '" + j.at("format").get<std::string>() + "')");
    if (j.at("version").get<int>() != 1)
      throw io::ParseError(path, 0, "crossval part version " + std::to_string(j.at("version").get<int>()) +
                                        " is not supported: this build reads version 1");
    p.shard = parse_shard(j.at("shard").get<std::string>(), path + ": shard");
    p.run = run_from_json(j.at("run"), path);
    p.fingerprint = j.at("fingerprint").get<std::string>();
    if (p.fingerprint != crossval_fingerprint(p.run))
      throw io::ParseError(path, 0, "fingerprint " + p.fingerprint + " does not match the part's own run description "
                                    "(edited or damaged)");
    const std::size_t n = crossval_items(p.run).size();
    for (const auto& r : j.at("results")) {
      const std::size_t k = r.at("item").get<std::size_t>();
      if (k >= n || !p.shard.owns(k))
        throw io::ParseError(path, 0, "item " + std::to_string(k) + " is not one of shard " + p.shard.text() + "'s items");
      if (!p.results.empty() && p.results.back().first >= k)
        throw io::ParseError(path, 0, "items out of order or repeated at item " + std::to_string(k));
      p.results.emplace_back(k, r.at("results").get<std::string>());
    }
  } catch (const nlohmann::json::exception& e) {
    throw io::ParseError(path, 0, std::string("not a mot3d crossval part: ") + e.what());
  } catch (const std::invalid_argument& e) {
    throw io::ParseError(path, 0, e.what());
  }
  return p;
}

std::vector<std::string> crossval_part_files(const std::string& dir) {
  namespace fs = std::filesystem;
  if (fs::is_regular_file(dir)) return {dir};
  if (!fs::is_directory(dir)) throw io::ParseError(dir, 0, "no such part file or folder");
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && starts_with(name, "crossval-part-") && ends_with(name, ".json"))
      out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  if (out.empty()) throw io::ParseError(dir, 0, "no crossval-part-*.json file");
  return out;
}

std::vector<std::string> merge_crossval_parts(const std::vector<CrossvalPart>& parts) {
  if (parts.empty()) throw std::invalid_argument("--merge: no part");
  const CrossvalPart& first = parts.front();
  std::map<std::size_t, const CrossvalPart*> by_index;
  for (const auto& p : parts) {
    if (p.fingerprint != first.fingerprint)
      throw std::invalid_argument(p.path + ": part of another run (fingerprint " + p.fingerprint + ", " + first.path +
                                  " has " + first.fingerprint + "): different arguments or data");
    if (p.shard.count != first.shard.count)
      throw std::invalid_argument(p.path + ": shard " + p.shard.text() + " of " + std::to_string(p.shard.count) +
                                  " parts, " + first.path + " is of " + std::to_string(first.shard.count));
    const auto [it, fresh] = by_index.emplace(p.shard.index, &p);
    if (!fresh) throw std::invalid_argument("shard " + p.shard.text() + " given twice: " + it->second->path + " and " + p.path);
  }
  if (by_index.size() != first.shard.count) {
    std::string missing;
    int listed = 0;
    for (std::size_t i = 0; i < first.shard.count && listed < 20; ++i)
      if (!by_index.count(i)) {
        missing += (missing.empty() ? "" : ", ") + Shard{i, first.shard.count}.text();
        ++listed;
      }
    throw std::invalid_argument("--merge: " + std::to_string(first.shard.count - by_index.size()) + " of " +
                                std::to_string(first.shard.count) + " parts missing: " + missing);
  }
  const std::size_t n = crossval_items(first.run).size();
  std::vector<std::string> texts(n);
  std::vector<bool> seen(n, false);
  for (const auto& p : parts)
    for (const auto& [k, text] : p.results) {
      texts[k] = text;
      seen[k] = true;
    }
  for (std::size_t k = 0; k < n; ++k)
    if (!seen[k])
      throw std::invalid_argument(by_index.at(k % first.shard.count)->path + ": item " + std::to_string(k) +
                                  " missing (an incomplete part)");
  return texts;
}

std::vector<CandidateResults> crossval_candidate_results(const CrossvalRun& run, const std::vector<std::string>& texts) {
  const auto items = crossval_items(run);
  if (texts.size() != items.size()) throw std::invalid_argument("crossval: one result text per item");
  std::vector<CandidateResults> out(run.candidates.size());
  for (std::size_t c = 0; c < out.size(); ++c) {
    out[c].label = run.candidates[c].label;
    out[c].per_sequence.resize(run.setup.sequences.size());
  }
  for (std::size_t k = 0; k < items.size(); ++k) {
    const auto& spec = run.candidates[items[k].candidate];
    const std::string file = io::sequence_file_name(run.setup.sequences[items[k].sequence], io::SequenceFile::Text);
    const std::string name = (spec.is_results() ? spec.results_dir : spec.label) + "/" + file;
    out[items[k].candidate].per_sequence[items[k].sequence] = io::parse_kitti_tracking(texts[k], name);
  }
  return out;
}

}  // namespace mot3d::eval
