// The paper-style figures of figures.h, drawn once with cairo (cairo_page.h) as PNG, SVG and
// PDF: the same page in each format, the symbols written as symbols (σ, θ, ω, â, μ).
#include "video/figures.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <stdexcept>

#include "video/cairo_page.h"
#include "video/plot.h"

namespace carry::video {

namespace {

constexpr double kPageW = 900, kPageH = 560;  // [pt]

using page::colour;
using page::kBlack;
using page::kBlue;
using page::kGrey;
using page::kRed;
using page::Rgb;
using page::text;

// The robots' colours of the videos (palette.cpp), as RGB.
constexpr Rgb kRobots[] = {{0.12, 0.47, 0.71}, {0.17, 0.63, 0.17}, {0.84, 0.15, 0.16}, {0.58, 0.40, 0.74},
                           {0.55, 0.34, 0.29}, {0.89, 0.47, 0.76}, {0.50, 0.50, 0.50}, {0.74, 0.74, 0.13},
                           {0.09, 0.75, 0.81}, {0.0, 0.0, 0.0}};

struct Line {
  std::string label;
  Rgb colour;
  const std::vector<double>* x;
  std::vector<double> y;
  double width = 1.5;
};

// A chart in the box (x, y, w, h): title above, ticks, lines, legend beside the title.
void chart(cairo_t* cr, double bx, double by, double bw, double bh, const std::string& title,
           const std::string& x_label, const std::vector<Line>& lines) {
  const double left = 58, top = 22, bottom = x_label.empty() ? 20 : 36, right = 10;
  const double x = bx + left, y = by + top, w = bw - left - right, h = bh - top - bottom;
  colour(cr, kBlack);
  text(cr, title, bx + 4, by + 14, 11);
  double lx = bx + 12 + 7.0 * title.size();
  for (const auto& l : lines) {
    if (l.label.empty()) continue;
    colour(cr, l.colour);
    cairo_rectangle(cr, lx, by + 8, 14, 3);
    cairo_fill(cr);
    text(cr, l.label, lx + 18, by + 14, 10);
    lx += 30 + 6.0 * l.label.size();
  }
  double x0 = 0, x1 = 1, y0 = INFINITY, y1 = -INFINITY;
  for (const auto& l : lines) {
    if (!l.x->empty()) x1 = std::max(x1, l.x->back());
    for (double v : l.y)
      if (std::isfinite(v)) y0 = std::min(y0, v), y1 = std::max(y1, v);
  }
  if (!(y0 <= y1)) y0 = -1, y1 = 1;
  y0 = std::min(y0, 0.0), y1 = std::max(y1, 0.0);
  if (y1 - y0 < 1e-9) y0 -= 1e-3, y1 += 1e-3;
  const double pad = 0.05 * (y1 - y0);
  y0 -= pad, y1 += pad;
  auto X = [&](double v) { return x + w * (v - x0) / (x1 - x0); };
  auto Y = [&](double v) { return y + h * (1.0 - (v - y0) / (y1 - y0)); };
  cairo_set_line_width(cr, 0.5);
  const double ys = nice_step(y1 - y0, 5), xs = nice_step(x1 - x0, 8);
  for (double v = std::ceil(y0 / ys) * ys; v <= y1; v += ys) {
    colour(cr, kGrey);
    cairo_move_to(cr, x, Y(v));
    cairo_line_to(cr, x + w, Y(v));
    cairo_stroke(cr);
    colour(cr, kBlack);
    text(cr, tick_label(v, ys), x - 4, Y(v) + 3.5, 9, 1.0);
  }
  for (double v = std::ceil(x0 / xs) * xs; v <= x1 + 1e-9; v += xs) {
    colour(cr, kGrey);
    cairo_move_to(cr, X(v), y);
    cairo_line_to(cr, X(v), y + h);
    cairo_stroke(cr);
    colour(cr, kBlack);
    text(cr, tick_label(v, xs), X(v), y + h + 12, 9, 0.5);
  }
  if (!x_label.empty()) text(cr, x_label, x + w / 2, y + h + 28, 10, 0.5);
  colour(cr, kBlack);
  cairo_set_line_width(cr, 0.8);
  cairo_rectangle(cr, x, y, w, h);
  cairo_stroke(cr);
  cairo_save(cr);
  cairo_rectangle(cr, x, y, w, h);
  cairo_clip(cr);
  for (const auto& l : lines) {
    colour(cr, l.colour);
    cairo_set_line_width(cr, l.width);
    bool pen = false;
    for (std::size_t i = 0; i < l.y.size() && i < l.x->size(); ++i) {
      if (!std::isfinite(l.y[i])) {
        pen = false;
        continue;
      }
      if (pen) cairo_line_to(cr, X((*l.x)[i]), Y(l.y[i]));
      else cairo_move_to(cr, X((*l.x)[i]), Y(l.y[i]));
      pen = true;
    }
    cairo_stroke(cr);
  }
  cairo_restore(cr);
}

std::vector<double> column(const FigureData& d, const std::function<double(const FigureSample&)>& get) {
  std::vector<double> v;
  v.reserve(d.samples.size());
  for (const auto& s : d.samples) v.push_back(get(s));
  return v;
}

// Draws one page with `draw` into STEM.png, STEM.svg and STEM.pdf.
void page(const std::string& stem, double w, double h, const std::function<void(cairo_t*)>& draw,
          std::vector<std::string>& written) {
  for (auto& path : page::draw(stem, w, h, draw)) written.push_back(path);
}

void timeseries(const FigureData& d, const std::string& stem, std::vector<std::string>& written) {
  page(stem, kPageW, kPageH, [&](cairo_t* cr) {
    colour(cr, kBlack);
    text(cr, d.title + " — time evolution (cf. the paper's Figs. 4, 7)", 12, 20, 13);
    const auto t = column(d, [](const FigureSample& s) { return s.t; });
    const bool per_line = d.route.size() >= 2;
    const double w = (kPageW - 30) / 2, h = (kPageH - 40) / 2;
    chart(cr, 10, 30, w, h, per_line ? "σ, goal line frame [m]" : "σ [m]", "t [s]",
          {{per_line ? "along" : "σx", kBlue, &t, column(d, [](const FigureSample& s) { return s.sigma.x(); })},
           {per_line ? "across" : "σy (drift)", kRed, &t, column(d, [](const FigureSample& s) { return s.sigma.y(); })}});
    chart(cr, 20 + w, 30, w, h, per_line ? "s, goal line frame [m/s]" : "s = ẋ − v_des d [m/s]", "t [s]",
          {{per_line ? "along" : "sx", kBlue, &t, column(d, [](const FigureSample& s) { return s.s.x(); })},
           {per_line ? "across" : "sy", kRed, &t, column(d, [](const FigureSample& s) { return s.s.y(); })}});
    chart(cr, 10, 30 + h, w, h, "θ − θ(0) [°]", "t [s]",
          {{"", kBlack, &t, column(d, [](const FigureSample& s) { return s.rotation * 180.0 / M_PI; })}});
    chart(cr, 20 + w, 30 + h, w, h, "ω [rad/s]", "t [s]",
          {{"", kBlack, &t, column(d, [](const FigureSample& s) { return s.omega; })}});
  }, written);
}

void estimates(const FigureData& d, const std::string& stem, std::vector<std::string>& written) {
  page(stem, kPageW, kPageH * 1.4, [&](cairo_t* cr) {
    colour(cr, kBlack);
    text(cr, d.title + " — estimates (cf. the paper's Figs. 5, 8)", 12, 20, 13);
    const auto t = column(d, [](const FigureSample& s) { return s.t; });
    const std::size_t n = d.samples.empty() ? 0 : d.samples.front().coulomb_error.size();
    const double h = (kPageH * 1.4 - 40) / 4, w = kPageW - 20;
    for (int axis = 0; axis < 2; ++axis) {
      std::vector<Line> lines;
      for (std::size_t i = 0; i < n; ++i)
        lines.push_back({n <= 10 ? "robot " + std::to_string(i + 1) : "", kRobots[i % 10], &t,
                         column(d, [i, axis](const FigureSample& s) { return s.coulomb_error[i](axis); }), 1.2});
      chart(cr, 10, 30 + axis * h, w, h, axis == 0 ? "âifx − aifx [N]" : "âify − aify [N]", "t [s]", lines);
    }
    chart(cr, 10, 30 + 2 * h, w, h, "Σi âif − μf m g ev [N]", "t [s]",
          {{"x", kBlue, &t, column(d, [](const FigureSample& s) { return s.coulomb_total_error.x(); })},
           {"y", kRed, &t, column(d, [](const FigureSample& s) { return s.coulomb_total_error.y(); })}});
    chart(cr, 10, 30 + 3 * h, w, h, "viscous: Σi âiv and μv [N s/m]", "t [s]",
          {{"Σ âiv", kBlue, &t, column(d, [](const FigureSample& s) { return s.viscous_sum; })},
           {"μv", kBlack, &t, column(d, [](const FigureSample& s) { return s.viscous_true; }), 0.8}});
  }, written);
}

void snapshots(const FigureData& d, const std::string& stem, std::vector<std::string>& written) {
  // The world box: the trail, the snapshots' footprints and the obstacles.
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(INFINITY), hi = -lo;
  auto grow = [&](const Eigen::Vector2d& p) { lo = lo.cwiseMin(p), hi = hi.cwiseMax(p); };
  for (const auto& p : d.trail) grow(p);
  for (const auto& s : d.snapshots)
    for (const auto& r : s.robots) grow(r);
  if (d.has_goal) grow(d.goal - Eigen::Vector2d::Constant(d.goal_tolerance)), grow(d.goal + Eigen::Vector2d::Constant(d.goal_tolerance));
  if (!std::isfinite(lo.x())) lo = {-1, -1}, hi = {1, 1};
  const double margin = 0.5 + 0.5 * d.payload_size.maxCoeff();
  lo -= Eigen::Vector2d::Constant(margin), hi += Eigen::Vector2d::Constant(margin);
  const double bx = 50, by = 36, bw = kPageW - 70, bh = kPageH - 90;
  const double scale = std::min(bw / (hi.x() - lo.x()), bh / (hi.y() - lo.y()));
  const Eigen::Vector2d mid = 0.5 * (lo + hi);
  auto X = [&](const Eigen::Vector2d& p) { return bx + bw / 2 + scale * (p.x() - mid.x()); };
  auto Y = [&](const Eigen::Vector2d& p) { return by + bh / 2 - scale * (p.y() - mid.y()); };
  auto polygon = [&](cairo_t* cr, const std::vector<Eigen::Vector2d>& pts) {
    for (std::size_t i = 0; i < pts.size(); ++i)
      i == 0 ? cairo_move_to(cr, X(pts[i]), Y(pts[i])) : cairo_line_to(cr, X(pts[i]), Y(pts[i]));
  };
  page(stem, kPageW, kPageH, [&](cairo_t* cr) {
    colour(cr, kBlack);
    text(cr, d.title + " — snapshots (cf. the paper's Figs. 3, 6)", 12, 20, 13);
    cairo_save(cr);
    cairo_rectangle(cr, bx, by, bw, bh);
    cairo_clip(cr);
    for (const auto& p : d.patches) {  // patches under everything
      polygon(cr, p);
      cairo_close_path(cr);
      cairo_set_source_rgba(cr, 0.78, 0.75, 0.43, 0.45);
      cairo_fill(cr);
    }
    for (std::size_t i = 0; i < d.obstacles.size(); ++i) {
      polygon(cr, d.obstacles[i]);
      cairo_set_source_rgb(cr, 0.47, 0.47, 0.47);
      if (d.obstacle_closed[i]) {
        cairo_close_path(cr);
        cairo_fill(cr);
      } else {
        cairo_set_line_width(cr, 2.5);
        cairo_stroke(cr);
      }
    }
    if (d.has_goal) {  // the goal region, filled once reached
      cairo_arc(cr, X(d.goal), Y(d.goal), d.goal_tolerance * scale, 0, 2 * M_PI);
      cairo_set_source_rgba(cr, 0.16, 0.63, 0.24, d.goal_time >= 0.0 ? 0.25 : 0.0);
      cairo_fill_preserve(cr);
      cairo_set_source_rgb(cr, 0.16, 0.63, 0.24);
      cairo_set_line_width(cr, 1.5);
      cairo_stroke(cr);
    }
    // The desired line, dashed, and the path of the centre of mass.
    const double dash[] = {6, 4};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_set_source_rgb(cr, 0.24, 0.55, 0.24);
    cairo_set_line_width(cr, 1);
    const double reach = 2 * (hi - lo).norm();
    cairo_move_to(cr, X(d.line_origin - reach * d.line_direction), Y(d.line_origin - reach * d.line_direction));
    cairo_line_to(cr, X(d.line_origin + reach * d.line_direction), Y(d.line_origin + reach * d.line_direction));
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    colour(cr, kBlue);
    cairo_set_line_width(cr, 1.5);
    polygon(cr, d.trail);
    cairo_stroke(cr);
    for (const auto& s : d.snapshots) {
      const Eigen::Vector2d ex(std::cos(s.payload_angle), std::sin(s.payload_angle)), ey(-ex.y(), ex.x());
      const Eigen::Vector2d hx = 0.5 * d.payload_size.x() * ex, hy = 0.5 * d.payload_size.y() * ey;
      polygon(cr, {s.payload_center - hx - hy, s.payload_center + hx - hy, s.payload_center + hx + hy,
                   s.payload_center - hx + hy});
      cairo_close_path(cr);
      cairo_set_source_rgba(cr, 0.93, 0.66, 0.38, 0.6);
      cairo_fill_preserve(cr);
      cairo_set_source_rgb(cr, 0.47, 0.31, 0.16);
      cairo_set_line_width(cr, 0.8);
      cairo_stroke(cr);
      for (std::size_t i = 0; i < s.robots.size(); ++i) {
        colour(cr, kRobots[i % 10]);
        cairo_arc(cr, X(s.robots[i]), Y(s.robots[i]), std::max(1.5, d.robot_radius * scale), 0, 2 * M_PI);
        cairo_fill(cr);
      }
      colour(cr, kBlack);
      char label[32];
      std::snprintf(label, sizeof label, "t = %.0f s", s.t);
      text(cr, label, X(s.payload_center), Y(s.payload_center + 0.5 * d.payload_size.maxCoeff() * Eigen::Vector2d::UnitY()) - 4, 9, 0.5);
    }
    cairo_restore(cr);
    colour(cr, kBlack);
    cairo_set_line_width(cr, 0.8);
    cairo_rectangle(cr, bx, by, bw, bh);
    cairo_stroke(cr);
    // A scale bar of one nice step.
    const double step = nice_step((hi - lo).maxCoeff(), 8);
    cairo_move_to(cr, bx + 10, by + bh + 18);
    cairo_line_to(cr, bx + 10 + step * scale, by + bh + 18);
    cairo_stroke(cr);
    text(cr, tick_label(step, step) + " m", bx + 14 + step * scale, by + bh + 22, 10);
    text(cr, "green dashed: desired line; blue: path of the centre of mass; grey: obstacles; khaki: patches; green ring: goal",
         bx, by + bh + 38, 9);
  }, written);
}

}  // namespace

std::vector<std::string> write_figures(const FigureData& data, const std::string& dir) {
  namespace fs = std::filesystem;
  std::vector<std::string> written;
  snapshots(data, (fs::path(dir) / "snapshots").string(), written);
  timeseries(data, (fs::path(dir) / "timeseries").string(), written);
  estimates(data, (fs::path(dir) / "estimates").string(), written);
  return written;
}

}  // namespace carry::video
