#include "video/renderer.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "video/hud_text.h"
#include "video/palette.h"
#include "video/plot.h"

namespace carry::video {

namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kForceArrowPx = 35.0;     // typical_force drawn this long
constexpr double kVelocityArrowPx = 60.0;  // v_des drawn this long
constexpr double kMaxArrowPx = 4 * kForceArrowPx;  // longer force arrows are cut, with a bar

cv::Point ipt(const cv::Point2d& p) { return {int(std::lround(p.x)), int(std::lround(p.y))}; }

}  // namespace

cv::Rect world_viewport(const cv::Size& size, bool charts) {
  const int w = charts ? static_cast<int>(size.width * 0.64) : size.width;
  return {0, 0, w, size.height};
}

namespace {
void check_size(const cv::Size& s) {
  if (s.width < kMinFrameWidth || s.height < kMinFrameHeight)
    throw std::invalid_argument("Renderer: frame size must be at least 320x240");
}
}  // namespace

Renderer::Renderer(const RenderOptions& options, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                   double duration, int robots)
    : options_(options),
      // Margin for the arrows and the payload's turn: 8 % of the run's extent, at least 1 m.
      camera_(Camera::framing(world_viewport(options.size, options.charts), lo, hi,
                              std::max(1.0, 0.08 * (hi - lo).maxCoeff()))),
      duration_(duration),
      robots_(robots),
      robot_error_(robots) {
  check_size(options.size);
  if (options.follow)
    camera_ = Camera(world_viewport(options.size, options.charts), 0.5 * (lo + hi),
                     world_viewport(options.size, options.charts).width / options.follow_width);
}

void Renderer::set_camera(const Eigen::Vector2d& center, double scale) {
  camera_ = Camera(world_viewport(options_.size, options_.charts), center, scale);
}

void Renderer::set_size(const cv::Size& size) {
  check_size(size);
  options_.size = size;
  set_camera(camera_.center(), camera_.scale());
}

void Renderer::set_charts(bool charts) {
  options_.charts = charts;
  set_camera(camera_.center(), camera_.scale());
}

void Renderer::record(const SceneView& sc) {
  trail_.push_back(sc.com);
  t_.push_back(sc.t);
  goal_line_frame_ = sc.route.size() >= 2;
  sx_.push_back(sc.sigma.x());
  sy_.push_back(sc.sigma.y());
  vx_.push_back(sc.s.x());
  vy_.push_back(sc.s.y());
  theta_deg_.push_back(sc.rotation * 180.0 / M_PI);
  omega_.push_back(sc.omega);
  Eigen::Vector2d total = Eigen::Vector2d::Zero();
  for (int i = 0; i < robots_ && i < static_cast<int>(sc.robots.size()); ++i) {
    robot_error_[i].push_back(sc.robots[i].coulomb_error.norm());
    total += sc.robots[i].coulomb_error;
  }
  total_error_.push_back(total.norm());
}

void Renderer::draw(const SceneView& scene, cv::Mat& frame) {
  record(scene);
  run_ended_ = scene.run_ended;
  if (options_.follow) camera_.center_on(scene.com);
  frame.create(options_.size, CV_8UC3);
  frame.setTo(palette::kBackground);
  draw_floor(frame);
  draw_world(frame, scene);
  draw_scale_bar(frame);  // above the obstacles
  hud_text_ = hud_lines(scene);
  draw_hud(frame, scene);
  if (options_.charts) {
    const cv::Rect v = camera_.viewport();
    const cv::Rect area(v.x + v.width, 0, options_.size.width - v.width, options_.size.height);
    frame(area).setTo(cv::Scalar(244, 244, 244));
    cv::line(frame, {area.x, 0}, {area.x, area.height}, cv::Scalar(200, 200, 200), 1);
    draw_charts(frame, area);
  }
}

void Renderer::draw_scale_bar(cv::Mat& img) const {
  const cv::Rect v = camera_.viewport();
  const double step = nice_step(v.width / camera_.scale(), std::max(2, v.width / 90));  // the grid's
  // Bottom left: one grid step, on a white backing so that obstacles do not hide it; the
  // text sized with the frame, as the HUD.
  const double k = std::clamp(img.rows / 720.0, 0.6, 2.5);
  const int thick = k > 1.4 ? 2 : 1;
  const std::string label = (step >= 1.0 ? format("%.0f m", step) : format("%.0f cm", step * 100)) + "  (grid)";
  int base = 0;
  const cv::Size text = cv::getTextSize(label, kFont, 0.45 * k, thick, &base);
  const int len = static_cast<int>(std::lround(step * camera_.scale()));
  const int lift = static_cast<int>(std::lround(9 * k));
  const cv::Point a(v.x + 16, v.y + v.height - 20 - options_.bottom_reserved), b(a.x + len, a.y);
  const cv::Rect backing = cv::Rect(a.x - 6, a.y - lift - text.height - 8, std::max(len, text.width) + 12,
                                    lift + text.height + 16) & v;
  cv::Mat roi = img(backing);
  roi = 0.3 * roi + 0.7 * cv::Scalar(255, 255, 255);
  cv::line(img, a, b, palette::kText, 2);
  cv::line(img, {a.x, a.y - 5}, {a.x, a.y + 5}, palette::kText, 2);
  cv::line(img, {b.x, b.y - 5}, {b.x, b.y + 5}, palette::kText, 2);
  cv::putText(img, label, {a.x, a.y - lift}, kFont, 0.45 * k, palette::kText, thick, cv::LINE_AA);
}

void Renderer::draw_floor(cv::Mat& img) const {
  const cv::Rect v = camera_.viewport();
  const double metres_across = v.width / camera_.scale();
  const double step = nice_step(metres_across, std::max(2, v.width / 90));
  const Eigen::Vector2d lo = camera_.world_min(), hi = camera_.world_max();
  for (double x = std::floor(lo.x() / step) * step; x <= hi.x(); x += step) {
    const int px = ipt(camera_.to_pixel({x, 0})).x;
    cv::line(img, {px, v.y}, {px, v.y + v.height}, palette::kGrid, 1);
  }
  for (double y = std::floor(lo.y() / step) * step; y <= hi.y(); y += step) {
    const int py = ipt(camera_.to_pixel({0, y})).y;
    cv::line(img, {v.x, py}, {v.x + v.width, py}, palette::kGrid, 1);
  }
}

void Renderer::draw_world(cv::Mat& img, const SceneView& sc) const {
  const cv::Rect v = camera_.viewport();
  cv::Mat view = img(v);
  auto P = [&](const Eigen::Vector2d& w) { return ipt(camera_.to_pixel(w)) - v.tl(); };

  // Desired line: through the start along the target heading, dashed, across the
  // view; with planned goal lines those are the task instead.
  const double reach = 4.0 * (v.width + v.height) / camera_.scale();
  const Eigen::Vector2d a = sc.line_origin - reach * sc.line_direction;
  const int dashes = sc.route.size() >= 2 ? 0 : 400;
  for (int k = 0; k < dashes; k += 2) {
    const Eigen::Vector2d p0 = a + (2.0 * reach * k / dashes) * sc.line_direction;
    const Eigen::Vector2d p1 = a + (2.0 * reach * (k + 1) / dashes) * sc.line_direction;
    cv::line(view, P(p0), P(p1), palette::kDesiredLine, 1, cv::LINE_AA);
  }

  // Friction patches, tinted under everything (stickier than the floor darker), named by mu_f.
  if (sc.patches && !sc.patches->empty()) {
    cv::Mat layer = view.clone();
    for (const auto& p : *sc.patches) {
      std::vector<cv::Point> pts;
      for (const auto& q : p.outline) pts.push_back(P(q));
      cv::fillPoly(layer, std::vector<std::vector<cv::Point>>{pts}, palette::kPatch, cv::LINE_AA);
    }
    cv::addWeighted(layer, 0.45, view, 0.55, 0.0, view);
    for (const auto& p : *sc.patches) {
      std::vector<cv::Point> pts;
      Eigen::Vector2d mid = Eigen::Vector2d::Zero();
      for (const auto& q : p.outline) pts.push_back(P(q)), mid += q / static_cast<double>(p.outline.size());
      cv::polylines(view, pts, true, palette::kPatch, 1, cv::LINE_AA);
      cv::putText(view, format("mu_f %.3g", p.mu_f), P(mid), kFont, 0.4, palette::kText, 1, cv::LINE_AA);
    }
  }

  // Obstacles.
  if (sc.obstacles)
    for (const auto& o : *sc.obstacles) {
      std::vector<cv::Point> pts;
      pts.reserve(o.outline.size());
      for (const auto& p : o.outline) pts.push_back(P(p));
      if (o.closed && pts.size() >= 3) {
        cv::fillPoly(view, std::vector<std::vector<cv::Point>>{pts}, palette::kObstacle, cv::LINE_AA);
        cv::polylines(view, pts, true, palette::kObstacleEdge, 1, cv::LINE_AA);
      } else if (pts.size() >= 2) {
        cv::polylines(view, pts, false, palette::kObstacleEdge, 3, cv::LINE_AA);
      }
    }

  // The goal region: a ring, filled once the centre of mass has entered it.
  if (sc.has_goal) {
    const int r = std::max(3, static_cast<int>(std::lround(sc.goal_tolerance * camera_.scale())));
    const cv::Point c = P(sc.goal);
    const cv::Rect box = cv::Rect(c.x - r, c.y - r, 2 * r + 1, 2 * r + 1) & cv::Rect(0, 0, view.cols, view.rows);
    if (sc.goal_time >= 0.0 && box.area() > 0) {  // tinted where the circle is, on the pixels under it
      cv::Mat roi = view(box), layer = roi.clone();
      cv::circle(layer, c - box.tl(), r, palette::kGoal, cv::FILLED, cv::LINE_AA);
      cv::addWeighted(layer, 0.25, roi, 0.75, 0.0, roi);
    }
  }

  // Planned goal lines; the one robot 1 follows now drawn bold.
  if (sc.route.size() >= 2) {
    for (std::size_t k = 0; k + 1 < sc.route.size(); ++k) {
      const bool active = static_cast<int>(k) == sc.active_segment;
      cv::line(view, P(sc.route[k]), P(sc.route[k + 1]), active ? palette::kRouteActive : palette::kRoute,
               active ? 3 : 1, cv::LINE_AA);
    }
    for (const auto& p : sc.route) cv::circle(view, P(p), 3, palette::kRoute, cv::FILLED, cv::LINE_AA);
  }

  // Trail of the centre of mass.
  if (trail_.size() >= 2) {
    std::vector<cv::Point> pts;
    pts.reserve(trail_.size());
    for (const auto& p : trail_) pts.push_back(P(p));
    cv::polylines(view, pts, false, palette::kTrail, 2, cv::LINE_AA);
  }

  // Payload.
  const Eigen::Vector2d hx = 0.5 * sc.payload_size.x() * Eigen::Vector2d(std::cos(sc.payload_angle), std::sin(sc.payload_angle));
  const Eigen::Vector2d hy = 0.5 * sc.payload_size.y() * Eigen::Vector2d(-std::sin(sc.payload_angle), std::cos(sc.payload_angle));
  const std::vector<cv::Point> box = {P(sc.payload_center - hx - hy), P(sc.payload_center + hx - hy),
                                      P(sc.payload_center + hx + hy), P(sc.payload_center - hx + hy)};
  cv::fillConvexPoly(view, box, palette::kPayload, cv::LINE_AA);
  cv::polylines(view, box, true, palette::kPayloadEdge, 1, cv::LINE_AA);

  // Range rays that see an obstacle, in the robot's colour: their hit points, and with
  // full_rays the rays themselves.
  if (sc.draw_rays)
    for (int i = 0; i < static_cast<int>(sc.robots.size()); ++i)
      for (const auto& h : sc.robots[i].ray_hits) {
        if (options_.full_rays) cv::line(view, P(sc.robots[i].position), P(h.to), palette::robot(i), 1, cv::LINE_AA);
        cv::circle(view, P(h.to), 2, palette::robot(i), cv::FILLED, cv::LINE_AA);
      }
  // The selected robot's whole ring: the rays that reach their range faint, the others in its colour.
  if (sc.selected_robot >= 0 && sc.selected_robot < static_cast<int>(sc.robots.size())) {
    const RobotView& rb = sc.robots[sc.selected_robot];
    for (const auto& ray : rb.rays)
      cv::line(view, P(rb.position), P(ray.to), ray.hit ? palette::robot(sc.selected_robot) : palette::kGrid, 1,
               cv::LINE_AA);
  }

  // Robots and their forces.
  const double force_px = kForceArrowPx / std::max(1e-9, options_.typical_force);
  const int r = std::max(3, static_cast<int>(std::lround(sc.robot_radius * camera_.scale())));
  for (int i = 0; i < static_cast<int>(sc.robots.size()); ++i) {
    const auto& rb = sc.robots[i];
    const cv::Point c = P(rb.position);
    const cv::Scalar col = palette::robot(i);
    if (rb.failure == "detached") {  // where it let go: an empty grey ring
      cv::circle(view, c, r, palette::kGrid, 2, cv::LINE_AA);
      continue;
    }
    draw_force(view, c, rb.force * force_px, col, 2);
    if (!rb.repulsion.isZero())  // the avoidance law's part, thin and in the avoidance colour
      draw_force(view, c, rb.repulsion * force_px, palette::kAvoiding, 1);
    cv::circle(view, c, r, col, cv::FILLED, cv::LINE_AA);
    cv::circle(view, c, r, cv::Scalar(30, 30, 30), 1, cv::LINE_AA);
    if (!rb.failure.empty()) {  // failed while welded: a cross and what it does now
      cv::drawMarker(view, c, palette::kFailed, cv::MARKER_TILTED_CROSS, 2 * r + 4, 2, cv::LINE_AA);
      cv::putText(view, rb.failure, c + cv::Point(r + 4, r + 12), kFont, 0.4, palette::kFailed, 1, cv::LINE_AA);
    }
    draw_avoidance_mode(view, rb, c, r, sc);
    if (i == sc.selected_robot) cv::circle(view, c, r + 4, cv::Scalar(20, 20, 20), 2, cv::LINE_AA);
  }

  // The goal's ring on top (the tint is under the team): a goal smaller than the payload stays visible.
  if (sc.has_goal) {
    const int gr = std::max(3, static_cast<int>(std::lround(sc.goal_tolerance * camera_.scale())));
    cv::circle(view, P(sc.goal), gr, palette::kGoal, 2, cv::LINE_AA);
    cv::drawMarker(view, P(sc.goal), palette::kGoal, cv::MARKER_CROSS, 10, 2, cv::LINE_AA);
  }

  // Velocity of the centre of mass.
  const cv::Point c = P(sc.com);
  const Eigen::Vector2d vel = sc.com_velocity * (kVelocityArrowPx / std::max(1e-9, sc.v_nominal));
  if (vel.norm() >= 2.0)
    cv::arrowedLine(view, c, c + cv::Point(int(std::lround(vel.x())), int(std::lround(-vel.y()))),
                    palette::kVelocity, 2, cv::LINE_AA, 0, std::min(0.4, 10.0 / vel.norm()));
  cv::circle(view, c, 3, palette::kVelocity, cv::FILLED, cv::LINE_AA);
}

// An arrow of `f` pixels (world orientation) from c; longer than kMaxArrowPx it is cut
// there and ends in a bar, so a wound-up force stays on the frame and is seen as cut.
void Renderer::draw_force(cv::Mat& view, const cv::Point& c, const Eigen::Vector2d& f, const cv::Scalar& col,
                          int thickness) const {
  const double n = f.norm();
  if (n < 2.0) return;
  const Eigen::Vector2d d = n > kMaxArrowPx ? Eigen::Vector2d(f * (kMaxArrowPx / n)) : f;
  const cv::Point tip = c + cv::Point(int(std::lround(d.x())), int(std::lround(-d.y())));
  cv::arrowedLine(view, c, tip, col, thickness, cv::LINE_AA, 0, std::min(0.4, 8.0 / d.norm()));
  if (n > kMaxArrowPx) {
    const Eigen::Vector2d p = Eigen::Vector2d(-d.y(), d.x()).normalized() * 6.0;
    const cv::Point q(int(std::lround(p.x())), int(std::lround(-p.y())));
    cv::line(view, tip - q, tip + q, col, thickness + 1, cv::LINE_AA);
  }
}

void Renderer::draw_avoidance_mode(cv::Mat& view, const RobotView& rb, const cv::Point& c, int r,
                                   const SceneView& sc) const {
  if (rb.avoidance_mode.empty() || rb.avoidance_mode == "free") return;
  // A ring and the mode's name; a steering law's heading as a thin arrow.
  const cv::Scalar col = rb.avoidance_mode == "blocked" ? palette::kBlocked : palette::kAvoiding;
  cv::circle(view, c, r + 4, col, 2, cv::LINE_AA);
  cv::putText(view, rb.avoidance_mode, c + cv::Point(r + 5, -r - 5), kFont, 0.4, col, 1, cv::LINE_AA);
  const Eigen::Vector2d task = sc.v_des * sc.line_direction;
  if (rb.tracked_velocity.isZero() || (rb.tracked_velocity - task).norm() < 1e-3 * sc.v_des) return;
  const Eigen::Vector2d a = rb.tracked_velocity * (kVelocityArrowPx / std::max(1e-9, sc.v_nominal));
  cv::arrowedLine(view, c, c + cv::Point(int(std::lround(a.x())), int(std::lround(-a.y()))), col, 1, cv::LINE_AA,
                  0, 0.25);
}

void Renderer::draw_hud(cv::Mat& img, const SceneView& sc) const {
  const std::vector<std::string>& lines = hud_text_;
  // Sized with the frame: 720 px high is the reference (0.6 to 2.5 times it).
  const double k = std::clamp(img.rows / 720.0, 0.6, 2.5);
  const double fs = 0.5 * k;
  const int thick = k > 1.4 ? 2 : 1;
  int base = 0;
  int w = 0;
  for (const auto& l : lines) w = std::max(w, cv::getTextSize(l, kFont, fs, thick, &base).width);
  const int lh = static_cast<int>(std::lround(20 * k)), pad = static_cast<int>(std::lround(8 * k));
  const cv::Rect box(pad, pad, w + 2 * pad, lh * static_cast<int>(lines.size()) + pad + 2);
  cv::Mat roi = img(box & cv::Rect(0, 0, img.cols, img.rows));
  roi = 0.25 * roi + 0.75 * cv::Scalar(255, 255, 255);
  cv::rectangle(img, box, cv::Scalar(190, 190, 190), 1);
  for (std::size_t i = 0; i < lines.size(); ++i)
    cv::putText(img, lines[i], {box.x + pad, box.y + lh + lh * static_cast<int>(i)}, kFont, fs,
                palette::kText, thick, cv::LINE_AA);

  // Arrow legend, bottom right of the world view: the arrows at the world's scale (they
  // measure the arrows drawn there), the text sized with the frame as the HUD.
  const cv::Rect v = camera_.viewport();
  const double lfs = 0.42 * k;
  const std::string force_text = format("robot force %.2g N", options_.typical_force);
  const std::string speed_text = format("velocity %.2g m/s", sc.v_nominal);
  const int text_w = std::max(cv::getTextSize(force_text, kFont, lfs, thick, &base).width,
                              cv::getTextSize(speed_text, kFont, lfs, thick, &base).width);
  const int gap = static_cast<int>(std::lround(8 * k));
  const int x = v.x + v.width - pad - text_w - gap - static_cast<int>(std::max(kForceArrowPx, kVelocityArrowPx));
  const int y = v.y + v.height - options_.bottom_reserved - static_cast<int>(std::lround(40 * k));
  const int up = static_cast<int>(std::lround(5 * k));
  cv::arrowedLine(img, {x, y}, {x + int(kForceArrowPx), y}, palette::robot(0), 2, cv::LINE_AA, 0, 0.25);
  cv::putText(img, force_text, {x + int(kForceArrowPx) + gap, y + up}, kFont, lfs, palette::kText, thick, cv::LINE_AA);
  cv::arrowedLine(img, {x, y + lh}, {x + int(kVelocityArrowPx), y + lh}, palette::kVelocity, 2, cv::LINE_AA, 0, 0.2);
  cv::putText(img, speed_text, {x + int(kVelocityArrowPx) + gap, y + lh + up}, kFont, lfs, palette::kText, thick,
              cv::LINE_AA);
}

void Renderer::draw_charts(cv::Mat& img, const cv::Rect& area) const {
  const int n = 5;
  const int h = area.height / n;
  auto cell = [&](int k) { return cv::Rect(area.x + 4, area.y + k * h + 2, area.width - 8, h - 4); };
  PlotSpec spec;
  spec.x_min = 0.0;
  // The time axis grows with the run (to the next round value past now), up to its
  // duration; at the run's end (its duration or the goal) it ends there.
  const double now = t_.empty() ? 0.0 : t_.back();
  const double tick = nice_step(std::max(now, 1.0), 5);
  spec.x_max = std::min(duration_, std::max(tick, std::ceil((now + 1e-9) / tick) * tick));
  if (run_ended_ && now > 0.0) spec.x_max = now;
  spec.font_scale = 0.4 * std::clamp(img.rows / 720.0, 0.75, 2.0);  // sized with the frame, as the HUD

  spec.title = goal_line_frame_ ? "sigma, goal line frame [m]" : "sigma [m]";
  draw_plot(img, cell(0), spec,
            {{goal_line_frame_ ? "along" : "x", palette::kSeriesX, t_, sx_},
             {goal_line_frame_ ? "across" : "y (drift)", palette::kSeriesY, t_, sy_}});
  spec.title = goal_line_frame_ ? "s, goal line frame [m/s]" : "s [m/s]";
  draw_plot(img, cell(1), spec,
            {{goal_line_frame_ ? "along" : "x", palette::kSeriesX, t_, vx_},
             {goal_line_frame_ ? "across" : "y", palette::kSeriesY, t_, vy_}});
  // Minimum spans, so that float noise (1e-8 deg) draws flat instead of as motion.
  spec.title = "theta [deg]";
  spec.min_span = 0.2;
  draw_plot(img, cell(2), spec, {{"", palette::kText, t_, theta_deg_}});
  spec.title = "omega [rad/s]";
  spec.min_span = 2e-3;
  draw_plot(img, cell(3), spec, {{"", palette::kText, t_, omega_}});
  spec.min_span = 0.01;
  spec.title = "Coulomb est. error, norms |a_if^ - a_if| [N]";
  spec.x_label = "t [s]";
  std::vector<Series> errors;
  for (int i = 0; i < robots_; ++i) errors.push_back({"", palette::robot(i), t_, robot_error_[i]});
  errors.push_back({"|team total|", palette::kText, t_, total_error_, 2});
  draw_plot(img, cell(4), spec, errors);
}

}  // namespace carry::video
