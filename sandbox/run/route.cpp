#include "sandbox/run/route.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <filesystem>
#include <stdexcept>

#include "planning/planner.h"
#include "sandbox/model/atomic_file.h"
#include "sandbox/run/drawing.h"

namespace carry::sandbox {

planning::PlanningProblem planning_problem(const Scenario& s) {
  planning::PlanningProblem p;
  p.footprint.payload_size = s.payload.size;
  p.footprint.angle = s.payload.angle;
  p.footprint.robots = s.robots.attach;
  p.footprint.robot_radius = s.robots.radius;
  p.footprint.com_local = system_com_local(s);
  p.footprint.clearance = s.planner.clearance;
  p.obstacles = s.course.obstacles;
  const double ca = std::cos(s.payload.angle), sa = std::sin(s.payload.angle);
  p.start = s.payload.position + Eigen::Vector2d(ca * p.footprint.com_local.x() - sa * p.footprint.com_local.y(),
                                                 sa * p.footprint.com_local.x() + ca * p.footprint.com_local.y());
  p.goal = s.task.goal.position;
  p.config = s.planner.config;
  return p;
}

planning::Plan plan_route(const Scenario& s, const std::atomic<bool>* stop) {
  return planning::plan(planning_problem(s), stop);
}

Scenario with_route(const Scenario& s, const planning::Plan& plan) {
  Scenario out = s;
  out.task.route = plan.polyline;
  return out;
}

Json plan_json(const planning::Plan& plan) {
  std::vector<double> xs, ys, headings, lengths;
  for (const auto& p : plan.polyline) xs.push_back(p.x()), ys.push_back(p.y());
  for (const auto& s : plan.segments) headings.push_back(std::atan2(s.heading.y(), s.heading.x())), lengths.push_back(s.length);
  Json j;
  j["planner"] = plan.planner;
  j["seconds"] = plan.seconds;
  j["length"] = plan.length;
  j["raw_states"] = static_cast<long long>(plan.raw_states);
  j["polyline"] = {{"x", xs}, {"y", ys}};
  j["goal_lines"] = {{"heading", headings}, {"length", lengths}};
  j["bounds_min"] = {plan.bounds_min.x(), plan.bounds_min.y()};
  j["bounds_max"] = {plan.bounds_max.x(), plan.bounds_max.y()};
  return j;
}

std::vector<std::string> write_plan(const Scenario& s, const planning::Plan& plan, const std::string& dir,
                                    const Drawing* drawing) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir + ": cannot create the output folder: " + ec.message());
  const std::string json = (fs::path(dir) / "plan.json").string(), png = (fs::path(dir) / "plan.png").string();
  Json j = plan_json(plan);
  j["scenario"] = s.source;
  j["seed"] = s.simulation.seed;
  j["clearance"] = s.planner.clearance;
  write_file_atomically(json, j.dump(2) + "\n");
  if (!drawing) return {json};

  video::PlanFigureData d;
  d.title = s.name + ": " + plan.planner + " plan, " + std::to_string(plan.segments.size()) + " goal lines, " +
            std::to_string(plan.length).substr(0, std::to_string(plan.length).find('.') + 3) + " m";
  for (const auto& o : s.course.obstacles) {
    d.obstacles.push_back(obstacles::outline(o));
    d.closed.push_back(obstacles::is_closed(o.shape));
  }
  d.polyline = plan.polyline;
  const planning::PlanningProblem p = planning_problem(s);
  const double ca = std::cos(s.payload.angle), sa = std::sin(s.payload.angle);
  auto rot = [&](const Eigen::Vector2d& v) { return Eigen::Vector2d(ca * v.x() - sa * v.y(), sa * v.x() + ca * v.y()); };
  for (const auto& com : plan.polyline) {
    const Eigen::Vector2d center = com - rot(p.footprint.com_local);
    const Eigen::Vector2d h = 0.5 * s.payload.size;
    std::vector<Eigen::Vector2d> f = {center + rot({-h.x(), -h.y()}), center + rot({h.x(), -h.y()}),
                                      center + rot({h.x(), h.y()}), center + rot({-h.x(), h.y()})};
    for (const auto& a : s.robots.attach) f.push_back(center + rot(a));
    d.footprints.push_back(f);
  }
  d.robot_radius = s.robots.radius;
  d.clearance = s.planner.clearance;
  d.bounds_min = plan.bounds_min;
  d.bounds_max = plan.bounds_max;
  d.goal = s.task.goal.position;
  d.goal_tolerance = s.task.goal.tolerance;
  drawing->plan_map(d, png);
  return {json, png};
}

}  // namespace carry::sandbox
