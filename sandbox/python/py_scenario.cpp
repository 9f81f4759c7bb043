// carry.Scenario and carry.load: a validated scenario, read from a file, a dict or YAML
// text, written back as the YAML that `carry run` accepts.
#include <pybind11/stl.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "sandbox/python/bindings.h"
#include "sandbox/model/scenario_loader.h"
#include "sandbox/model/scenario_writer.h"

namespace carry::python {

namespace {

using carry::sandbox::Scenario;

// A plain YAML scalar as Python's null, bool, int, float or str (quoted ones stay str).
py::object scalar(const YAML::Node& n) {
  const std::string& t = n.Scalar();
  if (n.Tag() == "!") return py::str(t);  // quoted in the text
  if (t == "~" || t == "null" || t.empty()) return py::none();
  if (t == "true") return py::bool_(true);
  if (t == "false") return py::bool_(false);
  char* end = nullptr;
  const long long i = std::strtoll(t.c_str(), &end, 10);
  if (end && *end == '\0') return py::int_(i);
  const double d = std::strtod(t.c_str(), &end);
  if (end && *end == '\0') return py::float_(d);
  if (t == ".inf") return py::float_(INFINITY);
  if (t == "-.inf") return py::float_(-INFINITY);
  if (t == ".nan") return py::float_(NAN);
  return py::str(t);
}

py::object to_python(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: {
      py::dict d;
      for (const auto& kv : n) d[to_python(kv.first)] = to_python(kv.second);
      return std::move(d);
    }
    case YAML::NodeType::Sequence: {
      py::list l;
      for (const auto& e : n) l.append(to_python(e));
      return std::move(l);
    }
    case YAML::NodeType::Scalar:
      return scalar(n);
    default:
      return py::none();
  }
}

std::vector<std::string> joined(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

void bind_scenario(py::module_& m) {
  py::class_<Scenario>(m, "Scenario", R"(A validated scenario: payload, robots, floor, controller, task, course,
sensing, avoidance, planner, simulation and outputs, as a scenario file gives them
(docs/scenarios.md). Make one with carry.load(path), Scenario.from_dict(d) or
Scenario.from_yaml(text); change it with with_set({...}). Bad keys or values raise
carry.InputError with the CLI's message (file:line:col: key.path: ...).)")
      .def_static(
          "from_yaml",
          [](const std::string& text, const std::string& name, const py::object& set) {
            return carry::sandbox::parse_scenario(text, name, overrides_from(set));
          },
          py::arg("text"), py::arg("name") = "<text>", py::arg("set") = py::none(),
          "A scenario from the text of a scenario file; `name` stands for the file in messages.")
      .def_static(
          "from_dict",
          [](const py::dict& d, const py::object& set) {
            // JSON is YAML: the dict is read exactly as the same keys in a file would be.
            const std::string text = py::module_::import("json").attr("dumps")(d, py::arg("indent") = 1).cast<std::string>();
            return carry::sandbox::parse_scenario(text, "<dict>", overrides_from(set));
          },
          py::arg("d"), py::arg("set") = py::none(),
          "A scenario from a dict with a scenario file's keys, e.g. {'robots': {'count': 4}}.")
      .def(
          "with_set",
          [](const Scenario& s, const py::object& set) {
            const std::vector<std::string> more = overrides_from(set);
            Scenario out = carry::sandbox::parse_scenario(carry::sandbox::scenario_yaml(s),
                                                          s.source.empty() ? "<scenario>" : s.source, more);
            out.source = s.source;
            out.overrides = joined(s.overrides, more);
            return out;
          },
          py::arg("set"),
          "A copy with key paths set, as `carry run --set key=value` does: with_set({'controller.k': 0.3}).")
      .def("to_yaml", &carry::sandbox::scenario_yaml,
           "The scenario as YAML that `carry run` accepts, every value explicit.")
      .def(
          "save", [](const Scenario& s, const py::object& path) { carry::sandbox::save_scenario(s, path_of(path)); },
          py::arg("path"),
           "Writes to_yaml() to `path`, with the comments of the file it came from.")
      .def(
          "to_dict", [](const Scenario& s) { return to_python(YAML::Load(carry::sandbox::scenario_yaml(s))); },
          "The scenario as nested dicts and lists, with every value explicit (what to_yaml() writes).")
      .def_property_readonly("source", [](const Scenario& s) { return s.source; }, "The file it came from.")
      .def_property_readonly("name", [](const Scenario& s) { return s.name; })
      .def_property_readonly("overrides", [](const Scenario& s) { return s.overrides; },
                             "The key=value overrides applied, in order.")
      .def_property_readonly("robots", [](const Scenario& s) { return s.robots.attach.size(); }, "How many robots.")
      .def_property_readonly("controller", [](const Scenario& s) { return s.controller.gains.law; },
                             "The control law's name.")
      .def_property_readonly("avoidance",
                             [](const Scenario& s) { return s.avoidance.enabled ? s.avoidance.law : std::string(); },
                             "The avoidance law's name, '' with avoidance off.")
      .def_property_readonly("duration", [](const Scenario& s) { return s.simulation.duration; }, "[s]")
      .def_property_readonly("dt", [](const Scenario& s) { return s.simulation.dt; }, "The physics step [s].")
      .def_property_readonly("seed", [](const Scenario& s) { return s.simulation.seed; })
      .def("__repr__", [](const Scenario& s) {
        std::ostringstream o;
        o << "<carry.Scenario " << (s.name.empty() ? "(unnamed)" : s.name) << ": " << s.robots.attach.size()
          << " robots, " << s.controller.gains.law << " law, " << s.simulation.duration << " s>";
        return o.str();
      });

  m.def(
      "load",
      [](const py::object& path, const py::object& set) {
        return carry::sandbox::load_scenario(path_of(path), overrides_from(set));
      },
      py::arg("path"), py::arg("set") = py::none(),
      R"(Loads a scenario file, with key paths set as `carry run --set` does:
carry.load("assets/scenarios/paper_n6.yaml", set={"controller.k": 0.3}).
Raises carry.InputError (file:line:col: key.path: why) for a bad file.)");
}

}  // namespace carry::python
