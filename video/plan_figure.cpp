// plan.png: the map, the planned path and the footprint along it (OpenCV raster).
#include "video/figures.h"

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

}  // namespace carry::video
