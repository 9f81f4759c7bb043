#include "video/hud_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace carry::video {

namespace {

std::string controller_title(const std::string& kind) {
  if (kind == "composite") return "composite adaptive (eqs. 3, 17-22)";
  if (kind == "teb") return "tracking-error adaptation only";
  if (kind == "peb") return "prediction-error adaptation only";
  if (kind == "pi") return "PI, no adaptation";
  return kind;
}

// "free 4, left 2": how many robots are in each avoidance mode, in order of first robot.
std::string mode_counts(const std::vector<RobotView>& robots) {
  std::vector<std::pair<std::string, int>> counts;
  for (const auto& r : robots) {
    auto it = std::find_if(counts.begin(), counts.end(), [&](const auto& c) { return c.first == r.avoidance_mode; });
    if (it == counts.end())
      counts.emplace_back(r.avoidance_mode, 1);
    else
      ++it->second;
  }
  std::string out;
  for (const auto& [mode, n] : counts) out += (out.empty() ? "" : ", ") + mode + " " + std::to_string(n);
  return out;
}

}  // namespace

std::string format(const char* fmt, double a) {
  char buf[96];
  std::snprintf(buf, sizeof buf, fmt, a);
  return buf;
}

std::vector<std::string> hud_lines(const SceneView& sc) {
  const double speed = sc.com_velocity.norm();
  std::vector<std::string> lines = {
      format("t = %.1f s", sc.t),
      controller_title(sc.controller) + ", N = " + std::to_string(sc.robots.size()),
      format("speed %.4f m/s", speed) + format(" (v_des %.3f)", sc.v_des) +
          format(", error %+.2f %%", 100.0 * (speed - sc.v_des) / std::max(1e-12, sc.v_nominal)),
      sc.route.size() >= 2
          ? format("off the planned path %.1f mm", 1000.0 * sc.route_deviation) +
                " (goal line " + std::to_string(std::min<int>(sc.active_segment + 1, int(sc.route.size()) - 1)) + "/" +
                std::to_string(sc.route.size() - 1) + ")"
          : format("drift sigma_y %+.1f mm", 1000.0 * sc.sigma.y()),
      format("rotation theta %+.2f deg", sc.rotation * 180.0 / M_PI),
  };
  if (!sc.avoidance.empty()) lines.push_back("avoidance " + sc.avoidance + ": " + mode_counts(sc.robots));
  int failed = 0;
  for (const auto& r : sc.robots) failed += r.failure.empty() ? 0 : 1;
  if (failed > 0) lines.push_back("failed robots: " + std::to_string(failed) + " of " + std::to_string(sc.robots.size()));
  if (sc.goal_time >= 0.0) lines.push_back(format("goal reached at t = %.1f s", sc.goal_time));
  return lines;
}

}  // namespace carry::video
