#include "figures/cairo_render.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>

#include <cmath>

#include "rampart/compare/core/output.hpp"

namespace rampart::compare {
namespace {

cairo_status_t append(void* closure, const unsigned char* data,
                      unsigned int length) {
  static_cast<std::string*>(closure)->append(
      reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

std::string render_cairo(const std::string& kind, double width, double height,
                         const std::function<void(cairo_t*)>& draw) {
  std::string out;
  cairo_surface_t* s = nullptr;
  if (kind == "svg")
    s = cairo_svg_surface_create_for_stream(append, &out, width, height);
  else if (kind == "pdf")
    s = cairo_pdf_surface_create_for_stream(append, &out, width, height);
  else
    s = cairo_image_surface_create(CAIRO_FORMAT_RGB24,
                                   static_cast<int>(std::ceil(width)),
                                   static_cast<int>(std::ceil(height)));
  cairo_t* cr = cairo_create(s);
  draw(cr);
  cairo_destroy(cr);
  cairo_status_t st = CAIRO_STATUS_SUCCESS;
  if (kind == "png")
    st = cairo_surface_write_to_png_stream(s, append, &out);
  else
    cairo_surface_finish(s);
  if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_status(s);
  cairo_surface_destroy(s);
  if (st != CAIRO_STATUS_SUCCESS)
    throw OutputError(std::string("cairo: ") + cairo_status_to_string(st));
  return out;
}

std::string write_cairo_figure(const std::filesystem::path& stem, double width,
                               double height,
                               const std::function<void(cairo_t*)>& draw) {
  const std::string base = stem.string();
  write_file_atomic(base + ".png", render_cairo("png", width, height, draw));
  write_file_atomic(base + ".pdf", render_cairo("pdf", width, height, draw));
  std::string svg = render_cairo("svg", width, height, draw);
  write_file_atomic(base + ".svg", svg);
  return svg;
}

}  // namespace rampart::compare
