// PYBIND11_MODULE: carry's version, its input errors as carry.InputError, and the
// bindings of each part (bindings.h).
#include <pybind11/pybind11.h>

#include <stdexcept>

#include "sandbox/python/bindings.h"
#include "planning/planning_problem.h"
#include "sandbox/app/drawing_module.h"
#include "sandbox/model/input_error.h"
#include "sandbox/model/version.h"
#include "sandbox/run/run.h"

namespace carry::python {

std::vector<std::string> overrides_from(const py::object& set) {
  std::vector<std::string> out;
  if (set.is_none()) return out;
  if (!py::isinstance<py::dict>(set)) throw py::type_error("set: a dict of key paths and values, e.g. {\"controller.k\": 0.3}");
  const auto dumps = py::module_::import("json").attr("dumps");
  for (const auto& [key, value] : set.cast<py::dict>()) {
    if (!py::isinstance<py::str>(key)) throw py::type_error("set: keys are key paths such as \"controller.k\"");
    out.push_back(key.cast<std::string>() + "=" + dumps(value).cast<std::string>());
  }
  return out;
}

std::string path_of(const py::object& path) {
  return py::module_::import("os").attr("fspath")(path).cast<std::string>();
}

py::object from_json(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

}  // namespace carry::python

PYBIND11_MODULE(_carry, m) {
  namespace py = pybind11;
  using namespace carry::python;
  m.doc() = "carry's C++ core; use the package `carry`, which wraps it.";
  m.attr("__version__") = carry::sandbox::kVersion;
  // One exception type for what the user got wrong: a bad file, key, value or option, with
  // the same message as the CLI's (FILE:LINE:COL: key.path: ...). A C++ std::invalid_argument
  // (a law's parameter checked outside a file) is a ValueError, pybind11's default.
  py::register_exception<carry::sandbox::InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<carry::sandbox::OutputError>(m, "OutputError", PyExc_OSError);
  py::register_exception<carry::planning::PlanningError>(m, "PlanningError", PyExc_RuntimeError);
  m.def("_set_drawing_module", &carry::sandbox::set_drawing_module_path, py::arg("path"),
        "Where the drawing module (carry_drawing.so) is; the package sets it on import.");
  bind_scenario(m);
  bind_simulation(m);
  bind_run(m);
  bind_laws(m);
}
