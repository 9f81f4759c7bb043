#include "video/sweep_plots.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>

#include "video/cairo_page.h"
#include "video/hud_text.h"
#include "video/plot.h"

namespace carry::video {

namespace {

constexpr double kW = 800, kH = 500;                                  // [pt]
constexpr double kLeft = 90, kRight = 30, kTop = 50, kBottom = 80;    // margins [pt]

std::string fmt(double v) { return format("%.3g", v); }

using page::text;

// Draws with `draw` onto a PNG and an SVG page of the same size (cairo_page.h).
std::vector<std::string> render(const std::string& stem, const std::function<void(cairo_t*)>& draw) {
  return page::draw(stem, kW, kH, draw, page::Png | page::Svg);
}

void frame(cairo_t* cr, const std::string& title, const std::string& xl, const std::string& yl) {
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  text(cr, title, kW / 2, 28, 16, 0.5);
  text(cr, xl, kLeft + (kW - kLeft - kRight) / 2, kH - 22, 13, 0.5);
  text(cr, yl, 24, kTop + (kH - kTop - kBottom) / 2, 13, 0.5, -M_PI / 2);
}

}  // namespace

std::vector<std::string> write_band_plot(const BandPlot& p, const std::string& stem) {
  // Colour-blind-safe line colours (Okabe-Ito), one per series.
  static const double kColours[][3] = {{0.0, 0.45, 0.70}, {0.84, 0.37, 0.0}, {0.0, 0.62, 0.45}, {0.80, 0.47, 0.65},
                                       {0.34, 0.71, 0.91}, {0.90, 0.62, 0.0}, {0.35, 0.35, 0.35}};
  return render(stem, [&](cairo_t* cr) {
    frame(cr, p.title, p.x_label, p.y_label);
    if (p.series.empty()) return;
    const auto& axis = p.series.front().points;
    bool numeric = !axis.empty();
    for (const auto& s : p.series)
      for (const auto& b : s.points) numeric = numeric && b.numeric;
    double x0 = 0, x1 = std::max<double>(1, axis.size() - 1), y0 = INFINITY, y1 = -INFINITY;
    if (numeric) {
      x0 = INFINITY, x1 = -INFINITY;
      for (const auto& b : axis) x0 = std::min(x0, b.x), x1 = std::max(x1, b.x);
      if (x1 == x0) x0 -= 1, x1 += 1;
    }
    for (const auto& s : p.series)
      for (const auto& b : s.points)
        for (double v : {b.mean, b.lo, b.hi})
          if (std::isfinite(v)) y0 = std::min(y0, v), y1 = std::max(y1, v);
    if (!std::isfinite(y0)) y0 = 0, y1 = 1;
    if (y1 - y0 < 1e-12 * std::max(1.0, std::abs(y0))) y0 -= 0.5 * std::max(1e-9, std::abs(y0)), y1 += 0.5 * std::max(1e-9, std::abs(y1));
    const double pad = 0.05 * (y1 - y0);
    y0 -= pad, y1 += pad;
    const double w = kW - kLeft - kRight, h = kH - kTop - kBottom;
    auto X = [&](const std::vector<BandPoint>& pts, std::size_t i) {
      return kLeft + w * ((numeric ? pts[i].x : double(i)) - x0) / (x1 - x0);
    };
    auto Y = [&](double v) { return kTop + h * (1.0 - (v - y0) / (y1 - y0)); };
    cairo_set_line_width(cr, 1.0);
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    cairo_rectangle(cr, kLeft, kTop, w, h);
    cairo_stroke(cr);
    // y ticks at 1, 2 or 5 times a power of ten, with a light grid.
    const double ys = nice_step(y1 - y0, 5);
    for (double v = std::ceil(y0 / ys) * ys; v <= y1 + 1e-9 * ys; v += ys) {
      cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
      cairo_set_line_width(cr, 0.5);
      cairo_move_to(cr, kLeft, Y(v));
      cairo_line_to(cr, kLeft + w, Y(v));
      cairo_stroke(cr);
      cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
      text(cr, tick_label(v, ys), kLeft - 6, Y(v) + 4, 11, 1.0);
    }
    for (std::size_t i = 0; i < axis.size(); ++i) text(cr, axis[i].label, X(axis, i), kTop + h + 18, 11, 0.5);
    for (std::size_t k = 0; k < p.series.size(); ++k) {
      const auto& pts = p.series[k].points;
      const double* c = kColours[k % 7];
      // The band, then the mean.
      cairo_set_source_rgba(cr, c[0], c[1], c[2], p.series.size() > 1 ? 0.15 : 0.25);
      bool started = false;
      for (std::size_t i = 0; i < pts.size(); ++i) {
        if (!std::isfinite(pts[i].hi)) continue;
        if (started)
          cairo_line_to(cr, X(pts, i), Y(pts[i].hi));
        else
          cairo_move_to(cr, X(pts, i), Y(pts[i].hi));
        started = true;
      }
      for (std::size_t i = pts.size(); i-- > 0;)
        if (std::isfinite(pts[i].lo)) cairo_line_to(cr, X(pts, i), Y(pts[i].lo));
      cairo_close_path(cr);
      cairo_fill(cr);
      cairo_set_source_rgb(cr, c[0], c[1], c[2]);
      cairo_set_line_width(cr, 2.0);
      for (std::size_t i = 0; i < pts.size(); ++i) {
        if (i == 0)
          cairo_move_to(cr, X(pts, i), Y(pts[i].mean));
        else
          cairo_line_to(cr, X(pts, i), Y(pts[i].mean));
      }
      cairo_stroke(cr);
      for (std::size_t i = 0; i < pts.size(); ++i) {
        cairo_arc(cr, X(pts, i), Y(pts[i].mean), 3.5, 0, 2 * M_PI);
        cairo_fill(cr);
      }
    }
    // The legend, top right inside the box, as wide as its longest name (smaller type
    // when that would not fit), on white so that the bands do not hide it.
    double widest = 0;
    for (const auto& s : p.series) widest = std::max(widest, page::text_width(cr, s.name, 11));
    if (widest > 0) {
      const double size = std::min(11.0, 11.0 * (w - 60) / widest);
      const double lw = widest * size / 11 + 34, lx = kLeft + w - lw - 6;
      cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
      cairo_rectangle(cr, lx - 4, kTop + 4, lw + 4, 16.0 * p.series.size() + 6);
      cairo_fill(cr);
      for (std::size_t k = 0; k < p.series.size(); ++k) {
        if (p.series[k].name.empty()) continue;
        const double* c = kColours[k % 7];
        const double ly = kTop + 16 + 16 * k;
        cairo_set_source_rgb(cr, c[0], c[1], c[2]);
        cairo_rectangle(cr, lx, ly - 8, 18, 4);
        cairo_fill(cr);
        cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
        text(cr, p.series[k].name, lx + 24, ly - 2, size, 0.0);
      }
    }
  });
}

std::vector<std::string> write_heat_map(const HeatMap& m, const std::string& stem) {
  return render(stem, [&](cairo_t* cr) {
    frame(cr, m.title, m.x_label, m.y_label);
    const double w = kW - kLeft - kRight - 70, h = kH - kTop - kBottom;
    const double cw = w / std::max<std::size_t>(1, m.xs.size()), ch = h / std::max<std::size_t>(1, m.ys.size());
    for (std::size_t r = 0; r < m.ys.size(); ++r)
      for (std::size_t c = 0; c < m.xs.size(); ++c) {
        const double v = m.rate[r][c];
        const double x = kLeft + c * cw, y = kTop + (m.ys.size() - 1 - r) * ch;
        if (std::isfinite(v))
          cairo_set_source_rgb(cr, 0.9 - 0.75 * v, 0.35 + 0.45 * v, 0.3);  // red (0) to green (1)
        else
          cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
        cairo_rectangle(cr, x, y, cw, ch);
        cairo_fill(cr);
        cairo_set_source_rgb(cr, 1, 1, 1);
        cairo_rectangle(cr, x, y, cw, ch);
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0.05, 0.05, 0.05);
        if (std::isfinite(v)) text(cr, fmt(100 * v) + " % (" + std::to_string(m.runs[r][c]) + ")", x + cw / 2, y + ch / 2 + 4, 11, 0.5);
      }
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    for (std::size_t c = 0; c < m.xs.size(); ++c) text(cr, m.xs[c], kLeft + (c + 0.5) * cw, kTop + h + 18, 11, 0.5);
    // A row's value too wide for the margin (zipped keys, "8.0, 144, 0.3") goes inside its
    // first cell, top left, rather than over the axis' name.
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, 11);
    for (std::size_t r = 0; r < m.ys.size(); ++r) {
      cairo_text_extents_t e;
      cairo_text_extents(cr, m.ys[r].c_str(), &e);
      const double mid = kTop + (m.ys.size() - 0.5 - r) * ch + 4;
      if (e.x_advance <= kLeft - 34) text(cr, m.ys[r], kLeft - 6, mid, 11, 1.0);
      else text(cr, m.ys[r], kLeft + 6, kTop + (m.ys.size() - 1 - r) * ch + 16, 11, 0.0);
    }
    text(cr, "success rate (runs)", kW - kRight - 60, kTop + h / 2, 11, 0.5, -M_PI / 2);
  });
}

}  // namespace carry::video
