// Laws written in Python: a class with act() (and set_params(), estimates(), mode_name())
// registered by name with its parameter table, like a C++ law (agents/control_law.h,
// agents/avoidance_law.h). C++ holds each robot's Python object (PyControlLaw,
// PyAvoidanceLaw) and takes the GIL at each call; a robot's copy is copy.deepcopy of its
// object, so no state is shared between robots unless the class shares it itself (which
// carry.check_law finds).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <map>

#include "agents/avoidance_law.h"
#include "agents/control_law.h"
#include "agents/law_check.h"
#include "agents/parameters.h"
#include "sandbox/python/bindings.h"

namespace carry::python {

namespace {

using namespace carry::agents;

// What an avoidance law reads at a tick, copied for Python (AvoidanceInput points into the agent).
struct AvoidanceView {
  std::vector<RangeReading> readings;
  bool new_scan = true;
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero(), target_velocity = Eigen::Vector2d::Zero();
  double line_offset = 0.0, t = 0.0, rotation = 0.0;
  bool has_rotation = false;
  Grasp grasp;
  bool team_in_view = true;
};

py::dict params_dict(const Params& p) {
  py::dict d;
  for (const auto& [key, v] : p.entries()) {
    if (v.size() == 1)
      d[py::str(key)] = v[0];
    else
      d[py::str(key)] = v;
  }
  return d;
}

Eigen::Vector2d vec2(const py::handle& r, const char* who) {
  try {
    const auto v = r.cast<std::vector<double>>();
    if (v.size() == 2) return {v[0], v[1]};
  } catch (const py::cast_error&) {
  }
  throw py::type_error(std::string(who) + ": expected two numbers (x, y), got " + py::repr(r).cast<std::string>());
}

py::object deepcopy(const py::object& o) {
  // Never freed: a static py::object would be let go after the interpreter has ended.
  static const auto* copy = new py::object(py::module_::import("copy").attr("deepcopy"));
  return (*copy)(o);
}

py::array_t<double> directions(const std::vector<RangeReading>& r) {
  py::array_t<double> a({static_cast<py::ssize_t>(r.size()), py::ssize_t{2}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < r.size(); ++i) {
    m(i, 0) = r[i].direction.x();
    m(i, 1) = r[i].direction.y();
  }
  return a;
}

py::array_t<double> distances(const std::vector<RangeReading>& r) {
  py::array_t<double> a(static_cast<py::ssize_t>(r.size()));
  for (std::size_t i = 0; i < r.size(); ++i) a.mutable_at(i) = r[i].distance;
  return a;
}

py::array_t<bool> hits(const std::vector<RangeReading>& r) {
  py::array_t<bool> a(static_cast<py::ssize_t>(r.size()));
  for (std::size_t i = 0; i < r.size(); ++i) a.mutable_at(i) = r[i].hit;
  return a;
}

ParamTable table_of(const py::list& specs) {
  ParamTable t;
  for (const auto& s : specs) t.push_back(s.cast<ParamSpec>());
  return t;
}

// One robot's Python law object: made and copied with the GIL held (in the factory and in
// clone()), let go with it taken (an agent may be destroyed without it).
class RobotObject {
 public:
  explicit RobotObject(py::object obj) : obj_(std::move(obj)) {}
  RobotObject(const RobotObject&) = delete;
  RobotObject& operator=(const RobotObject&) = delete;
  ~RobotObject() {
    py::gil_scoped_acquire gil;
    obj_ = py::object();
  }
  /// copy.deepcopy of the object: a robot's copy shares no state with it. Needs the GIL.
  py::object copy() const { return deepcopy(obj_); }
  void set_params(const Params& p) {
    py::gil_scoped_acquire gil;
    obj_.attr("set_params")(params_dict(p));
  }
  const py::object& operator*() const { return obj_; }

 private:
  py::object obj_;
};

class PyControlLaw : public ControlLaw {
 public:
  explicit PyControlLaw(py::object obj) : obj_(std::move(obj)) {}
  std::unique_ptr<ControlLaw> clone() const override {
    py::gil_scoped_acquire gil;
    return std::make_unique<PyControlLaw>(obj_.copy());
  }
  Eigen::Vector2d act(const Measurement& m, const Eigen::Vector2d& target, bool hold) override {
    py::gil_scoped_acquire gil;
    return vec2((*obj_).attr("act")(m, target, hold), "act");
  }
  void set_params(const Params& p) override { obj_.set_params(p); }
  Eigen::Vector4d estimates() const override {
    py::gil_scoped_acquire gil;
    const auto v = (*obj_).attr("estimates")().cast<std::vector<double>>();
    if (v.size() != 4) throw py::type_error("estimates: expected four numbers [m, a_fx, a_fy, a_v]");
    return {v[0], v[1], v[2], v[3]};
  }

 private:
  RobotObject obj_;
};

class PyAvoidanceLaw : public AvoidanceLaw {
 public:
  // With the GIL held: the class's uses_compass is read once, not at every tick.
  explicit PyAvoidanceLaw(py::object obj) : obj_(std::move(obj)), compass_((*obj_).attr("uses_compass").cast<bool>()) {}
  std::unique_ptr<AvoidanceLaw> clone() const override {
    py::gil_scoped_acquire gil;
    return std::make_unique<PyAvoidanceLaw>(obj_.copy());
  }
  AvoidanceCommand act(const AvoidanceInput& in) override {
    AvoidanceView v;
    v.readings = *in.readings;
    v.new_scan = in.new_scan;
    v.velocity = in.velocity;
    v.target_velocity = in.target_velocity;
    v.line_offset = in.line_offset;
    v.t = in.t;
    v.rotation = in.rotation;
    v.has_rotation = in.has_rotation;
    v.team_in_view = in.team_in_view;
    v.grasp = *in.grasp;
    py::gil_scoped_acquire gil;
    const py::object r = (*obj_).attr("act")(std::move(v));
    if (py::isinstance<AvoidanceCommand>(r)) return r.cast<AvoidanceCommand>();
    throw py::type_error("act: expected a carry.AvoidanceCommand, got " + py::repr(r).cast<std::string>());
  }
  void set_params(const Params& p) override { obj_.set_params(p); }
  const char* mode_name(int mode) const override {
    auto it = names_.find(mode);
    if (it != names_.end()) return it->second.c_str();
    py::gil_scoped_acquire gil;
    return names_.emplace(mode, (*obj_).attr("mode_name")(mode).cast<std::string>()).first->second.c_str();
  }
  bool uses_compass() const override { return compass_; }

 private:
  RobotObject obj_;
  bool compass_;
  mutable std::map<int, std::string> names_;  // the Python names, kept for the const char* returned
};

// A Python class registered as a law: the registry calls `factory` (the class) with the
// parameters for each law it makes.
template <class Law, class Register>
void register_python_law(Register register_law, const std::string& name, const py::list& specs, py::object factory) {
  // Never freed: the registry outlives the interpreter, and a py::object let go after it ends crashes.
  const auto* holder = new py::object(std::move(factory));
  register_law(name, table_of(specs), [holder](const Params& p) {
    py::gil_scoped_acquire gil;
    return std::make_unique<Law>((*holder)(params_dict(p)));
  });
}


}  // namespace

void bind_laws(py::module_& m) {
  py::enum_<ParamKind>(m, "ParamKind")
      .value("number", ParamKind::Number)
      .value("integer", ParamKind::Integer)
      .value("boolean", ParamKind::Boolean);

  py::class_<ParamSpec>(m, "ParamSpec", "One declared parameter of a law (make it with carry.Param).")
      .def(py::init([](std::string key, std::vector<double> value, std::string unit, double lo, double hi,
                       bool lo_open, bool hi_open, std::string doc, ParamKind kind, bool within_sensing, bool live) {
             ParamSpec s;
             s.key = std::move(key);
             s.value = std::move(value);
             s.unit = std::move(unit);
             s.range = {lo, hi, lo_open, hi_open};
             s.doc = std::move(doc);
             s.kind = kind;
             s.within_sensing = within_sensing;
             s.live = live;
             return s;
           }),
           py::arg("key"), py::arg("value"), py::arg("unit"), py::arg("lo"), py::arg("hi"), py::arg("lo_open"),
           py::arg("hi_open"), py::arg("doc"), py::arg("kind"), py::arg("within_sensing"), py::arg("live"))
      .def_readonly("key", &ParamSpec::key)
      .def_readonly("unit", &ParamSpec::unit)
      .def_readonly("value", &ParamSpec::value)
      .def_readonly("doc", &ParamSpec::doc)
      .def_property_readonly("range", [](const ParamSpec& s) { return s.range.describe(); })
      .def("__repr__", [](const ParamSpec& s) {
        return "<carry.Param " + s.key + " [" + s.unit + "] " + s.range.describe() + ">";
      });

  py::class_<Measurement>(m, "Measurement", R"(What one robot knows at a control tick, its own readings only:
velocity (its own, world frame [m/s]), last_force [N], t and dt [s], heading and has_heading
(its compass [rad]), the range scan as range_directions (K x 2, world frame), range_distances
[m], range_hits, and range_age [s].)")
      .def_readonly("velocity", &Measurement::velocity)
      .def_readonly("last_force", &Measurement::last_force)
      .def_readonly("t", &Measurement::t)
      .def_readonly("dt", &Measurement::dt)
      .def_readonly("heading", &Measurement::heading)
      .def_readonly("has_heading", &Measurement::has_heading)
      .def_readonly("range_age", &Measurement::range_age)
      .def_property_readonly("range_directions", [](const Measurement& x) { return directions(x.ranges); })
      .def_property_readonly("range_distances", [](const Measurement& x) { return distances(x.ranges); })
      .def_property_readonly("range_hits", [](const Measurement& x) { return hits(x.ranges); });

  py::class_<Grasp>(m, "Grasp", "Where the robot holds the payload, as configured (known false: not given).")
      .def_readonly("known", &Grasp::known)
      .def_readonly("offset", &Grasp::offset)
      .def_readonly("half_extents", &Grasp::half_extents)
      .def_readonly("angle", &Grasp::angle);

  py::class_<AvoidanceView>(m, "AvoidanceInput", R"(What one robot's avoidance law reads at a tick: its range scan
(range_directions K x 2, range_distances, range_hits; new_scan false while a scanner holds
its last scan), its velocity and the task's target_velocity [m/s], line_offset (its own
distance left of the goal line, from odometry) [m], t [s], rotation and has_rotation (its
compass's turn since the start) [rad], grasp, and team_in_view (its ring sees its own team,
sensing.occlusion: the payload hides what lies behind it).)")
      .def_readonly("new_scan", &AvoidanceView::new_scan)
      .def_readonly("velocity", &AvoidanceView::velocity)
      .def_readonly("target_velocity", &AvoidanceView::target_velocity)
      .def_readonly("line_offset", &AvoidanceView::line_offset)
      .def_readonly("t", &AvoidanceView::t)
      .def_readonly("rotation", &AvoidanceView::rotation)
      .def_readonly("has_rotation", &AvoidanceView::has_rotation)
      .def_readonly("grasp", &AvoidanceView::grasp)
      .def_readonly("team_in_view", &AvoidanceView::team_in_view)
      .def_property_readonly("range_directions", [](const AvoidanceView& x) { return directions(x.readings); })
      .def_property_readonly("range_distances", [](const AvoidanceView& x) { return distances(x.readings); })
      .def_property_readonly("range_hits", [](const AvoidanceView& x) { return hits(x.readings); });

  py::class_<AvoidanceCommand>(m, "AvoidanceCommand", R"(What an avoidance law does at a tick: the velocity the
control law tracks [m/s], a force added to its output [N], near (an obstacle near: with
avoidance.windup freeze the integrators are held), its mode (0: nothing that matters sensed) and
hold (the integrators and estimates held whatever avoidance.windup says).)")
      .def(py::init([](const Eigen::Vector2d& target_velocity, const Eigen::Vector2d& force, bool near, int mode,
                       bool hold) { return AvoidanceCommand{target_velocity, force, near, mode, hold}; }),
           py::arg("target_velocity"), py::arg("force") = Eigen::Vector2d::Zero(), py::arg("near") = false,
           py::arg("mode") = 0, py::arg("hold") = false)
      .def_readwrite("target_velocity", &AvoidanceCommand::target_velocity)
      .def_readwrite("force", &AvoidanceCommand::force)
      .def_readwrite("near", &AvoidanceCommand::near)
      .def_readwrite("mode", &AvoidanceCommand::mode)
      .def_readwrite("hold", &AvoidanceCommand::hold);

  m.def(
      "_register_control_law",
      [](const std::string& name, const py::list& specs, py::object factory) {
        register_python_law<PyControlLaw>(register_control_law, name, specs, std::move(factory));
      },
      py::arg("name"), py::arg("params"), py::arg("factory"));
  m.def(
      "_register_avoidance_law",
      [](const std::string& name, const py::list& specs, py::object factory) {
        register_python_law<PyAvoidanceLaw>(register_avoidance_law, name, specs, std::move(factory));
      },
      py::arg("name"), py::arg("params"), py::arg("factory"));
  m.def("control_laws", &control_law_names, "Every registered control law's name.");
  m.def("avoidance_laws", &avoidance_law_names, "Every registered avoidance law's name.");
  m.def("control_law_params", &control_law_table, py::arg("name"), "The parameters a control law declares.");
  m.def("avoidance_law_params", &avoidance_law_table, py::arg("name"), "The parameters an avoidance law declares.");
  m.def(
      "check_law",
      [](const std::string& law, const std::string& avoidance) {
        std::string why;
        {
          py::gil_scoped_release nogil;  // a Python law takes it at each call
          why = check_decentralized(law, avoidance);
        }
        return why;
      },
      py::arg("law"), py::arg("avoidance") = "",
      R"(The decentralization check every registered law passes (agents/law_check.h): agents with
the control law `law` (and the avoidance law `avoidance`) on 200 ticks of random readings of
their own, parameters at their defaults and off them; robot A's forces must not change when
robot B is ticked in turn, a copy made half-way must go on as the original, every force must
be finite. Returns what failed, '' when nothing did.)");
}

}  // namespace carry::python
