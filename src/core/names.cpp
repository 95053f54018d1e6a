#include "mot3d/names.hpp"
#include "mot3d/strings.hpp"

namespace mot3d {

std::string display_name(std::string_view name) {
  std::string s(name);
  for (char& c : s)
    if (c == '_') c = ' ';
  return s;
}

const NameTable<Category>& category_names() {
  static const NameTable<Category> t{{"Car", Category::Car}, {"Pedestrian", Category::Pedestrian}, {"Cyclist", Category::Cyclist}};
  return t;
}

const NameTable<MotionModelKind>& motion_model_names() {
  static const NameTable<MotionModelKind> t{{"ctrv", MotionModelKind::CTRV},
                                                  {"cv", MotionModelKind::CV},
                                                  {"seed_ctrv", MotionModelKind::SeedCtrv},
                                                  {"seed_cv", MotionModelKind::SeedCv}};
  return t;
}

const NameTable<LapSolverKind>& solver_names() {
  static const NameTable<LapSolverKind> t{{"greedy", LapSolverKind::Greedy}, {"hungarian", LapSolverKind::Hungarian}};
  return t;
}

const NameTable<TerminationCost>& termination_names() {
  static const NameTable<TerminationCost> t{{"seed", TerminationCost::SeedCode}, {"paper", TerminationCost::Paper}};
  return t;
}

const NameTable<ReportScore>& score_names() {
  static const NameTable<ReportScore> t{
      {"detection", ReportScore::Detection}, {"confidence", ReportScore::Confidence}, {"product", ReportScore::Product},
      {"mean_detection", ReportScore::MeanDetection}};
  return t;
}

const NameTable<SizeAffinityForm>& size_form_names() {
  static const NameTable<SizeAffinityForm> t{{"product", SizeAffinityForm::Product}, {"sum", SizeAffinityForm::Sum}};
  return t;
}

const NameTable<SizeUpdate>& size_update_names() {
  static const NameTable<SizeUpdate> t{{"window_mean", SizeUpdate::WindowMean}, {"recursive", SizeUpdate::Recursive}};
  return t;
}

const NameTable<TrackletAffinity>& tracklet_affinity_names() {
  static const NameTable<TrackletAffinity> t{{"filter", TrackletAffinity::Filter},
                                             {"mean_velocity", TrackletAffinity::MeanVelocity}};
  return t;
}

const NameTable<PositionAffinity>& position_affinity_names() {
  static const NameTable<PositionAffinity> t{{"mahalanobis", PositionAffinity::Mahalanobis},
                                             {"giou", PositionAffinity::Giou}};
  return t;
}

const NameTable<ImageBoxSource>& image_box_names() {
  static const NameTable<ImageBoxSource> t{{"detection", ImageBoxSource::Detection},
                                           {"projection", ImageBoxSource::Projection}};
  return t;
}

const NameTable<ReportedBox>& reported_box_names() {
  static const NameTable<ReportedBox> t{{"filter", ReportedBox::Filter}, {"detection", ReportedBox::Detection},
                                        {"blend", ReportedBox::Blend}};
  return t;
}

const NameTable<TraceEvent>& trace_event_names() {
  static const NameTable<TraceEvent> t{{"local_match", TraceEvent::LocalMatch}, {"extend", TraceEvent::Extend},
                                       {"merge", TraceEvent::Merge},            {"terminate", TraceEvent::Terminate},
                                       {"birth", TraceEvent::Birth},            {"missed", TraceEvent::Missed}};
  return t;
}

const NameTable<TraceBlock>& trace_block_names() {
  static const NameTable<TraceBlock> t{{"local", TraceBlock::Local}, {"merge", TraceBlock::Merge},
                                       {"terminate", TraceBlock::Terminate}, {"extend", TraceBlock::Extend}};
  return t;
}

const char* to_string(Category c) { return c == Category::Unknown ? "Unknown" : name_in(category_names(), c); }

Category category_from_string(const std::string& s) {
  const std::string l = to_lower(s);
  for (const auto& [name, c] : category_names())
    if (to_lower(name) == l) return c;
  return Category::Unknown;
}

const char* to_string(TraceEvent e) { return name_in(trace_event_names(), e); }

std::string to_string(const TraceLabel& label) {
  return (label.is_tracklet() ? "t" : "d") + std::to_string(label.value);
}

std::optional<TraceLabel> trace_label_from_string(const std::string& s) {
  if (s.size() < 2 || (s[0] != 't' && s[0] != 'd') || s.size() > 19) return std::nullopt;
  std::int64_t v = 0;
  for (std::size_t i = 1; i < s.size(); ++i) {
    if (s[i] < '0' || s[i] > '9') return std::nullopt;
    v = v * 10 + (s[i] - '0');
  }
  return s[0] == 't' ? TraceLabel::tracklet(v) : TraceLabel::detection(v);
}

}  // namespace mot3d
