// The evaluator's JSON report, read back for plotting (see src/eval/report.cpp for the writer).
#include "mot3d/io/eval_json.hpp"

#include "mot3d/io/errors.hpp"
#include "mot3d/strings.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

namespace mot3d::io {

namespace {

using nlohmann::json;

struct Reader {
  const std::string& path;

  [[noreturn]] void fail(const std::string& what) const { throw ParseError(path, 0, what); }

  const json& at(const json& j, const char* key, const std::string& where) const {
    if (!j.is_object() || !j.contains(key)) fail(where + ": missing key '" + key + "'");
    return j.at(key);
  }
  // A fraction: null (written for NaN) reads as NaN; above 1 is an error.
  double fraction(const json& j, const char* key, const std::string& where) const {
    const json& v = at(j, key, where);
    if (v.is_null()) return std::nan("");
    if (!v.is_number()) fail(where + ": '" + key + "' is not a number");
    const double x = v.get<double>();
    if (!(x <= 1.0 + 1e-9)) fail(where + ": '" + key + "' = " + std::to_string(x) + " is not a fraction <= 1");
    return x;
  }
  long count(const json& j, const char* key, const std::string& where) const {
    const json& v = at(j, key, where);
    if (!v.is_number_integer() || v.get<long>() < 0) fail(where + ": '" + key + "' is not a count");
    return v.get<long>();
  }
  std::vector<double> fractions(const json& j, const char* key, const std::string& where) const {
    const json& v = at(j, key, where);
    if (!v.is_array()) fail(where + ": '" + key + "' is not an array");
    std::vector<double> out;
    for (const json& e : v) {
      if (!e.is_number()) fail(where + ": '" + key + "' holds a non-number");
      out.push_back(e.get<double>());
      if (!(out.back() <= 1.0 + 1e-9)) fail(where + ": '" + key + "' holds a value above 1");
    }
    return out;
  }
};

}  // namespace

const EvalClass* EvalResults::find(const std::string& class_name) const {
  for (const auto& c : classes)
    if (c.name == class_name) return &c;
  return nullptr;
}

EvalResults read_eval_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ParseError(path, 0, "cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  json root;
  try {
    root = json::parse(ss.str());
  } catch (const json::exception& e) {  // parse_error, and out_of_range for a number beyond double (found by fuzzing)
    throw ParseError(path, 0, "not valid JSON: " + bounded_message(e.what(), 2 * kQuotedValueMax));
  }
  const Reader r{path};
  EvalResults out;
  out.path = path;
  const json& classes = r.at(root, "classes", "report");
  if (!classes.is_array() || classes.empty()) r.fail("'classes' is not a non-empty array");
  for (const json& c : classes) {
    EvalClass ec;
    const json& name = r.at(c, "class", "class");
    if (!name.is_string()) r.fail("class name is not a string");
    ec.name = name.get<std::string>();
    const std::string w = "class " + quoted_value(ec.name);
    ec.samota = r.fraction(c, "sAMOTA", w);
    ec.amota = r.fraction(c, "AMOTA", w);
    ec.hota = r.fraction(c, "HOTA", w);
    const json& pts = r.at(c, "recall_points", w);
    if (!pts.is_array()) r.fail(w + ": 'recall_points' is not an array");
    for (const json& p : pts) {
      const std::string pw = w + " recall point";
      EvalRecallPoint e;
      const json& th = r.at(p, "threshold", pw);
      e.threshold = th.is_number() ? th.get<double>() : std::nan("");
      e.recall_point = r.fraction(p, "recall_point", pw);
      e.recall = r.fraction(p, "Recall", pw);
      e.smota = r.fraction(p, "sMOTA", pw);
      e.mota = r.fraction(p, "MOTA", pw);
      e.motp = r.fraction(p, "MOTP", pw);
      e.tp = r.count(p, "TP", pw);
      e.fp = r.count(p, "FP", pw);
      ec.recall_points.push_back(e);
    }
    const json& h = r.at(c, "hota", w);
    ec.alpha = r.fractions(h, "alpha", w + " hota");
    ec.hota_alpha = r.fractions(h, "HOTA_alpha", w + " hota");
    ec.deta_alpha = r.fractions(h, "DetA_alpha", w + " hota");
    ec.assa_alpha = r.fractions(h, "AssA_alpha", w + " hota");
    if (ec.hota_alpha.size() != ec.alpha.size() || ec.deta_alpha.size() != ec.alpha.size() ||
        ec.assa_alpha.size() != ec.alpha.size())
      r.fail(w + ": the per-alpha HOTA arrays differ in length");
    for (const json& s : r.at(c, "per_sequence", w)) {
      EvalSequence es;
      const json& sn = r.at(s, "sequence", w + " per_sequence");
      if (!sn.is_string()) r.fail(w + ": a sequence name is not a string");
      es.name = sn.get<std::string>();
      const std::string sw = w + " sequence " + quoted_value(es.name);
      es.mota = r.fraction(s, "MOTA", sw);
      es.motp = r.fraction(s, "MOTP", sw);
      es.recall = r.fraction(s, "Recall", sw);
      es.ids = r.count(s, "IDS", sw);
      const json& sh = r.at(s, "hota", sw);
      es.hota = r.fraction(sh, "HOTA", sw + " hota");
      es.deta = r.fraction(sh, "DetA", sw + " hota");
      es.assa = r.fraction(sh, "AssA", sw + " hota");
      ec.sequences.push_back(es);
    }
    out.classes.push_back(std::move(ec));
  }
  return out;
}

}  // namespace mot3d::io
