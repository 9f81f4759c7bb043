#include "video/cairo_page.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>

#include <stdexcept>

namespace carry::video::page {

void text(cairo_t* cr, const std::string& s, double x, double y, double size, double align_x, double angle) {
  cairo_save(cr);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_translate(cr, x, y);
  cairo_rotate(cr, angle);
  cairo_move_to(cr, -align_x * e.x_advance, 0);
  cairo_show_text(cr, s.c_str());
  cairo_restore(cr);
}

double text_width(cairo_t* cr, const std::string& s, double size) {
  cairo_save(cr);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_restore(cr);
  return e.x_advance;
}

std::vector<std::string> draw(const std::string& stem, double w, double h, const std::function<void(cairo_t*)>& paint,
                              int formats) {
  std::vector<std::string> written;
  for (const Format f : {Png, Svg, Pdf}) {
    if (!(formats & f)) continue;
    const std::string path = stem + (f == Png ? ".png" : f == Svg ? ".svg" : ".pdf");
    cairo_surface_t* s = f == Png ? cairo_image_surface_create(CAIRO_FORMAT_ARGB32, int(2 * w), int(2 * h))
                         : f == Svg ? cairo_svg_surface_create(path.c_str(), w, h)
                                    : cairo_pdf_surface_create(path.c_str(), w, h);
    cairo_t* cr = cairo_create(s);
    if (f == Png) cairo_scale(cr, 2.0, 2.0);  // a sharp PNG at twice the size
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    paint(cr);
    cairo_destroy(cr);
    bool ok = false;
    if (f == Png) {
      ok = cairo_surface_write_to_png(s, path.c_str()) == CAIRO_STATUS_SUCCESS;
    } else {
      cairo_surface_finish(s);  // writes the file
      ok = cairo_surface_status(s) == CAIRO_STATUS_SUCCESS;
    }
    cairo_surface_destroy(s);
    if (!ok) throw std::runtime_error(path + ": cannot write the figure");
    written.push_back(path);
  }
  return written;
}

}  // namespace carry::video::page
