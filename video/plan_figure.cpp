// plan.png: the map, the planned path and the footprint along it, one cairo page
// (cairo_page.h) as the paper's figures are drawn.
#include <cairo.h>

#include <algorithm>
#include <cmath>

#include "video/cairo_page.h"
#include "video/figures.h"
#include "video/plot.h"

namespace carry::video {

namespace {

constexpr double kPageW = 900, kPageH = 540;  // [pt]
constexpr page::Rgb kObstacle{0.47, 0.47, 0.47}, kFootprint{0.47, 0.31, 0.16}, kClearance{0.72, 0.72, 0.72},
    kGoal{0.16, 0.63, 0.24}, kPath{0.55, 0.20, 0.72};

}  // namespace

void write_plan_png(const PlanFigureData& d, const std::string& path) {
  std::string stem = path;
  if (stem.size() > 4 && stem.compare(stem.size() - 4, 4, ".png") == 0) stem.resize(stem.size() - 4);
  // The map's box, metres to points at one scale for both axes, centred in the frame.
  const double fx = 48, fy = 34, fw = kPageW - 66, fh = kPageH - 78;
  const Eigen::Vector2d lo = d.bounds_min, hi = d.bounds_max.cwiseMax(d.bounds_min + Eigen::Vector2d::Constant(1e-6));
  const double scale = std::min(fw / (hi.x() - lo.x()), fh / (hi.y() - lo.y()));
  const double bw = scale * (hi.x() - lo.x()), bh = scale * (hi.y() - lo.y());
  const double bx = fx + 0.5 * (fw - bw), by = fy + 0.5 * (fh - bh);
  auto X = [&](const Eigen::Vector2d& p) { return bx + scale * (p.x() - lo.x()); };
  auto Y = [&](const Eigen::Vector2d& p) { return by + bh - scale * (p.y() - lo.y()); };
  auto polyline = [&](cairo_t* cr, const std::vector<Eigen::Vector2d>& pts) {
    for (std::size_t i = 0; i < pts.size(); ++i)
      i == 0 ? cairo_move_to(cr, X(pts[i]), Y(pts[i])) : cairo_line_to(cr, X(pts[i]), Y(pts[i]));
  };
  page::draw(stem, kPageW, kPageH, [&](cairo_t* cr) {
    page::colour(cr, page::kBlack);
    page::text(cr, d.title, 12, 20, 13);
    // Grid and ticks every nice step, in metres.
    const double step = nice_step((hi - lo).maxCoeff(), 12);
    cairo_set_line_width(cr, 0.5);
    for (double x = std::ceil(lo.x() / step) * step; x <= hi.x() + 1e-9; x += step) {
      page::colour(cr, page::kGrey);
      cairo_move_to(cr, X({x, lo.y()}), by);
      cairo_line_to(cr, X({x, lo.y()}), by + bh);
      cairo_stroke(cr);
      page::colour(cr, page::kBlack);
      page::text(cr, tick_label(x, step), X({x, lo.y()}), by + bh + 13, 9, 0.5);
    }
    for (double y = std::ceil(lo.y() / step) * step; y <= hi.y() + 1e-9; y += step) {
      page::colour(cr, page::kGrey);
      cairo_move_to(cr, bx, Y({lo.x(), y}));
      cairo_line_to(cr, bx + bw, Y({lo.x(), y}));
      cairo_stroke(cr);
      page::colour(cr, page::kBlack);
      page::text(cr, tick_label(y, step), bx - 5, Y({lo.x(), y}) + 3, 9, 1.0);
    }
    page::text(cr, "x [m]", bx + bw, by + bh + 26, 10, 1.0);
    page::text(cr, "y [m]", bx - 34, by + 0.5 * bh, 10, 0.5, -M_PI / 2);

    cairo_save(cr);  // the world, clipped to the map's box
    cairo_rectangle(cr, bx, by, bw, bh);
    cairo_clip(cr);
    for (std::size_t i = 0; i < d.obstacles.size(); ++i) {
      polyline(cr, d.obstacles[i]);
      page::colour(cr, kObstacle);
      if (d.closed[i] && d.obstacles[i].size() >= 3) {
        cairo_close_path(cr);
        cairo_fill(cr);
      } else {
        cairo_set_line_width(cr, 2.5);
        cairo_stroke(cr);
      }
    }
    // The footprint: the payload box and the robots at their true size, and around them
    // (light) the margin the planner keeps, `clearance`.
    for (const auto& f : d.footprints) {
      if (f.size() < 4) continue;
      const Eigen::Vector2d ex = (f[1] - f[0]).normalized(), ey = (f[3] - f[0]).normalized();
      const Eigen::Vector2d c = d.clearance * (ex + ey), cx = d.clearance * (ex - ey);
      cairo_set_line_width(cr, 0.6);
      if (d.clearance > 0.0) {
        polyline(cr, {f[0] - c, f[1] + cx, f[2] + c, f[3] - cx});
        cairo_close_path(cr);
        page::colour(cr, kClearance);
        cairo_stroke(cr);
      }
      polyline(cr, {f[0], f[1], f[2], f[3]});
      cairo_close_path(cr);
      page::colour(cr, kFootprint);
      cairo_stroke(cr);
      for (std::size_t k = 4; k < f.size(); ++k) {
        if (d.clearance > 0.0) {
          cairo_new_sub_path(cr);
          cairo_arc(cr, X(f[k]), Y(f[k]), (d.robot_radius + d.clearance) * scale, 0, 2 * M_PI);
          page::colour(cr, kClearance);
          cairo_stroke(cr);
        }
        cairo_arc(cr, X(f[k]), Y(f[k]), std::max(0.8, d.robot_radius * scale), 0, 2 * M_PI);
        page::colour(cr, kFootprint);
        cairo_fill(cr);
      }
    }
    cairo_arc(cr, X(d.goal), Y(d.goal), std::max(2.0, d.goal_tolerance * scale), 0, 2 * M_PI);
    page::colour(cr, kGoal);
    cairo_set_line_width(cr, 1.5);
    cairo_stroke(cr);
    page::colour(cr, kPath);
    cairo_set_line_width(cr, 2.0);
    polyline(cr, d.polyline);
    cairo_stroke(cr);
    for (const auto& p : d.polyline) {
      cairo_arc(cr, X(p), Y(p), 2.8, 0, 2 * M_PI);
      cairo_fill(cr);
    }
    cairo_restore(cr);
    page::colour(cr, page::kBlack);
    cairo_set_line_width(cr, 0.8);
    cairo_rectangle(cr, bx, by, bw, bh);
    cairo_stroke(cr);
    page::text(cr,
               "violet: planned path of the centre of mass; brown: the footprint, robots to size, at the start and "
               "each corner; grey: its clearance; green: the goal",
               12, kPageH - 10, 9);
  }, page::Png);
}

}  // namespace carry::video
