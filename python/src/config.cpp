// TrackerConfig: presets, YAML files and `--set`-style overrides, all through the io
// library's functions that `mot3d track` uses.
#include "bindings.hpp"

#include "mot3d/io/config_yaml.hpp"
#include "mot3d/names.hpp"

namespace mot3d::python {

namespace {

// The text a value has on the command line: Python's bools are YAML's true/false and
// repr() of a float reads back to the same double.
std::string override_text(py::handle value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value)) return py::repr(value).cast<std::string>();
  throw py::type_error("value must be a str, bool, int or float, got " +
                       std::string(py::str(py::type::of(value).attr("__name__"))));
}

}  // namespace

void bind_config(py::module_& m) {
  py::class_<TrackerConfig>(m, "TrackerConfig", R"doc(
Tracker configuration (the C++ TrackerConfig).

Build one with TrackerConfig.preset(name) or TrackerConfig.from_yaml(path), then change
fields with cfg.set(key, value), which takes the keys of `mot3d track --set key=value`
(e.g. "classes.Car.beta", "solver", "output.score") and raises the same errors.
)doc")
      .def(py::init([] { return kitti_preset(); }), "The kitti preset.")
      .def_static("preset", &preset, py::arg("name"),
                  "One of the named presets: 'kitti', 'ground', 'seed' or 'nuscenes'. ValueError for others.")
      .def_static("from_yaml", &io::load_tracker_config, py::arg("path"),
                  "Loads a YAML file (examples/config/*.yaml); its `preset` key is the base. "
                  "mot3d.ParseError (a ValueError) names the file and line of a bad key or value.")
      .def(
          "set",
          [](TrackerConfig& self, const std::string& key, py::handle value) -> TrackerConfig& {
            io::apply_override(self, key + "=" + override_text(value));
            return self;
          },
          py::arg("key"), py::arg("value"), py::return_value_policy::reference_internal,
          "Sets one field by its dotted key, as `mot3d track --set key=value` does; returns self. "
          "ValueError for an unknown key or a bad value, with the CLI's message.")
      .def("validate", &validate, "Raises ValueError when a field is out of range (Tracker() checks this too).")
      .def("to_yaml", &io::tracker_config_to_yaml, "The whole configuration as YAML text (readable by from_yaml).")
      .def_property_readonly("predict_dt", [](const TrackerConfig& c) { return c.predict_dt; },
                             "Seconds ahead of the reported prediction (predicted_xy).")
      .def("__copy__", [](const TrackerConfig& c) { return TrackerConfig(c); })
      .def("__deepcopy__", [](const TrackerConfig& c, py::dict) { return TrackerConfig(c); }, py::arg("memo"))
      .def("__repr__", [](const TrackerConfig& c) {
        return std::string("<mot3d.TrackerConfig solver=") + name_in(solver_names(), c.solver) +
               " termination=" + name_in(termination_names(), c.termination) + " (to_yaml() shows every field)>";
      });
}

}  // namespace mot3d::python
