#include "sandbox/model/scenario_loader.h"

#include "agents/avoidance_law.h"
#include "agents/control_law.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "sandbox/model/course_loader.h"
#include "sandbox/model/input_error.h"
#include "sandbox/model/param_blocks.h"
#include "sandbox/model/engine_limits.h"
#include "sandbox/model/names.h"
#include "sandbox/model/perimeter.h"
#include "sandbox/model/sensor_loader.h"
#include "sandbox/model/yaml_reader.h"
#include "obstacles/random.h"

namespace carry::sandbox {

namespace {

constexpr double kPerimeterTolerance = 1e-3;  // [m] how far an explicit point may be off the edge
constexpr int kMaxRobots = 10000;

void read_payload(Section sec, PayloadDef& p) {
  p.size = sec.vec2("size", p.size, limits::kLength);
  p.mass = sec.number("mass", p.mass, limits::kMass);
  p.inertia = sec.number("inertia", p.inertia, limits::kInertia);
  p.position = sec.vec2("position", p.position, limits::kPosition);
  if (sec.has("angle") && sec.has("angle_deg")) sec.fail("angle_deg", "give angle or angle_deg, not both");
  p.angle = sec.number("angle", p.angle, limits::kAngle);
  if (sec.has("angle_deg"))
    p.angle = sec.number("angle_deg", 0.0, limits::between(-1e4 * 180.0 / M_PI, 1e4 * 180.0 / M_PI)) * M_PI / 180.0;
  p.velocity = sec.vec2("velocity", p.velocity, limits::kSpeed);
  p.angular_velocity = sec.number("angular_velocity", p.angular_velocity, limits::kSpeed);
  sec.finish();
}

void read_robots(Section& sec, const Eigen::Vector2d& payload_size, std::uint64_t seed,
                 RobotsDef& r) {
  r.mass = sec.number("mass", r.mass, limits::kMass);
  r.radius = sec.number("radius", r.radius, limits::kRadius);
  const bool explicit_points = sec.has("attach");
  const bool has_rule = sec.has("placement") || sec.has("count");
  if (explicit_points && has_rule)
    sec.fail("attach", "give either 'attach' points or 'count' with 'placement', not both");
  if (explicit_points) {
    r.placement = Placement::Explicit;
    r.attach = sec.vec2_list("attach", Range::any());
    if (r.attach.empty()) sec.fail("attach", "needs at least one robot (N = 0)");
    if (static_cast<int>(r.attach.size()) > kMaxRobots)
      sec.fail("attach", "at most " + std::to_string(kMaxRobots) + " robots");
    const YAML::Node list = sec.node("attach");
    for (std::size_t i = 0; i < r.attach.size(); ++i) {
      const double off = distance_to_perimeter(payload_size, r.attach[i]);
      const std::string where = sec.key_path("attach") + "[" + std::to_string(i) + "]";
      std::ostringstream msg;
      if (off > kPerimeterTolerance) {
        msg << "robot is " << off << " m off the payload's perimeter (tolerance "
            << kPerimeterTolerance << " m; the payload is " << payload_size.x() << " x "
            << payload_size.y() << " m, centred on its origin)";
        sec.fail_at(list[i], where, msg.str());
      }
      for (std::size_t j = 0; j < i; ++j)
        if ((r.attach[i] - r.attach[j]).norm() < kPerimeterTolerance)
          sec.fail_at(list[i], where,
                      "robots " + std::to_string(j) + " and " + std::to_string(i) +
                          " are at the same point");
    }
  } else {
    const int count = sec.integer("count", kPaperTeamSize, 1, kMaxRobots);
    const std::string rule = sec.choice("placement", "even", names(placement_names()));
    const double offset = sec.number("offset", -1.0, Range::any());
    const double spacing = perimeter_length(payload_size) / count;
    if (rule == "even") {
      r.placement = Placement::Even;
      // Default: half a spacing from the corner, so no robot sits on a corner.
      r.attach = even_placement(payload_size, count, sec.has("offset") ? offset : 0.5 * spacing);
    } else {
      if (sec.has("offset")) sec.fail("offset", "only applies to placement: even");
      r.placement = Placement::Random;
      r.attach = random_placement(payload_size, count, seed);
    }
  }
}

std::vector<int> read_robot_list(Section& sec, const std::string& key, int n) {
  std::vector<int> out;
  const YAML::Node list = sec.node(key);
  if (!list.IsSequence() || list.size() == 0) sec.fail(key, "expected a list of robot numbers (1 to N, as in the telemetry)");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string where = sec.key_path(key) + "[" + std::to_string(i) + "]";
    long long k = -1;
    try {
      k = list[i].as<long long>();
    } catch (const YAML::Exception&) {
      sec.fail_at(list[i], where, "expected a robot number, a whole number");
    }
    if (k < 1 || k > n) sec.fail_at(list[i], where, "no robot " + std::to_string(k) + " (the team's are 1 to " + std::to_string(n) + ")");
    if (std::find(out.begin(), out.end(), static_cast<int>(k - 1)) != out.end())
      sec.fail_at(list[i], where, "robot " + std::to_string(k) + " is listed twice");
    out.push_back(static_cast<int>(k - 1));  // 0-based from here on
  }
  return out;
}

// The robots block's keys beyond the bodies; after the controller, whose gains it overrides.
void read_team(Section& sec, const Scenario& s, RobotsDef& r, TeamDef& team) {
  const int n = static_cast<int>(r.attach.size());
  team.velocity_sensor = read_velocity_sensor(sec.section("velocity_sensor"), team.velocity_sensor);
  team.max_force = sec.number("max_force", team.max_force, limits::between(0.0, 1e6));
  std::vector<int> failed;
  std::vector<std::pair<Section, int>> counted;  // drawn after the explicit ones
  for (Section f : sec.list("failures")) {
    FailureDef def;
    def.time = f.number("time", limits::between(0.0, 1e7));
    def.mode = value_of(f.choice("mode", "stop", names(failure_mode_names())), failure_mode_names());
    if (def.mode == FailureMode::Constant) {
      if (!f.has("force")) f.fail_here("mode: constant needs 'force' [N]");
      def.force = f.vec2("force", def.force, limits::between(-1e6, 1e6));
    } else {
      f.vec2("force", def.force, Range::any());  // known, so the message below says why
      if (f.has("force")) f.fail("force", "only applies to mode: constant");
    }
    if (def.mode == FailureMode::Detach && s.simulation.attachment != Attachment::Weld)
      f.fail("mode", "detach needs simulation.attachment: weld (rigid robots are the payload's own fixtures)");
    if (f.has("robots") == f.has("count")) f.fail_here("give 'robots' (a list of indices) or 'count' (drawn from the seed), one of them");
    if (f.has("robots")) {
      def.robots = read_robot_list(f, "robots", n);
      for (int k : def.robots) {
        if (std::find(failed.begin(), failed.end(), k) != failed.end())
          f.fail("robots", "robot " + std::to_string(k + 1) + " already fails in another entry");
        failed.push_back(k);
      }
    } else {
      counted.emplace_back(f, f.integer("count", 0, 0, n));
    }
    f.finish();
    team.failures.push_back(def);
  }
  // count: robots drawn without replacement from those not named, from the seed's own stream.
  obstacles::Rng rng(obstacles::substream(s.simulation.seed, 3000));
  std::vector<int> pool;
  for (int k = 0; k < n; ++k)
    if (std::find(failed.begin(), failed.end(), k) == failed.end()) pool.push_back(k);
  std::size_t entry = 0;
  for (auto& def : team.failures) {
    if (!def.robots.empty()) continue;
    const int want = counted[entry].second;
    if (want > static_cast<int>(pool.size()))
      counted[entry].first.fail("count", std::to_string(want) + " robots, but only " + std::to_string(pool.size()) + " have not failed already");
    for (int c = 0; c < want; ++c) {
      const std::size_t pick = static_cast<std::size_t>(obstacles::uniform01(rng) * static_cast<double>(pool.size()));
      def.robots.push_back(pool[std::min(pick, pool.size() - 1)]);
      pool.erase(pool.begin() + static_cast<std::ptrdiff_t>(std::min(pick, pool.size() - 1)));
    }
    std::sort(def.robots.begin(), def.robots.end());
    ++entry;
  }
  for (Section o : sec.list("overrides")) {
    RobotOverrideDef def;
    def.robot = o.integer("robot", 1, 1, n) - 1;  // numbered 1 to N in the file, as in the telemetry
    if (!o.has("robot")) o.fail_here("an override needs 'robot' (its number, 1 to N)");
    for (const auto& other : team.overrides)
      if (other.robot == def.robot) o.fail("robot", "robot " + std::to_string(def.robot + 1) + " already has an override");
    if (o.has("mass")) {
      if (r.masses.empty()) r.masses.assign(n, r.mass);
      r.masses[def.robot] = o.number("mass", limits::kMass);
    }
    if (o.has("max_force")) def.max_force = o.number("max_force", limits::between(0.0, 1e6));
    if (o.has("velocity_sensor")) def.velocity_sensor = read_velocity_sensor(o.section("velocity_sensor"), team.velocity_sensor);
    if (o.has("controller")) {
      Section c = o.section("controller");
      agents::ControllerGains g = s.controller.gains;
      read_control_law(c, g);
      c.finish(control_law_context(g));
      def.gains = g;
    }
    o.finish();
    team.overrides.push_back(def);
  }
}

void read_floor(Section sec, FloorDef& f) {
  f.mu_f = sec.number("mu_f", f.mu_f, Range::non_negative());
  f.mu_v = sec.number("mu_v", f.mu_v, Range::non_negative());
  f.g = sec.number("g", f.g, Range::positive());
  f.coulomb_moment_arm = sec.number("coulomb_moment_arm", f.coulomb_moment_arm, Range::non_negative());
  for (Section p : sec.list("patches")) {
    FrictionPatch patch;
    patch.region = read_shape(p, closed_shape_names());
    patch.mu_f = p.number("mu_f", f.mu_f, Range::non_negative());
    patch.mu_v = p.number("mu_v", f.mu_v, Range::non_negative());
    p.finish();
    f.patches.push_back(patch);
  }
  if (sec.has("support_grid")) {
    const Eigen::Vector2d grid = sec.vec2("support_grid", {0, 0}, limits::between(1, 100));
    if (grid != grid.array().round().matrix()) sec.fail("support_grid", "must be two whole numbers, cells along x and y");
    f.support_grid = grid.cast<int>();
  }
  sec.finish();
}

void read_controller(Section sec, double dt, ControllerDef& c) {
  read_control_law(sec, c.gains);
  c.control_dt = sec.number("control_dt", c.control_dt, limits::between(0.0, 1e4));
  if (c.control_dt > 0.0) {
    const double ratio = c.control_dt / dt;
    if (ratio > limits::kMaxSteps) sec.fail("control_dt", "is more than 1e9 simulation steps");
    if (ratio < 1.0 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-6) {
      std::ostringstream msg;
      msg << "must be a whole multiple of simulation.dt (" << dt << " s)";
      sec.fail("control_dt", msg.str());
    }
  }
  sec.finish(control_law_context(c.gains));
}

void read_task(Section sec, TaskDef& t) {
  t.v_des = sec.number("v_des", t.v_des, Range::positive());
  if (sec.has("heading") && sec.has("heading_deg"))
    sec.fail("heading_deg", "give heading or heading_deg, not both");
  t.heading = sec.number("heading", t.heading, Range::any());
  if (sec.has("heading_deg")) t.heading = sec.number("heading_deg", 0.0, Range::any()) * M_PI / 180.0;
  if (sec.has("speed_profile")) {
    Section p = sec.section("speed_profile");
    using Kind = agents::SpeedProfile::Kind;
    const std::string kind = p.choice("kind", "", names(speed_profile_names()));
    auto& prof = t.profile;
    if (kind == "sine") {
      prof.kind = Kind::Sine;
      prof.amplitude = p.number("amplitude", limits::between(0.0, 1.0));
      prof.period = p.number("period", Range::positive());
      prof.phase = p.number("phase", 0.0, Range::any());
    } else if (kind == "piecewise") {
      prof.kind = Kind::Piecewise;
      if (sec.has("v_des")) sec.fail("v_des", "a piecewise speed_profile gives the speeds; drop v_des");
      prof.points = p.vec2_list("points", Range::non_negative());
      if (prof.points.empty()) p.fail("points", "needs at least one [t, v] point");
      double peak = 0.0;
      for (std::size_t i = 0; i < prof.points.size(); ++i) {
        if (i > 0 && prof.points[i].x() <= prof.points[i - 1].x())
          p.fail_at(p.node("points")[i], p.key_path("points") + "[" + std::to_string(i) + "]",
                    "times must increase from point to point");
        peak = std::max(peak, prof.points[i].y());
      }
      if (peak <= 0.0) p.fail("points", "needs a speed > 0 somewhere");
      t.v_des = peak;  // what scales and the HUD read as the nominal speed
    }
    p.finish();
  } else {
    sec.section("speed_profile");
  }
  if (sec.has("goal")) {
    Section g = sec.section("goal");
    t.goal.enabled = true;
    if (!g.has("position")) g.fail_here("a goal needs 'position'");
    t.goal.position = g.vec2("position", t.goal.position, Range::any());
    t.goal.tolerance = g.number("tolerance", t.goal.tolerance, Range::positive());
    t.goal.stop = g.boolean("stop", t.goal.stop);
    g.finish();
  } else {
    sec.section("goal");
  }
  sec.finish();
}

void read_planner(Section sec, const TaskDef& task, PlannerDef& p) {
  p.enabled = sec.yaml().IsDefined() && !sec.yaml().IsNull();
  auto& c = p.config;
  c.planner = sec.choice("kind", c.planner, planning::planner_names());
  c.time_limit = sec.number("time", c.time_limit, {0.0, 3600.0, true, false});
  c.iterations = sec.integer("iterations", 0, 0, 100000000);
  c.simplify = sec.boolean("simplify", c.simplify);
  c.resolution = sec.number("resolution", c.resolution, {1e-4, 1.0});
  p.clearance = sec.number("clearance", p.clearance, Range::non_negative());
  if (sec.has("bounds")) {
    Section b = sec.section("bounds");
    c.explicit_bounds = true;
    c.bounds_min = b.vec2("min", c.bounds_min, Range::any());
    c.bounds_max = b.vec2("max", c.bounds_max, Range::any());
    b.finish();
    if (!(c.bounds_min.array() < c.bounds_max.array()).all()) sec.fail("bounds", "min must be below max on both axes");
  } else {
    sec.section("bounds");
  }
  p.corner = value_of(sec.choice("corner", name_of(p.corner, corner_names()), names(corner_names())), corner_names());
  if (p.enabled && !task.goal.enabled) sec.fail_here("a planner needs task.goal to plan to");
  sec.finish();
}

void read_simulation(Section sec, SimulationDef& s) {
  s.dt = sec.number("dt", s.dt, limits::kStep);
  s.duration = sec.number("duration", s.duration, {0.0, 1e7, true, false});
  if (s.duration / s.dt > limits::kMaxSteps)
    sec.fail("duration", "duration / dt is " + std::to_string(static_cast<long long>(s.duration / s.dt)) +
                             " steps, more than the 1e9 a run may take");
  s.seed = sec.unsigned_integer("seed", s.seed);
  s.attachment = value_of(sec.choice("attachment", name_of(s.attachment, attachment_names()), names(attachment_names())),
                          attachment_names());
  s.velocity_iterations = sec.integer("velocity_iterations", s.velocity_iterations, 1, 1000);
  s.position_iterations = sec.integer("position_iterations", s.position_iterations, 0, 1000);
  s.stop_on_stall = sec.number("stop_on_stall", s.stop_on_stall, {0.0, 1e7, false, false});
  if (s.stop_on_stall > 0.0 && s.stop_on_stall < kStallTime)
    sec.fail("stop_on_stall", "must be 0 (never) or at least " + std::to_string(static_cast<int>(kStallTime)) +
                                  " s, the stall a summary reports");
  sec.finish();
}

void read_outputs(Section sec, double dt, OutputsDef& o) {
  o.telemetry = sec.text("telemetry", o.telemetry);
  o.summary = sec.text("summary", o.summary);
  for (const char* key : {"telemetry", "summary"}) {
    const std::string& name = std::string(key) == "telemetry" ? o.telemetry : o.summary;
    if (name.find('/') != std::string::npos || name == "." || name == "..")
      sec.fail(key, "a file name inside the output folder (--out), without '/'");
  }
  if (!o.telemetry.empty() && o.telemetry == o.summary)
    sec.fail("summary", "must not be the telemetry's file name too (one would overwrite the other)");
  o.telemetry_interval = sec.number("telemetry_interval", o.telemetry_interval, limits::between(0.0, 1e7));
  if (o.telemetry_interval > 0.0 && o.telemetry_interval < dt)
    sec.fail("telemetry_interval", "must be 0 (every step) or >= simulation.dt");
  sec.finish();
}

Scenario build(const YAML::Node& root, std::shared_ptr<const Origin> origin) {
  Section top(origin, root, "");
  Scenario s;
  s.source = origin->file;
  // Order matters: the seed places random robots, dt bounds other periods.
  read_simulation(top.section("simulation"), s.simulation);
  read_payload(top.section("payload"), s.payload);
  Section robots = top.section("robots");
  read_robots(robots, s.payload.size, s.simulation.seed, s.robots);
  read_floor(top.section("floor"), s.floor);
  read_controller(top.section("controller"), s.simulation.dt, s.controller);
  read_team(robots, s, s.robots, s.team);
  robots.finish();
  read_task(top.section("task"), s.task);
  s.course = read_course(top, s);
  read_planner(top.section("planner"), s.task, s.planner);
  s.planner.config.seed = static_cast<std::uint32_t>(s.simulation.seed);
  read_avoidance(top.section("avoidance"), s.avoidance);
  read_sensing(top.section("sensing"), s.avoidance.enabled, s.sensing);
  if (const std::string why = sensing_reach_error(s); !why.empty()) top.fail("avoidance", why);
  if (const std::string why = avoidance_keys_error(s); !why.empty()) top.fail("avoidance", why);
  if (const std::string why = compass_error(s); !why.empty()) top.fail("sensing", why);
  read_outputs(top.section("outputs"), s.simulation.dt, s.outputs);
  s.name = top.text("name", "");
  s.description = top.text("description", "");
  top.finish();
  return s;
}

}  // namespace

Scenario parse_scenario(const std::string& text, const std::string& name,
                        const std::vector<std::string>& overrides) {
  auto origin = std::make_shared<Origin>();
  origin->file = name;
  YAML::Node root = load_yaml(text, name);
  if (root.IsDefined() && !root.IsNull() && !root.IsMap())
    origin->fail(root, "", "expected a map of sections at the top level");
  if (!root.IsDefined() || root.IsNull()) origin->fail(root, "", "the scenario is empty");
  for (const auto& o : overrides) origin->overridden.insert(apply_override(root, o));
  Scenario s = build(root, origin);
  s.overrides = overrides;
  if (s.name.empty()) {
    const auto slash = name.find_last_of('/');
    const std::string base = slash == std::string::npos ? name : name.substr(slash + 1);
    s.name = base.substr(0, base.rfind('.'));
  }
  return s;
}

Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides) {
  return parse_scenario(read_input_file(path, "scenario file"), path, overrides);
}

}  // namespace carry::sandbox
