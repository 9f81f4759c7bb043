#include "sandbox/model/scenario_writer.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <cctype>
#include <fstream>
#include <sstream>
#include <string_view>

#include "obstacles/shape.h"
#include "sandbox/model/atomic_file.h"
#include "sandbox/model/param_blocks.h"
#include "sandbox/model/sensor_keys.h"
#include "sandbox/model/names.h"
#include "sandbox/model/yaml_comments.h"

namespace carry::sandbox {

namespace {

YAML::Emitter& vec(YAML::Emitter& e, const Eigen::Vector2d& v) {
  return e << YAML::Flow << YAML::BeginSeq << v.x() << v.y() << YAML::EndSeq;
}
YAML::Emitter& points(YAML::Emitter& e, const std::vector<Eigen::Vector2d>& pts) {
  e << YAML::Flow << YAML::BeginSeq;
  for (const auto& p : pts) vec(e, p);
  return e << YAML::EndSeq;
}

// yaml-cpp writes doubles with 17 significant digits (0.20000000000000001); each such
// number is rewritten as the shortest text that reads back as the same double (0.2).
std::string shortest_numbers(const std::string& text) {
  const auto digits = [&](std::size_t k) {
    while (k < text.size() && std::isdigit(static_cast<unsigned char>(text[k]))) ++k;
    return k;
  };
  const auto delimiter = [](char c) { return std::isspace(static_cast<unsigned char>(c)) || c == ',' || c == ']' || c == '}'; };
  std::string out;
  std::size_t k = 0;
  while (k < text.size()) {
    const bool starts = k == 0 || std::isspace(static_cast<unsigned char>(text[k - 1])) ||
                        std::string_view("[,{:").find(text[k - 1]) != std::string_view::npos;
    // A token -?D+.D{9,}(e[-+]?D+)? between delimiters: one the emitter wrote in full.
    std::size_t e = k + (text[k] == '-' ? 1 : 0);
    const std::size_t int_end = digits(e);
    if (starts && int_end > e && int_end < text.size() && text[int_end] == '.') {
      e = digits(int_end + 1);
      bool ok = e - int_end - 1 >= 9;
      if (ok && e < text.size() && (text[e] == 'e' || text[e] == 'E')) {
        std::size_t x = e + 1 + (e + 1 < text.size() && (text[e + 1] == '-' || text[e + 1] == '+') ? 1 : 0);
        const std::size_t x_end = digits(x);
        ok = x_end > x;
        e = x_end;
      }
      if (ok && (e == text.size() || delimiter(text[e]))) {
        char buf[32];
        const auto r = std::to_chars(buf, buf + sizeof buf, std::strtod(text.c_str() + k, nullptr));
        out.append(buf, r.ptr);
        k = e;
        continue;
      }
    }
    out += text[k++];
  }
  return out;
}

void shape(YAML::Emitter& e, const obstacles::ObstacleDef& o);

void obstacle(YAML::Emitter& e, const obstacles::ObstacleDef& o) {
  shape(e, o);
  e << YAML::EndMap;
}

// The shape's keys in an open flow map (obstacles close it, patches add theirs).
void shape(YAML::Emitter& e, const obstacles::ObstacleDef& o) {
  using obstacles::ShapeField;
  e << YAML::Flow << YAML::BeginMap << YAML::Key << "type" << YAML::Value << o.shape;
  for (const auto& k : obstacles::shape_traits(o.shape).keys) {
    e << YAML::Key << k.key << YAML::Value;
    switch (k.field) {
      case ShapeField::Center: vec(e, o.center); break;
      case ShapeField::Size: vec(e, o.size); break;
      case ShapeField::Angle: e << o.angle; break;
      case ShapeField::Radius: e << o.radius; break;
      case ShapeField::Points: points(e, o.points); break;
      case ShapeField::From: vec(e, o.points.at(0)); break;
      case ShapeField::To: vec(e, o.points.at(1)); break;
    }
  }
}

void velocity_sensor(YAML::Emitter& e, const VelocitySensorDef& d) {
  e << YAML::Key << "velocity_sensor" << YAML::Value << YAML::Flow << YAML::BeginMap;
  e << YAML::Key << "noise" << YAML::Value << d.noise << YAML::Key << "bias" << YAML::Value;
  vec(e, d.bias);
  e << YAML::Key << "quantization" << YAML::Value << d.quantization << YAML::Key << "delay" << YAML::Value << d.delay
    << YAML::Key << "scale_error" << YAML::Value << d.scale_error << YAML::EndMap;
}

// The robots block's keys beyond the bodies, where they differ from the paper's team.
void team(YAML::Emitter& e, const Scenario& s) {
  const TeamDef& t = s.team;
  if (!t.velocity_sensor.ideal()) velocity_sensor(e, t.velocity_sensor);
  if (t.max_force > 0.0) e << YAML::Key << "max_force" << YAML::Value << t.max_force;
  if (!t.failures.empty()) {
    e << YAML::Key << "failures" << YAML::Value << YAML::BeginSeq;
    for (const auto& f : t.failures) {
      const std::string& mode = name_of(f.mode, failure_mode_names());
      std::vector<int> numbers;  // 1 to N in files
      for (int k : f.robots) numbers.push_back(k + 1);
      e << YAML::Flow << YAML::BeginMap << YAML::Key << "robots" << YAML::Value << YAML::Flow << numbers;
      e << YAML::Key << "time" << YAML::Value << f.time << YAML::Key << "mode" << YAML::Value << mode;
      if (f.mode == FailureMode::Constant) {
        e << YAML::Key << "force" << YAML::Value;
        vec(e, f.force);
      }
      e << YAML::EndMap;
    }
    e << YAML::EndSeq;
  }
  std::vector<int> with_mass;
  for (std::size_t i = 0; i < s.robots.masses.size(); ++i)
    if (s.robots.masses[i] != s.robots.mass) with_mass.push_back(static_cast<int>(i));
  if (t.overrides.empty() && with_mass.empty()) return;
  e << YAML::Key << "overrides" << YAML::Value << YAML::BeginSeq;
  for (int i = 0; i < static_cast<int>(s.robots.attach.size()); ++i) {
    const RobotOverrideDef* o = nullptr;
    for (const auto& x : t.overrides)
      if (x.robot == i) o = &x;
    const bool mass = std::find(with_mass.begin(), with_mass.end(), i) != with_mass.end();
    if (!o && !mass) continue;
    e << YAML::BeginMap << YAML::Key << "robot" << YAML::Value << i + 1;
    if (mass) e << YAML::Key << "mass" << YAML::Value << s.robots.masses[i];
    if (o && o->max_force) e << YAML::Key << "max_force" << YAML::Value << *o->max_force;
    if (o && o->velocity_sensor) velocity_sensor(e, *o->velocity_sensor);
    if (o && o->gains) {
      e << YAML::Key << "controller" << YAML::Value << YAML::Flow << YAML::BeginMap;
      write_control_law(e, *o->gains);
      e << YAML::EndMap;
    }
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
}

void speed_profile(YAML::Emitter& e, const agents::SpeedProfile& p) {
  using Kind = agents::SpeedProfile::Kind;
  if (p.kind == Kind::Constant) return;
  e << YAML::Key << "speed_profile" << YAML::Value << YAML::Flow << YAML::BeginMap;
  e << YAML::Key << "kind" << YAML::Value << name_of(p.kind, speed_profile_names());
  if (p.kind == Kind::Sine) {
    e << YAML::Key << "amplitude" << YAML::Value << p.amplitude;
    e << YAML::Key << "period" << YAML::Value << p.period << YAML::Key << "phase" << YAML::Value << p.phase;
  } else {
    e << YAML::Key << "points" << YAML::Value;
    points(e, p.points);
  }
  e << YAML::EndMap;
}

}  // namespace

std::string scenario_yaml(const Scenario& s) {
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << s.name;
  if (!s.description.empty()) {
    e << YAML::Key << "description" << YAML::Value;
    if (s.description.find('\n') != std::string::npos) e << YAML::Literal;
    e << s.description;
  }
  e << YAML::Key << "payload" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "size" << YAML::Value;
  vec(e, s.payload.size);
  e << YAML::Key << "mass" << YAML::Value << s.payload.mass << YAML::Key << "inertia" << YAML::Value << s.payload.inertia;
  e << YAML::Key << "position" << YAML::Value;
  vec(e, s.payload.position);
  e << YAML::Key << "angle" << YAML::Value << s.payload.angle << YAML::Key << "velocity" << YAML::Value;
  vec(e, s.payload.velocity);
  e << YAML::Key << "angular_velocity" << YAML::Value << s.payload.angular_velocity << YAML::EndMap;

  e << YAML::Key << "robots" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "mass" << YAML::Value << s.robots.mass << YAML::Key << "radius" << YAML::Value << s.robots.radius;
  e << YAML::Key << "attach" << YAML::Value;
  points(e, s.robots.attach);
  team(e, s);
  e << YAML::EndMap;

  e << YAML::Key << "floor" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "mu_f" << YAML::Value << s.floor.mu_f << YAML::Key << "mu_v" << YAML::Value << s.floor.mu_v;
  e << YAML::Key << "g" << YAML::Value << s.floor.g << YAML::Key << "coulomb_moment_arm" << YAML::Value
    << s.floor.coulomb_moment_arm;
  if (!s.floor.patches.empty()) {
    e << YAML::Key << "support_grid" << YAML::Value << YAML::Flow << YAML::BeginSeq << s.floor.support_grid.x()
      << s.floor.support_grid.y() << YAML::EndSeq;
    e << YAML::Key << "patches" << YAML::Value << YAML::BeginSeq;
    for (const auto& p : s.floor.patches) {
      shape(e, p.region);
      e << YAML::Key << "mu_f" << YAML::Value << p.mu_f << YAML::Key << "mu_v" << YAML::Value << p.mu_v << YAML::EndMap;
    }
    e << YAML::EndSeq;
  }
  e << YAML::EndMap;

  e << YAML::Key << "controller" << YAML::Value << YAML::BeginMap;
  write_control_law(e, s.controller.gains);
  e << YAML::Key << "control_dt" << YAML::Value << s.controller.control_dt << YAML::EndMap;

  e << YAML::Key << "task" << YAML::Value << YAML::BeginMap;
  if (s.task.profile.kind != agents::SpeedProfile::Kind::Piecewise) e << YAML::Key << "v_des" << YAML::Value << s.task.v_des;
  e << YAML::Key << "heading" << YAML::Value << s.task.heading;
  speed_profile(e, s.task.profile);
  if (s.task.goal.enabled) {
    e << YAML::Key << "goal" << YAML::Value << YAML::BeginMap << YAML::Key << "position" << YAML::Value;
    vec(e, s.task.goal.position);
    e << YAML::Key << "tolerance" << YAML::Value << s.task.goal.tolerance << YAML::Key << "stop" << YAML::Value
      << s.task.goal.stop << YAML::EndMap;
  }
  e << YAML::EndMap;

  if (!s.course.obstacles.empty()) {
    e << YAML::Key << "course" << YAML::Value << YAML::BeginMap << YAML::Key << "obstacles" << YAML::Value
      << YAML::BeginSeq;
    for (const auto& o : s.course.obstacles) obstacle(e, o);
    e << YAML::EndSeq << YAML::EndMap;
  }
  if (s.sensing.enabled || !s.sensing.blocks.empty()) {
    e << YAML::Key << "sensing" << YAML::Value << YAML::BeginMap;
    if (s.sensing.enabled) write_params(e, range_ring_keys(), range_ring_params(s.sensing.sensor));
    for (const auto& [name, params] : s.sensing.blocks) {
      e << YAML::Key << name << YAML::Value << YAML::Flow << YAML::BeginMap;
      write_params(e, sensor_keys(name), params);
      e << YAML::EndMap;
    }
    e << YAML::EndMap;
  }
  e << YAML::Key << "avoidance" << YAML::Value << YAML::BeginMap;
  write_avoidance(e, s.avoidance);
  e << YAML::EndMap;
  if (s.planner.enabled) {
    const auto& p = s.planner;
    e << YAML::Key << "planner" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "kind" << YAML::Value << p.config.planner << YAML::Key << "time" << YAML::Value << p.config.time_limit;
    e << YAML::Key << "iterations" << YAML::Value << p.config.iterations << YAML::Key << "simplify" << YAML::Value
      << p.config.simplify;
    e << YAML::Key << "resolution" << YAML::Value << p.config.resolution << YAML::Key << "clearance" << YAML::Value
      << p.clearance;
    if (p.config.explicit_bounds) {
      e << YAML::Key << "bounds" << YAML::Value << YAML::BeginMap << YAML::Key << "min" << YAML::Value;
      vec(e, p.config.bounds_min);
      e << YAML::Key << "max" << YAML::Value;
      vec(e, p.config.bounds_max);
      e << YAML::EndMap;
    }
    e << YAML::Key << "corner" << YAML::Value
      << name_of(p.corner, corner_names())
      << YAML::EndMap;
  }
  const auto& sim = s.simulation;
  e << YAML::Key << "simulation" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "dt" << YAML::Value << sim.dt << YAML::Key << "duration" << YAML::Value << sim.duration;
  e << YAML::Key << "seed" << YAML::Value << sim.seed;
  e << YAML::Key << "attachment" << YAML::Value << name_of(sim.attachment, attachment_names());
  e << YAML::Key << "velocity_iterations" << YAML::Value << sim.velocity_iterations << YAML::Key
    << "position_iterations" << YAML::Value << sim.position_iterations;
  if (sim.stop_on_stall > 0.0) e << YAML::Key << "stop_on_stall" << YAML::Value << sim.stop_on_stall;
  e << YAML::EndMap;
  e << YAML::Key << "outputs" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "telemetry" << YAML::Value << s.outputs.telemetry << YAML::Key << "summary" << YAML::Value
    << s.outputs.summary << YAML::Key << "telemetry_interval" << YAML::Value << s.outputs.telemetry_interval
    << YAML::EndMap;
  e << YAML::EndMap;
  return std::string("# Saved by carry: every value explicit. Run it with: carry run THIS_FILE\n") +
         shortest_numbers(e.c_str()) + "\n";
}

void save_scenario(const Scenario& s, const std::string& path) {
  std::string text = scenario_yaml(s);
  // The file it came from: its comments of intent go back above (and beside) their keys.
  if (std::ifstream in(s.source); !s.source.empty() && in) {
    std::ostringstream original;
    original << in.rdbuf();
    text = with_yaml_comments(text, read_yaml_comments(original.str()));
  }
  write_file_atomically(path, text);
}

}  // namespace carry::sandbox
