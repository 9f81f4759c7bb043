#include "video/plot.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "video/palette.h"

namespace carry::video {

double nice_step(double range, int count) {
  if (!(range > 0.0) || count < 1) return 1.0;
  const double raw = range / count;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / p;
  return (f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0) * p;
}

std::string tick_label(double value, double step) {
  if (std::abs(value) < 1e-9 * step) return "0";
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  char buf[32];
  if (step >= 1e-3 && std::abs(value) < 1e5)
    std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  else
    std::snprintf(buf, sizeof buf, "%.1e", value);
  return buf;
}

void draw_plot(cv::Mat& img, const cv::Rect& area, const PlotSpec& spec,
               const std::vector<Series>& series) {
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  const double fs = spec.font_scale;
  int base = 0;
  const int text_h = cv::getTextSize("0", font, fs, 1, &base).height;
  // Title, then the legend entries in their colours, wrapped onto more rows when the
  // cell is too narrow for one (a legend is never cut at the frame's edge).
  struct Entry { const Series* s; int x, row; };
  std::vector<Entry> entries;
  const int right = area.x + area.width - 4;
  int x = area.x + 4 + cv::getTextSize(spec.title, font, fs, 1, &base).width + 12, row = 0;
  for (const auto& s : series) {
    if (s.label.empty()) continue;
    const int w = 26 + cv::getTextSize(s.label, font, fs, 1, &base).width;
    if (x + w - 8 > right && x > area.x + 4) {  // nothing yet on a new row: it goes there whole
      ++row;
      x = area.x + 4;
    }
    entries.push_back({&s, x, row});
    x += w;
  }
  const int row_h = text_h + 6;
  const int title_h = text_h + 10 + row * row_h;
  const int left = cv::getTextSize("-0.0000", font, fs, 1, &base).width + 8;
  const int bottom = spec.x_label.empty() ? text_h + 8 : 2 * text_h + 14;
  const cv::Rect box(area.x + left, area.y + title_h, std::max(10, area.width - left - 16),
                     std::max(10, area.height - title_h - bottom));

  cv::putText(img, spec.title, {area.x + 4, area.y + text_h + 2}, font, fs, palette::kText, 1, cv::LINE_AA);
  for (const auto& e : entries) {
    const int y = area.y + e.row * row_h;
    cv::line(img, {e.x, y + text_h / 2 + 2}, {e.x + 14, y + text_h / 2 + 2}, e.s->color, 2, cv::LINE_AA);
    cv::putText(img, e.s->label, {e.x + 18, y + text_h + 2}, font, fs, e.s->color, 1, cv::LINE_AA);
  }

  // y range from the data.
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& s : series)
    for (double v : s.y)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!(lo <= hi)) lo = -1.0, hi = 1.0;
  lo = std::min(lo, 0.0);
  hi = std::max(hi, 0.0);
  if (spec.symmetric_y) hi = std::max(std::abs(lo), std::abs(hi)), lo = -hi;
  if (hi - lo < spec.min_span) {
    const double mid = 0.5 * (lo + hi);
    lo = std::min(lo, mid - 0.5 * spec.min_span), hi = std::max(hi, mid + 0.5 * spec.min_span);
  }
  if (hi - lo < 1e-12) lo -= 1e-3, hi += 1e-3;
  const double pad = 0.06 * (hi - lo);
  lo -= pad;
  hi += pad;
  const double x0 = spec.x_min, x1 = spec.x_max > spec.x_min ? spec.x_max : spec.x_min + 1.0;
  auto px = [&](double v) { return box.x + (v - x0) / (x1 - x0) * box.width; };
  auto py = [&](double v) { return box.y + box.height - (v - lo) / (hi - lo) * box.height; };

  cv::rectangle(img, box, cv::Scalar(255, 255, 255), cv::FILLED);
  // Ticks and grid.
  const double ys = nice_step(hi - lo, std::max(2, box.height / (3 * text_h + 6)));
  for (double v = std::ceil(lo / ys) * ys; v <= hi; v += ys) {
    const int y = static_cast<int>(std::lround(py(v)));
    cv::line(img, {box.x, y}, {box.x + box.width, y}, palette::kGrid, 1);
    if (y < box.y + text_h / 2) continue;  // its label would run into the title
    const std::string l = tick_label(v, ys);
    const int w = cv::getTextSize(l, font, fs, 1, &base).width;
    cv::putText(img, l, {box.x - w - 4, y + text_h / 2}, font, fs, palette::kText, 1, cv::LINE_AA);
  }
  const double xs = nice_step(x1 - x0, std::max(2, box.width / 70));
  for (double v = std::ceil(x0 / xs) * xs; v <= x1 + 1e-9 * xs; v += xs) {
    const int xx = static_cast<int>(std::lround(px(v)));
    cv::line(img, {xx, box.y}, {xx, box.y + box.height}, palette::kGrid, 1);
    const std::string l = tick_label(v, xs);
    const int w = cv::getTextSize(l, font, fs, 1, &base).width;
    cv::putText(img, l, {xx - w / 2, box.y + box.height + text_h + 5}, font, fs, palette::kText, 1,
                cv::LINE_AA);
  }
  if (lo < 0.0 && hi > 0.0)
    cv::line(img, {box.x, int(std::lround(py(0.0)))}, {box.x + box.width, int(std::lround(py(0.0)))},
             cv::Scalar(170, 170, 170), 1);
  if (!spec.x_label.empty()) {
    const int w = cv::getTextSize(spec.x_label, font, fs, 1, &base).width;
    cv::putText(img, spec.x_label, {box.x + box.width / 2 - w / 2, area.y + area.height - 4}, font, fs,
                palette::kText, 1, cv::LINE_AA);
  }

  // Series, thinned to about two points per pixel column.
  std::vector<cv::Point> pts;
  for (const auto& s : series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    const std::size_t stride = std::max<std::size_t>(1, n / std::max(1, 2 * box.width));
    pts.clear();
    for (std::size_t i = 0; i < n; i += stride)
      if (std::isfinite(s.y[i])) pts.emplace_back(int(std::lround(px(s.x[i]))), int(std::lround(py(s.y[i]))));
    if (n > 0 && (n - 1) % stride != 0 && std::isfinite(s.y[n - 1]))
      pts.emplace_back(int(std::lround(px(s.x[n - 1]))), int(std::lround(py(s.y[n - 1]))));
    if (pts.size() >= 2) cv::polylines(img, pts, false, s.color, s.thickness, cv::LINE_AA);
  }
  cv::rectangle(img, box, cv::Scalar(160, 160, 160), 1);
}

}  // namespace carry::video
