// carry.Simulation: one scenario's simulation stepped from Python through the one step
// loop (run/step_loop.h), with the summary's and the telemetry's observers attached, so
// that summary() is summary.json and telemetry() the CSV's table. Everything it returns is
// a copy: nothing from Python points into the world, which the Simulation owns.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <exception>
#include <map>
#include <memory>
#include <optional>

#include "sandbox/python/bindings.h"
#include "sandbox/python/interrupt_guard.h"
#include "sandbox/recording/summary.h"
#include "sandbox/recording/summary_json.h"
#include "sandbox/recording/telemetry.h"
#include "sandbox/run/route.h"
#include "sandbox/run/step_loop.h"
#include "sandbox/simulation/simulation.h"

namespace carry::python {

namespace {

using namespace carry::sandbox;

// The state at one instant, copied out in plain C++ numbers; each NumPy array is made on
// first access (and kept), so that reading the state costs a copy, and an array only when
// it is used.
struct State {
  SimulationState st;
  long long steps = 0;
  struct Agent {
    Eigen::Vector2d tracked = Eigen::Vector2d::Zero(), repulsion = Eigen::Vector2d::Zero();
    Eigen::Vector4d estimates = Eigen::Vector4d::Zero();
    bool frozen = false;
    int mode = 0;
    std::string mode_name;  // copied: a Python law's names live in the law, which the world owns
  };
  std::vector<Agent> agents;
  mutable std::map<std::string, py::object> arrays;  // made so far

  template <class F>
  py::object cached(const char* name, F make) const {
    auto it = arrays.find(name);
    if (it == arrays.end()) it = arrays.emplace(name, make()).first;
    return it->second;
  }
  py::ssize_t n() const { return static_cast<py::ssize_t>(st.robots.size()); }
  // An (N, 2) array of one vector per robot.
  template <class Get>
  py::object per_robot(const char* name, Get get) const {
    return cached(name, [&] {
      py::array_t<double> a({n(), py::ssize_t{2}});
      auto m = a.mutable_unchecked<2>();
      for (py::ssize_t i = 0; i < n(); ++i) {
        const Eigen::Vector2d v = get(static_cast<std::size_t>(i));
        m(i, 0) = v.x();
        m(i, 1) = v.y();
      }
      return py::object(std::move(a));
    });
  }
  template <class T, class Get>
  py::object flags(const char* name, Get get) const {
    return cached(name, [&] {
      py::array_t<T> a(n());
      auto m = a.template mutable_unchecked<1>();
      for (py::ssize_t i = 0; i < n(); ++i) m(i) = get(static_cast<std::size_t>(i));
      return py::object(std::move(a));
    });
  }
};

py::array_t<double> vec(const Eigen::Vector2d& v) {
  py::array_t<double> a(2);
  a.mutable_at(0) = v.x();
  a.mutable_at(1) = v.y();
  return a;
}

State state_of(const Simulation& sim) {
  State out;
  out.st = sim.state();
  out.steps = sim.steps();
  out.agents.reserve(sim.agents().size());
  for (const auto& a : sim.agents())
    out.agents.push_back({a.tracked_velocity(), a.repulsion(), a.estimates(), a.frozen(), a.avoidance_mode(),
                          a.avoidance_mode_name()});
  return out;
}

// The telemetry CSV's rows, kept in memory.
class TelemetryTable : public StepObserver {
 public:
  explicit TelemetryTable(long long rows_every) : every_(rows_every) {}
  void start(const Simulation& sim) override { take(sim); }
  void step(const Simulation& sim) override {
    if (++since_ < every_) return;
    since_ = 0;
    take(sim);
  }
  const std::vector<double>& values() const { return values_; }
  std::size_t rows() const { return rows_; }

 private:
  void take(const Simulation& sim) {
    telemetry_values(sim, row_);
    values_.insert(values_.end(), row_.begin(), row_.end());
    ++rows_;
  }
  long long every_, since_ = 0;
  std::size_t rows_ = 0;
  std::vector<double> row_, values_;
};

// A Python callable called with the state every `every` steps.
class PyObserver : public StepObserver {
 public:
  PyObserver(py::function f, long long every) : f_(std::move(f)), every_(every) {}
  ~PyObserver() override {
    py::gil_scoped_acquire gil;
    f_ = py::function();
  }
  void step(const Simulation& sim) override {
    if (++since_ < every_) return;
    since_ = 0;
    py::gil_scoped_acquire gil;
    f_(state_of(sim));
  }

 private:
  py::function f_;
  long long every_, since_ = 0;
};

class PySimulation {
 public:
  explicit PySimulation(const Scenario& unplanned) : scenario_(unplanned) {
    if (scenario_.planner.enabled && scenario_.task.route.empty()) {
      plan_ = plan_route(scenario_);
      scenario_ = with_route(scenario_, *plan_);
    }
    sim_ = std::make_unique<Simulation>(scenario_);
    loop_ = std::make_unique<StepLoop>(*sim_);
    table_ = std::make_unique<TelemetryTable>(
        TelemetryCsv::rows_every(scenario_.outputs.telemetry_interval, scenario_.simulation.dt));
    loop_->add(summary_);
    loop_->add(*table_);
  }
  ~PySimulation() {
    // Python observers and laws let go of their objects with the GIL held (they take it).
    observers_.clear();
    loop_.reset();
    py::gil_scoped_release nogil;  // the agents' Python laws take it back one by one
    sim_.reset();
  }

  // Steps until `n` steps are done, the time reaches `until`, or the run is over.
  bool advance(long long n, double until) {
    if (!broken_.empty()) throw std::runtime_error(broken_);
    if (n < 0) throw py::value_error("step: n must be >= 0");
    if (!started_) {
      started_ = true;
      first_step_ = std::chrono::steady_clock::now();
    }
    InterruptGuard guard;
    try {
      py::gil_scoped_release nogil;
      const double dt = scenario_.simulation.dt;
      for (long long k = 0; k < n && !loop_->over(); ++k) {
        if (guard.interrupted() || sim_->time() >= until - 0.5 * dt) break;
        loop_->step();
      }
      if (loop_->over()) loop_->end();
    } catch (...) {
      broken_ = "this Simulation stopped at t = " + std::to_string(sim_->time()) +
                " s on an error and cannot step on; make a new one";
      throw;
    }
    guard.finish();
    return !loop_->over();
  }

  py::object state() const { return py::cast(state_of(*sim_)); }

  py::object summary() const {
    RunInfo info = loop_->info();
    if (!loop_->over()) {
      info.stopped_at = sim_->time();
      info.wall_seconds =
          started_ ? std::chrono::duration<double>(std::chrono::steady_clock::now() - first_step_).count() : 0.0;
    }
    Json j = to_json(summary_.summary(*sim_, info));
    if (plan_) j["plan"] = plan_json(*plan_);
    return from_json(j.dump());
  }

  py::object telemetry() const {
    const auto columns = telemetry_columns(sim_->robot_count());
    const auto rows = static_cast<py::ssize_t>(table_->rows()), cols = static_cast<py::ssize_t>(columns.size());
    py::array_t<double> a({rows, cols});
    std::copy(table_->values().begin(), table_->values().end(), a.mutable_data());
    return py::module_::import("pandas").attr("DataFrame")(a, py::arg("columns") = columns);
  }

  void observe(py::function f, long long every) {
    if (every < 1) throw py::value_error("observe: every must be >= 1 step");
    observers_.push_back(std::make_unique<PyObserver>(std::move(f), every));
    loop_->add(*observers_.back());
  }

  void set_parameters(const Scenario& edited) { sim_->set_parameters(edited); }

  const Simulation& sim() const { return *sim_; }
  const Scenario& scenario() const { return scenario_; }
  py::object plan() const { return plan_ ? from_json(plan_json(*plan_).dump()) : py::none(); }
  bool over() const { return loop_->over(); }

 private:
  Scenario scenario_;
  std::optional<planning::Plan> plan_;
  std::unique_ptr<Simulation> sim_;
  std::unique_ptr<StepLoop> loop_;
  SummaryRecorder summary_;
  std::unique_ptr<TelemetryTable> table_;
  std::vector<std::unique_ptr<PyObserver>> observers_;
  bool started_ = false;
  std::chrono::steady_clock::time_point first_step_;
  std::string broken_;  // why it cannot step on
};

}  // namespace

void bind_simulation(py::module_& m) {
  py::class_<State>(m, "State", R"(The state at one instant, copied out of the simulation (NumPy arrays that
own their data; robots in file order, world frame, SI units):
  time [s], steps; com, com_velocity: the system's centre of mass [m, m/s];
  payload_position, payload_angle [rad], payload_angular_velocity [rad/s];
  sigma, s: eq. (6) in the task frame [m, m/s]; contacts with obstacles so far;
  per robot (N x 2): positions, velocities, forces (applied), tracked_velocity (what its
  law tracks), repulsion (its avoidance force); estimates (N x 4): Theta_i^ = [m, a_fx,
  a_fy, a_v]; attached, failed, frozen (its integrators held), mode and mode_names (its
  avoidance law's mode).)")
      .def_property_readonly("time", [](const State& s) { return s.st.time; })
      .def_property_readonly("steps", [](const State& s) { return s.steps; })
      .def_property_readonly("com", [](const State& s) { return s.cached("com", [&] { return py::object(vec(s.st.com)); }); })
      .def_property_readonly("com_velocity", [](const State& s) {
        return s.cached("com_velocity", [&] { return py::object(vec(s.st.com_velocity)); });
      })
      .def_property_readonly("payload_position", [](const State& s) {
        return s.cached("payload_position", [&] { return py::object(vec(s.st.payload_position)); });
      })
      .def_property_readonly("payload_angle", [](const State& s) { return s.st.payload_angle; })
      .def_property_readonly("payload_angular_velocity", [](const State& s) { return s.st.payload_angular_velocity; })
      .def_property_readonly("sigma", [](const State& s) {
        return s.cached("sigma", [&] { return py::object(vec(s.st.tracking.sigma)); });
      })
      .def_property_readonly("s", [](const State& s) { return s.cached("s", [&] { return py::object(vec(s.st.tracking.s)); }); })
      .def_property_readonly("contacts", [](const State& s) { return s.st.contacts; })
      .def_property_readonly("positions", [](const State& s) {
        return s.per_robot("positions", [&](std::size_t i) { return s.st.robots[i].position; });
      })
      .def_property_readonly("velocities", [](const State& s) {
        return s.per_robot("velocities", [&](std::size_t i) { return s.st.robots[i].velocity; });
      })
      .def_property_readonly("forces", [](const State& s) {
        return s.per_robot("forces", [&](std::size_t i) { return s.st.robots[i].force; });
      })
      .def_property_readonly("tracked_velocity", [](const State& s) {
        return s.per_robot("tracked_velocity", [&](std::size_t i) { return s.agents[i].tracked; });
      })
      .def_property_readonly("repulsion", [](const State& s) {
        return s.per_robot("repulsion", [&](std::size_t i) { return s.agents[i].repulsion; });
      })
      .def_property_readonly("estimates", [](const State& s) {
        return s.cached("estimates", [&] {
          py::array_t<double> a({s.n(), py::ssize_t{4}});
          auto m = a.mutable_unchecked<2>();
          for (py::ssize_t i = 0; i < s.n(); ++i)
            for (int k = 0; k < 4; ++k) m(i, k) = s.agents[static_cast<std::size_t>(i)].estimates(k);
          return py::object(std::move(a));
        });
      })
      .def_property_readonly("attached", [](const State& s) {
        return s.flags<bool>("attached", [&](std::size_t i) { return s.st.robots[i].attached; });
      })
      .def_property_readonly("failed", [](const State& s) {
        return s.flags<bool>("failed", [&](std::size_t i) { return s.st.robots[i].failed; });
      })
      .def_property_readonly("frozen", [](const State& s) {
        return s.flags<bool>("frozen", [&](std::size_t i) { return s.agents[i].frozen; });
      })
      .def_property_readonly("mode", [](const State& s) {
        return s.flags<int>("mode", [&](std::size_t i) { return s.agents[i].mode; });
      })
      .def_property_readonly("mode_names", [](const State& s) {
        std::vector<std::string> names;
        for (const auto& a : s.agents) names.emplace_back(a.mode_name);
        return names;
      })
      .def("__repr__", [](const State& s) {
        return "<carry.State t = " + std::to_string(s.st.time) + " s, " + std::to_string(s.n()) + " robots>";
      });

  py::class_<PySimulation>(m, "Simulation", R"(One scenario's simulation, stepped from Python.

  sim = carry.Simulation(carry.load("assets/scenarios/paper_n6.yaml"))
  sim.run(until=60.0)          # or sim.step(1000)
  sim.state.com_velocity       # NumPy arrays (carry.State)
  sim.telemetry()              # pandas DataFrame, telemetry.csv's columns
  sim.summary()                # dict, what summary.json holds

A scenario with a planner is planned first (carry.PlanningError when it cannot be).
Ctrl-C during step() or run() raises KeyboardInterrupt; the simulation stays where it
stopped and can step on.)")
      .def(py::init<const Scenario&>(), py::arg("scenario"))
      .def(
          "step", [](PySimulation& s, long long n) { return s.advance(n, INFINITY); }, py::arg("n") = 1,
          "Steps n physics steps (fewer when the run ends); False once the run is over.")
      .def(
          "run",
          [](PySimulation& s, std::optional<double> until) {
            return s.advance(std::numeric_limits<long long>::max(), until ? *until : INFINITY);
          },
          py::arg("until") = py::none(),
          "Steps until the simulated time reaches `until` [s] or, without it, the run's end; False once over.")
      .def_property_readonly("state", &PySimulation::state, "The state now (carry.State), a copy.")
      .def("telemetry", &PySimulation::telemetry,
           "The telemetry rows so far as a pandas DataFrame with telemetry.csv's columns, full precision.")
      .def("summary", &PySimulation::summary,
           "The run's metrics so far as a dict, what summary.json holds (wall_seconds: since the first step).")
      .def("observe", &PySimulation::observe, py::arg("callback"), py::arg("every") = 1,
           "Calls callback(state) after every `every` steps. An exception in it stops the step and is raised.")
      .def("set_parameters", &PySimulation::set_parameters, py::arg("scenario"),
           "The controller, task, avoidance, sensing and floor of `scenario` become the run's (the window's "
           "live edits); each agent keeps its state.")
      .def_property_readonly("time", [](const PySimulation& s) { return s.sim().time(); }, "Simulated time [s].")
      .def_property_readonly("steps", [](const PySimulation& s) { return s.sim().steps(); })
      .def_property_readonly("finished", &PySimulation::over, "Whether the run is over.")
      .def_property_readonly("robots", [](const PySimulation& s) { return s.sim().robot_count(); })
      .def_property_readonly("goal_time", [](const PySimulation& s) -> std::optional<double> {
        return s.sim().goal_time() >= 0 ? std::optional<double>(s.sim().goal_time()) : std::nullopt;
      }, "When the centre of mass entered the goal region [s], or None.")
      .def_property_readonly("scenario", &PySimulation::scenario, "The scenario it runs (with its planned route).")
      .def_property_readonly("plan", &PySimulation::plan, "The plan as plan.json holds it, or None.");
}

}  // namespace carry::python
