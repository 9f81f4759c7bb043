#include "video/figures.h"
#include "video/vector_figures.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "video/camera.h"
#include "video/palette.h"
#include "video/plot.h"

namespace carry::video {

namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

cv::Point ipt(const cv::Point2d& p) { return {int(std::lround(p.x)), int(std::lround(p.y))}; }

void save(const std::string& path, const cv::Mat& img, std::vector<std::string>& written) {
  bool ok = false;
  try {
    ok = cv::imwrite(path, img);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) throw std::runtime_error(path + ": cannot write the figure");
  written.push_back(path);
}

void heading(cv::Mat& img, const std::string& text) {
  cv::putText(img, text, {20, 34}, kFont, 0.8, palette::kText, 1, cv::LINE_AA);
}

cv::Mat snapshots(const FigureData& d) {
  cv::Mat img(900, 1500, CV_8UC3, palette::kBackground);
  heading(img, d.title + " - snapshots of the payload (cf. the paper's Figs. 3, 6)");
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(INFINITY), hi = -lo;
  for (const auto& p : d.trail) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  for (const auto& s : d.snapshots)
    for (const auto& r : s.robots) lo = lo.cwiseMin(r), hi = hi.cwiseMax(r);
  if (d.has_goal) {
    lo = lo.cwiseMin(d.goal - Eigen::Vector2d::Constant(d.goal_tolerance));
    hi = hi.cwiseMax(d.goal + Eigen::Vector2d::Constant(d.goal_tolerance));
  }
  if (!(lo.x() <= hi.x())) lo.setZero(), hi.setOnes();
  const cv::Rect view(90, 60, img.cols - 120, img.rows - 130);
  const Camera cam = Camera::framing(view, lo, hi, 0.3);
  const Eigen::Vector2d wlo = cam.world_min(), whi = cam.world_max();

  // Metre axes: grid, tick labels on the left and bottom.
  const double step = nice_step(view.width / cam.scale(), 12);
  int base = 0;
  for (double x = std::ceil(wlo.x() / step) * step; x <= whi.x(); x += step) {
    const int px = ipt(cam.to_pixel({x, 0})).x;
    cv::line(img, {px, view.y}, {px, view.y + view.height}, palette::kGrid, 1);
    const std::string l = tick_label(x, step);
    cv::putText(img, l, {px - cv::getTextSize(l, kFont, 0.5, 1, &base).width / 2, view.y + view.height + 22},
                kFont, 0.5, palette::kText, 1, cv::LINE_AA);
  }
  for (double y = std::ceil(wlo.y() / step) * step; y <= whi.y(); y += step) {
    const int py = ipt(cam.to_pixel({0, y})).y;
    cv::line(img, {view.x, py}, {view.x + view.width, py}, palette::kGrid, 1);
    const std::string l = tick_label(y, step);
    cv::putText(img, l, {view.x - 10 - cv::getTextSize(l, kFont, 0.5, 1, &base).width, py + 6}, kFont, 0.5,
                palette::kText, 1, cv::LINE_AA);
  }
  cv::putText(img, "x [m]", {view.x + view.width / 2, view.y + view.height + 44}, kFont, 0.55, palette::kText, 1,
              cv::LINE_AA);
  cv::putText(img, "y [m]", {12, view.y - 8}, kFont, 0.55, palette::kText, 1, cv::LINE_AA);

  if (!d.patches.empty()) {  // friction patches, tinted under the rest
    cv::Mat layer = img.clone();
    for (const auto& patch : d.patches) {
      std::vector<cv::Point> pts;
      for (const auto& p : patch) pts.push_back(ipt(cam.to_pixel(p)));
      cv::fillPoly(layer, std::vector<std::vector<cv::Point>>{pts}, palette::kPatch, cv::LINE_AA);
    }
    cv::addWeighted(layer, 0.45, img, 0.55, 0.0, img);
  }
  for (std::size_t i = 0; i < d.obstacles.size(); ++i) {
    std::vector<cv::Point> pts;
    for (const auto& p : d.obstacles[i]) pts.push_back(ipt(cam.to_pixel(p)));
    if (d.obstacle_closed[i] && pts.size() >= 3)
      cv::fillPoly(img, std::vector<std::vector<cv::Point>>{pts}, palette::kObstacle, cv::LINE_AA);
    else if (pts.size() >= 2)
      cv::polylines(img, pts, false, palette::kObstacleEdge, 3, cv::LINE_AA);
  }
  if (d.has_goal) {  // the goal region, filled once reached
    const cv::Point g = ipt(cam.to_pixel(d.goal));
    const int r = std::max(3, int(std::lround(d.goal_tolerance * cam.scale())));
    if (d.goal_time >= 0.0) {
      cv::Mat layer = img.clone();
      cv::circle(layer, g, r, palette::kGoal, cv::FILLED, cv::LINE_AA);
      cv::addWeighted(layer, 0.25, img, 0.75, 0.0, img);
    }
    cv::circle(img, g, r, palette::kGoal, 2, cv::LINE_AA);
  }
  if (d.route.size() >= 2) {
    std::vector<cv::Point> pts;
    for (const auto& p : d.route) pts.push_back(ipt(cam.to_pixel(p)));
    cv::polylines(img, pts, false, palette::kRoute, 2, cv::LINE_AA);
  } else {
    const double reach = 2.0 * (whi - wlo).norm();
    cv::line(img, ipt(cam.to_pixel(d.line_origin - reach * d.line_direction)),
             ipt(cam.to_pixel(d.line_origin + reach * d.line_direction)), palette::kDesiredLine, 1, cv::LINE_AA);
  }
  std::vector<cv::Point> trail;
  for (const auto& p : d.trail) trail.push_back(ipt(cam.to_pixel(p)));
  if (trail.size() >= 2) cv::polylines(img, trail, false, palette::kTrail, 2, cv::LINE_AA);

  const int r = std::max(3, int(std::lround(d.robot_radius * cam.scale())));
  for (std::size_t k = 0; k < d.snapshots.size(); ++k) {
    const auto& s = d.snapshots[k];
    const Eigen::Vector2d hx = 0.5 * d.payload_size.x() * Eigen::Vector2d(std::cos(s.payload_angle), std::sin(s.payload_angle));
    const Eigen::Vector2d hy = 0.5 * d.payload_size.y() * Eigen::Vector2d(-std::sin(s.payload_angle), std::cos(s.payload_angle));
    const std::vector<cv::Point> box = {
        ipt(cam.to_pixel(s.payload_center - hx - hy)), ipt(cam.to_pixel(s.payload_center + hx - hy)),
        ipt(cam.to_pixel(s.payload_center + hx + hy)), ipt(cam.to_pixel(s.payload_center - hx + hy))};
    cv::Mat layer = img.clone();
    cv::fillConvexPoly(layer, box, palette::kPayload, cv::LINE_AA);
    cv::addWeighted(layer, 0.55, img, 0.45, 0.0, img);
    cv::polylines(img, box, true, palette::kPayloadEdge, 1, cv::LINE_AA);
    for (std::size_t i = 0; i < s.robots.size(); ++i) {
      cv::circle(img, ipt(cam.to_pixel(s.robots[i])), r, palette::robot(int(i)), cv::FILLED, cv::LINE_AA);
      cv::circle(img, ipt(cam.to_pixel(s.robots[i])), r, cv::Scalar(30, 30, 30), 1, cv::LINE_AA);
    }
    char label[32];
    std::snprintf(label, sizeof label, "t=%.0f s", s.t);
    const cv::Point c = ipt(cam.to_pixel(s.payload_center));
    const int top = std::min({box[0].y, box[1].y, box[2].y, box[3].y});
    cv::putText(img, label, {c.x - 25, top - 8}, kFont, 0.5, palette::kText, 1, cv::LINE_AA);
  }
  cv::putText(img, "green: desired line (violet: planned goal lines); blue: path of the centre of mass; grey: obstacles; khaki: patches; green ring: goal", {view.x, img.rows - 8},
              kFont, 0.5, palette::kText, 1, cv::LINE_AA);
  return img;
}

std::vector<double> column(const FigureData& d, double (*get)(const FigureSample&)) {
  std::vector<double> v;
  for (const auto& s : d.samples) v.push_back(get(s));
  return v;
}

cv::Mat timeseries(const FigureData& d) {
  cv::Mat img(900, 1500, CV_8UC3, palette::kBackground);
  heading(img, d.title + " - time evolution (cf. the paper's Figs. 4, 7)");
  const auto t = column(d, [](const FigureSample& s) { return s.t; });
  PlotSpec spec;
  spec.x_min = 0.0;
  spec.x_max = t.empty() ? 1.0 : t.back();
  spec.font_scale = 0.55;
  spec.x_label = "t [s]";
  const int w = (img.cols - 60) / 2, h = (img.rows - 70) / 2;
  auto cell = [&](int i, int j) { return cv::Rect(20 + j * (w + 20), 55 + i * (h + 5), w, h); };
  // With a planned route the samples are in the frame of the active goal line.
  const bool per_line = d.route.size() >= 2;
  spec.title = per_line ? "sigma, goal line frame [m]" : "sigma [m]";
  draw_plot(img, cell(0, 0), spec,
            {{per_line ? "along (lag)" : "sigma_x", palette::kSeriesX, t,
              column(d, [](const FigureSample& s) { return s.sigma.x(); }), 2},
             {per_line ? "across" : "sigma_y = drift", palette::kSeriesY, t,
              column(d, [](const FigureSample& s) { return s.sigma.y(); }), 2}});
  spec.title = per_line ? "velocity error, goal line frame [m/s]" : "velocity error [m/s]";
  draw_plot(img, cell(0, 1), spec,
            {{per_line ? "along" : "s_x", palette::kSeriesX, t, column(d, [](const FigureSample& s) { return s.s.x(); }), 2},
             {per_line ? "across" : "s_y", palette::kSeriesY, t, column(d, [](const FigureSample& s) { return s.s.y(); }), 2}});
  spec.title = "payload rotation theta [deg]";
  draw_plot(img, cell(1, 0), spec,
            {{"", palette::kText, t, column(d, [](const FigureSample& s) { return s.rotation * 180.0 / M_PI; }), 2}});
  spec.title = "angular velocity omega [rad/s]";
  draw_plot(img, cell(1, 1), spec, {{"", palette::kText, t, column(d, [](const FigureSample& s) { return s.omega; }), 2}});
  return img;
}

cv::Mat estimates(const FigureData& d) {
  cv::Mat img(1250, 1500, CV_8UC3, palette::kBackground);
  heading(img, d.title + " - Coulomb estimate errors (cf. Figs. 5, 8), viscous estimate");
  const auto t = column(d, [](const FigureSample& s) { return s.t; });
  const std::size_t n = d.samples.empty() ? 0 : d.samples.front().coulomb_error.size();
  PlotSpec spec;
  spec.x_min = 0.0;
  spec.x_max = t.empty() ? 1.0 : t.back();
  spec.font_scale = 0.55;
  spec.x_label = "t [s]";
  const int h = (img.rows - 95) / 4;
  auto cell = [&](int i) { return cv::Rect(20, 55 + i * (h + 5), img.cols - 40, h); };
  for (int axis = 0; axis < 2; ++axis) {
    std::vector<Series> per_robot;
    for (std::size_t i = 0; i < n; ++i) {
      Series s{n <= 10 ? "robot " + std::to_string(i + 1) : "", palette::robot(int(i)), t, {}, 2};
      for (const auto& smp : d.samples) s.y.push_back(smp.coulomb_error[i](axis));
      per_robot.push_back(std::move(s));
    }
    spec.title = axis == 0 ? "a_ifx^ - a_ifx [N]" : "a_ify^ - a_ify [N]";
    draw_plot(img, cell(axis), spec, per_robot);
  }
  spec.title = "team total: sum a_if^ - mu_f m g e_v [N]";
  draw_plot(img, cell(2), spec,
            {{"x", palette::kSeriesX, t, column(d, [](const FigureSample& s) { return s.coulomb_total_error.x(); }), 2},
             {"y", palette::kSeriesY, t, column(d, [](const FigureSample& s) { return s.coulomb_total_error.y(); }), 2}});
  spec.title = "viscous: team sum a_iv^ and the floor's mu_v [N s/m]";
  draw_plot(img, cell(3), spec,
            {{"sum a_iv^", palette::kSeriesX, t, column(d, [](const FigureSample& s) { return s.viscous_sum; }), 2},
             {"mu_v", palette::kText, t, column(d, [](const FigureSample& s) { return s.viscous_true; }), 1}});
  cv::putText(img, "Per robot, a_if = mu_f m g e_v / N (the paper's shares eps_if are not observable; equal shares assumed). "
                   "The total needs no such assumption.",
              {20, img.rows - 10}, kFont, 0.5, palette::kText, 1, cv::LINE_AA);
  return img;
}

}  // namespace

void write_plan_png(const PlanFigureData& d, const std::string& path) {
  cv::Mat img(900, 1500, CV_8UC3, palette::kBackground);
  heading(img, d.title);
  const cv::Rect view(70, 55, img.cols - 100, img.rows - 110);
  const Camera cam = Camera::framing(view, d.bounds_min, d.bounds_max, 0.0);
  auto P = [&](const Eigen::Vector2d& w) { return ipt(cam.to_pixel(w)); };
  cv::rectangle(img, P({d.bounds_min.x(), d.bounds_max.y()}), P({d.bounds_max.x(), d.bounds_min.y()}),
                cv::Scalar(255, 255, 255), cv::FILLED);
  const double step = nice_step((d.bounds_max - d.bounds_min).maxCoeff(), 12);
  int base = 0;
  for (double x = std::ceil(d.bounds_min.x() / step) * step; x <= d.bounds_max.x(); x += step) {
    cv::line(img, P({x, d.bounds_min.y()}), P({x, d.bounds_max.y()}), palette::kGrid, 1);
    const std::string l = tick_label(x, step);
    cv::putText(img, l, P({x, d.bounds_min.y()}) + cv::Point(-cv::getTextSize(l, kFont, 0.5, 1, &base).width / 2, 20),
                kFont, 0.5, palette::kText, 1, cv::LINE_AA);
  }
  for (double y = std::ceil(d.bounds_min.y() / step) * step; y <= d.bounds_max.y(); y += step) {
    cv::line(img, P({d.bounds_min.x(), y}), P({d.bounds_max.x(), y}), palette::kGrid, 1);
    const std::string l = tick_label(y, step);
    cv::putText(img, l, P({d.bounds_min.x(), y}) + cv::Point(-8 - cv::getTextSize(l, kFont, 0.5, 1, &base).width, 5),
                kFont, 0.5, palette::kText, 1, cv::LINE_AA);
  }
  // Everything of the world inside the plot box: drawn on the box's own view, which clips.
  const cv::Point tl = P({d.bounds_min.x(), d.bounds_max.y()}), br = P({d.bounds_max.x(), d.bounds_min.y()});
  const cv::Rect box_px = cv::Rect(tl, br + cv::Point(1, 1)) & cv::Rect(0, 0, img.cols, img.rows);
  cv::Mat world = img(box_px);
  auto Q = [&](const Eigen::Vector2d& w) { return P(w) - box_px.tl(); };
  for (std::size_t i = 0; i < d.obstacles.size(); ++i) {
    std::vector<cv::Point> pts;
    for (const auto& p : d.obstacles[i]) pts.push_back(Q(p));
    if (d.closed[i] && pts.size() >= 3)
      cv::fillPoly(world, std::vector<std::vector<cv::Point>>{pts}, palette::kObstacle, cv::LINE_AA);
    else if (pts.size() >= 2)
      cv::polylines(world, pts, false, palette::kObstacleEdge, 3, cv::LINE_AA);
  }
  // The footprint: the payload box and the robots at their true size, and around them
  // (light) the margin the planner keeps, `clearance`.
  const int r = std::max(1, int(std::lround(d.robot_radius * cam.scale())));
  const int margin_r = std::max(2, int(std::lround((d.robot_radius + d.clearance) * cam.scale())));
  const cv::Scalar light(200, 200, 200);
  for (const auto& f : d.footprints) {
    if (f.size() < 4) continue;
    const Eigen::Vector2d ex = (f[1] - f[0]).normalized(), ey = (f[3] - f[0]).normalized(), c = d.clearance * (ex + ey);
    const Eigen::Vector2d cx = d.clearance * (ex - ey);
    std::vector<cv::Point> grown = {Q(f[0] - c), Q(f[1] + cx), Q(f[2] + c), Q(f[3] - cx)};
    if (d.clearance > 0.0) cv::polylines(world, grown, true, light, 1, cv::LINE_AA);
    std::vector<cv::Point> box = {Q(f[0]), Q(f[1]), Q(f[2]), Q(f[3])};
    cv::polylines(world, box, true, palette::kPayloadEdge, 1, cv::LINE_AA);
    for (std::size_t k = 4; k < f.size(); ++k) {
      if (d.clearance > 0.0) cv::circle(world, Q(f[k]), margin_r, light, 1, cv::LINE_AA);
      cv::circle(world, Q(f[k]), r, palette::kPayloadEdge, cv::FILLED, cv::LINE_AA);
    }
  }
  cv::circle(world, Q(d.goal), std::max(3, int(std::lround(d.goal_tolerance * cam.scale()))), palette::kGoal, 2,
             cv::LINE_AA);
  std::vector<cv::Point> poly;
  for (const auto& p : d.polyline) poly.push_back(Q(p));
  if (poly.size() >= 2) cv::polylines(world, poly, false, palette::kRouteActive, 3, cv::LINE_AA);
  for (const auto& p : poly) cv::circle(world, p, 5, palette::kRouteActive, cv::FILLED, cv::LINE_AA);
  cv::rectangle(img, box_px, cv::Scalar(120, 120, 120), 1);
  cv::putText(img, "violet: planned path of the centre of mass; brown: the footprint, robots to size, at the start and "
                   "each corner; grey: its clearance; green: the goal; metres",
              {20, img.rows - 15}, kFont, 0.5, palette::kText, 1, cv::LINE_AA);
  std::vector<std::string> written;
  save(path, img, written);
}

std::vector<std::string> write_figures(const FigureData& data, const std::string& dir) {
  namespace fs = std::filesystem;
  std::vector<std::string> written;
  save((fs::path(dir) / "snapshots.png").string(), snapshots(data), written);
  save((fs::path(dir) / "timeseries.png").string(), timeseries(data), written);
  save((fs::path(dir) / "estimates.png").string(), estimates(data), written);
  for (auto& f : write_vector_figures(data, dir)) written.push_back(f);  // SVG and PDF, with symbols
  return written;
}

}  // namespace carry::video
