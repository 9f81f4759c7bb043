#pragma once
// carry's Python module (_carry), one binding file per part of the public API:
// scenarios (py_scenario.cpp), the simulation and its state (py_simulation.cpp), whole runs
// and sweeps (py_run.cpp), laws written in Python (py_laws.cpp). The package carry/ around
// it (carry/__init__.py) adds the Python-side conveniences.

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace carry::python {

namespace py = pybind11;

void bind_scenario(py::module_& m);
void bind_simulation(py::module_& m);
void bind_run(py::module_& m);
void bind_laws(py::module_& m);

/// {"controller.k": 0.3} as ["controller.k=0.3"]: each value in JSON, which YAML reads as
/// --set does; None gives none.
std::vector<std::string> overrides_from(const py::object& set);
/// A str or os.PathLike as a path.
std::string path_of(const py::object& path);
/// JSON text as Python objects (json.loads).
py::object from_json(const std::string& text);

}  // namespace carry::python
