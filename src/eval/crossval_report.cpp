// JSON and Markdown renderings of a CrossvalReport.
#include "mot3d/eval/crossval.hpp"

#include "mot3d/io/text_format.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <map>

namespace mot3d::eval {

namespace {

using nlohmann::ordered_json;

ordered_json score_json(const FoldScore& f) {
  return ordered_json{{"sAMOTA", f.samota}, {"MOTA", f.mota}, {"IDS", f.ids},
                      {"HOTA", f.hota},     {"LocA", f.loca}, {"GT_counted", f.gt_counted}};
}

ordered_json summary_json(const Summary& s) {
  return ordered_json{{"mean", s.mean}, {"worst", s.worst}, {"spread", s.spread}};
}

ordered_json paired_json(const PairedStats& p) {
  return ordered_json{{"folds", p.folds},
                      {"won", p.won},
                      {"lost", p.lost},
                      {"tied", p.tied},
                      {"mean_difference", p.mean_difference},
                      {"interval", {p.interval.lower, p.interval.upper}}};
}

ordered_json cell_json(const CellReport& c, const CrossvalSetup& setup) {
  ordered_json folds = ordered_json::array();
  for (std::size_t i = 0; i < c.folds.size(); ++i) {
    ordered_json f = score_json(c.held_out[i]);
    f["fold"] = setup.folds[static_cast<std::size_t>(c.folds[i])].name;
    folds.push_back(f);
  }
  ordered_json j{{"cell", cell_name(c.cell)},
                 {"class", to_string(c.cell.category)},
                 {"iou", c.cell.iou},
                 {"folds", folds},
                 {"sAMOTA", summary_json(c.samota)},
                 {"MOTA", summary_json(c.mota)},
                 {"IDS", summary_json(c.ids)},
                 {"HOTA", summary_json(c.hota)},
                 {"LocA", summary_json(c.loca)},
                 {"pooled", score_json(c.pooled)}};
  if (c.has_versus && !c.held_out.empty())
    j["versus_base"] = ordered_json{{"sAMOTA", paired_json(c.samota_vs_base)},
                                    {"HOTA", paired_json(c.hota_vs_base)},
                                    {"LocA", paired_json(c.loca_vs_base)}};
  return j;
}

std::string won_lost(const CellReport& c) {
  if (!c.has_versus || c.held_out.empty()) return "— | —";
  const PairedStats& p = c.samota_vs_base;
  return io::format_text("%d–%d | %+.2f [%+.2f, %+.2f]", p.won, p.lost, p.mean_difference, p.interval.lower,
                         p.interval.upper);
}

void table_row(std::string& out, const CellReport& c, const std::string& label) {
  io::append_format(out, "| %s | %zu | %s | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.0f | %.2f | %.2f | %.2f | %.2f "
                         "| %.2f | %s | %.2f | %.2f | %.2f | %.2f |\n",
                    cell_name(c.cell).c_str(), c.folds.size(), label.c_str(), c.samota.mean, c.samota.worst,
                    c.samota.spread, c.mota.mean, c.mota.worst, c.mota.spread, c.ids.mean, c.ids.worst, c.hota.mean,
                    c.hota.worst, c.hota.spread, c.loca.mean, c.loca.worst, won_lost(c).c_str(), c.pooled.samota,
                    c.pooled.mota, c.pooled.hota, c.pooled.loca);
}

// "ab3dmot 6, ground 3": the picks counted, in candidate order.
std::string picks_text(const SelectedReport& s, const CrossvalReport& r) {
  std::string out;
  for (const auto& c : r.candidates) {
    const auto times = std::count(s.picks.begin(), s.picks.end(), c.label);
    if (times > 0) out += (out.empty() ? "" : ", ") + c.label + " " + std::to_string(times);
  }
  return out;
}

}  // namespace

std::string crossval_report_json(const CrossvalReport& r, const std::string& header_json) {
  ordered_json j;
  j["format"] = "mot3d-crossval-report";
  j["version"] = 1;
  j["run"] = header_json.empty() ? ordered_json::object() : ordered_json::parse(header_json);
  j["protocol"] = r.setup.groups ? "leave-one-group-out" : "leave-one-sequence-out";
  ordered_json folds = ordered_json::array();
  for (const auto& f : r.setup.folds) folds.push_back({{"name", f.name}, {"sequences", f.sequences}});
  j["folds"] = folds;
  ordered_json cells = ordered_json::array();
  for (const auto& c : r.setup.cells) cells.push_back(cell_name(c));
  j["cells"] = cells;
  j["base"] = r.candidates.at(r.setup.base).label;
  j["bootstrap"] = {{"resamples", r.setup.bootstrap.resamples}, {"seed", r.setup.bootstrap.seed},
                    {"generator", "splitmix64"}, {"interval", "percentile 95 %"}};
  j["rule"] = "admit when the paired sAMOTA difference averaged over the cells is positive with its 95 % interval "
              "above 0, and no cell's interval lies wholly below 0";
  ordered_json cands = ordered_json::array();
  for (const auto& c : r.candidates) {
    ordered_json cj{{"label", c.label}};
    ordered_json cc = ordered_json::array();
    for (const auto& cell : c.cells) cc.push_back(cell_json(cell, r.setup));
    cj["cells"] = cc;
    if (c.has_decision) {
      cj["averaged_difference"] = {{"cells", c.averaged.cells},
                                   {"mean_difference", c.averaged.mean_difference},
                                   {"interval", {c.averaged.interval.lower, c.averaged.interval.upper}}};
      cj["admitted"] = c.decision.admitted;
      cj["why"] = c.decision.reason;
    }
    cands.push_back(cj);
  }
  j["candidates"] = cands;
  ordered_json sel = ordered_json::array();
  for (const auto& s : r.selected) {
    ordered_json sj = cell_json(s.cell, r.setup);
    sj["picks"] = s.picks;
    sel.push_back(sj);
  }
  j["selected"] = sel;
  j["warnings"] = r.warnings;
  return j.dump(1) + "\n";
}

std::string format_crossval_table(const CrossvalReport& r) {
  std::string out;
  const auto& base = r.candidates.at(r.setup.base).label;
  io::append_format(out, "Leave-one-%s-out, %zu folds; base `%s`. Values in %% (IDS: counts, worst = highest); "
                         "won-lost and delta: paired sAMOTA against the base [95 %% bootstrap interval, %d resamples, "
                         "seed %llu]; pooled: all sequences evaluated together.\n\n",
                    r.setup.groups ? "group" : "sequence", r.setup.folds.size(), base.c_str(), r.setup.bootstrap.resamples,
                    static_cast<unsigned long long>(r.setup.bootstrap.seed));
  out += "| cell | folds | candidate | sAMOTA mean | worst | spread | MOTA mean | worst | spread | IDS mean | worst "
         "| HOTA mean | worst | spread | LocA mean | worst | won-lost | delta [95% interval] | pooled sAMOTA "
         "| pooled MOTA | pooled HOTA | pooled LocA |\n";
  out += "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (std::size_t cell = 0; cell < r.setup.cells.size(); ++cell) {
    for (const auto& c : r.candidates) table_row(out, c.cells[cell], c.label);
    if (cell < r.selected.size())
      table_row(out, r.selected[cell].cell, "selected (" + picks_text(r.selected[cell], r) + ")");
  }
  out += "\nCross-validated sAMOTA mean per cell (folds won–lost against the base), HOTA and LocA means of each "
         "class, and the rule's decision:\n\n| candidate |";
  std::string rule = "|---|";
  for (const auto& cell : r.setup.cells) {
    out += " " + cell_name(cell) + " |";
    rule += "---:|";
  }
  std::map<Category, std::size_t> first;
  for (std::size_t i = 0; i < r.setup.cells.size(); ++i) first.emplace(r.setup.cells[i].category, i);
  std::vector<std::size_t> hota_cells;
  for (std::size_t i = 0; i < r.setup.cells.size(); ++i)
    if (first.at(r.setup.cells[i].category) == i) hota_cells.push_back(i);
  for (std::size_t i : hota_cells) {
    out += std::string(" HOTA / LocA ") + to_string(r.setup.cells[i].category) + " |";
    rule += "---:|";
  }
  out += " mean difference [95% interval] | admitted |\n" + rule + "---:|---|\n";
  for (const auto& c : r.candidates) {
    out += "| " + c.label + " |";
    for (const auto& cell : c.cells) {
      io::append_format(out, " %.2f", cell.samota.mean);
      if (cell.has_versus && !cell.held_out.empty())
        io::append_format(out, " (%d–%d)", cell.samota_vs_base.won, cell.samota_vs_base.lost);
      out += " |";
    }
    for (std::size_t i : hota_cells) io::append_format(out, " %.2f / %.2f |", c.cells[i].hota.mean, c.cells[i].loca.mean);
    if (c.has_decision)
      io::append_format(out, " %+.2f [%+.2f, %+.2f] | %s: %s |\n", c.averaged.mean_difference, c.averaged.interval.lower,
                        c.averaged.interval.upper, c.decision.admitted ? "yes" : "no", c.decision.reason.c_str());
    else
      out += " — | base |\n";
  }
  for (const auto& w : r.warnings) out += "\nwarning: " + w;
  if (!r.warnings.empty()) out += "\n";
  return out;
}

}  // namespace mot3d::eval
