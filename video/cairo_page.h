#pragma once
// What the figures (figures.cpp) and the sweep plots (sweep_plots.cpp) share: one page drawn
// once per format with cairo (PNG at twice the size, SVG, PDF), colours, and UTF-8 text in
// DejaVu Sans so that sigma, theta and a-hat are real symbols.

#include <cairo.h>

#include <functional>
#include <string>
#include <vector>

namespace carry::video::page {

struct Rgb {
  double r, g, b;
};
constexpr Rgb kBlue{0.08, 0.35, 0.71}, kRed{0.78, 0.16, 0.16}, kBlack{0.1, 0.1, 0.1}, kGrey{0.85, 0.85, 0.85};

inline void colour(cairo_t* cr, const Rgb& c) { cairo_set_source_rgb(cr, c.r, c.g, c.b); }

/// `s` at (x, y) [pt], its left (align_x 0), centre (0.5) or right (1) there, turned by `angle` [rad].
void text(cairo_t* cr, const std::string& s, double x, double y, double size, double align_x = 0.0, double angle = 0.0);
/// The advance of `s` at `size` [pt].
double text_width(cairo_t* cr, const std::string& s, double size);

enum Format { Png = 1, Svg = 2, Pdf = 4 };

/// Draws one page of w x h pt with `draw` on white into STEM.png (2 px per pt), STEM.svg and
/// STEM.pdf, those of `formats`; returns the paths written. Throws std::runtime_error when a
/// file cannot be written.
std::vector<std::string> draw(const std::string& stem, double w, double h, const std::function<void(cairo_t*)>& draw,
                              int formats = Png | Svg | Pdf);

}  // namespace carry::video::page
