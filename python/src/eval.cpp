// mot3d.eval: the evaluators of `mot3d eval`, returning the JSON text of `--json`.
#include "bindings.hpp"

#include "mot3d/eval.hpp"
#include "mot3d/eval/nuscenes.hpp"
#include "mot3d/io/nuscenes_db.hpp"
#include "mot3d/io/nuscenes_submission.hpp"

#include <pybind11/stl.h>

namespace mot3d::python {

void bind_eval(py::module_& m) {
  m.def(
      "_kitti",
      [](const std::string& gt, const std::string& results, const std::vector<std::string>& categories, double iou,
         const std::vector<std::string>& sequences, const std::string& seqmap, bool reproduce_score_drift,
         bool keep_previous_matches, double max_range_m, int max_occlusion, double max_bearing_deg) {
        eval::KittiEvalRequest req;
        req.gt_dir = gt;
        req.results_dir = results;
        req.categories = category_names(categories, "category");
        req.iou_threshold = iou;
        req.sequences = sequences;
        req.seqmap = seqmap;
        req.reproduce_score_drift = reproduce_score_drift;
        req.keep_previous_matches = keep_previous_matches;
        req.max_range_m = max_range_m;
        req.max_occlusion = max_occlusion;
        req.max_bearing_deg = max_bearing_deg;
        py::gil_scoped_release unlocked;
        return eval::report_to_json(eval::evaluate_kitti(req));
      },
      py::arg("gt"), py::arg("results"), py::arg("categories"), py::arg("iou"), py::arg("sequences"),
      py::arg("seqmap"), py::arg("reproduce_score_drift"), py::arg("keep_previous_matches"), py::arg("max_range_m"),
      py::arg("max_occlusion"), py::arg("max_bearing_deg"));
  m.def(
      "_nuscenes",
      [](const std::string& dataroot, const std::string& version, const std::string& results,
         const std::vector<std::string>& scenes, const std::string& split) {
        if (!scenes.empty() && !split.empty()) throw std::invalid_argument("scenes and split exclude each other");
        py::gil_scoped_release unlocked;
        const io::nuscenes::Database db = io::nuscenes::load_database(dataroot, version);
        const io::nuscenes::Submission sub = io::nuscenes::read_submission(results, io::nuscenes::SubmissionKind::Tracking, db);
        const std::vector<int> selected = io::nuscenes::select_scenes(db, scenes, split);
        return eval::nuscenes::tracking_result_json(eval::nuscenes::evaluate_tracking(db, sub, selected, {}, scenes.empty()));
      },
      py::arg("dataroot"), py::arg("version"), py::arg("results"), py::arg("scenes"), py::arg("split"));
}

}  // namespace mot3d::python
