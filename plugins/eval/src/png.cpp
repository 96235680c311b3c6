#include "pelorus/eval/png.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#ifdef PELORUS_EVAL_HAVE_PNG
#include <cairo.h>
#include <librsvg/rsvg.h>
#endif

namespace pelorus::eval {

#ifdef PELORUS_EVAL_HAVE_PNG

bool png_available() {
  return true;
}

namespace {
// RAII for the C objects: any early throw must not leak a GObject or a surface.
struct Handle {
  RsvgHandle* h = nullptr;
  ~Handle() {
    if (h) g_object_unref(h);
  }
};
struct Surface {
  cairo_surface_t* s = nullptr;
  cairo_t* cr = nullptr;
  ~Surface() {
    if (cr) cairo_destroy(cr);
    if (s) cairo_surface_destroy(s);
  }
};
}  // namespace

void svg_to_png(const std::string& svg, const std::string& png_path, double scale) {
  if (!(scale > 0) || !std::isfinite(scale))
    throw std::runtime_error(png_path + ": PNG scale must be > 0");
  GError* err = nullptr;
  Handle h;
  h.h = rsvg_handle_new_from_data(reinterpret_cast<const guint8*>(svg.data()), svg.size(), &err);
  if (!h.h) {
    std::string msg = err ? err->message : "unknown error";
    if (err) g_error_free(err);
    throw std::runtime_error(png_path + ": the SVG does not parse: " + msg);
  }
  double w = 0, hgt = 0;
  if (!rsvg_handle_get_intrinsic_size_in_pixels(h.h, &w, &hgt) || !(w > 0) || !(hgt > 0))
    throw std::runtime_error(png_path + ": the SVG has no width/height in pixels");
  const int pw = int(std::ceil(w * scale)), ph = int(std::ceil(hgt * scale));
  if (pw > 20000 || ph > 20000)
    throw std::runtime_error(png_path + ": PNG would be too large (" + std::to_string(pw) + "x" +
                             std::to_string(ph) + ")");
  Surface s;
  s.s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, pw, ph);
  s.cr = cairo_create(s.s);
  // Opaque white: plots pasted into documents must not depend on the page colour.
  cairo_set_source_rgb(s.cr, 1, 1, 1);
  cairo_paint(s.cr);
  RsvgRectangle vp{0, 0, double(pw), double(ph)};
  if (!rsvg_handle_render_document(h.h, s.cr, &vp, &err)) {
    std::string msg = err ? err->message : "unknown error";
    if (err) g_error_free(err);
    throw std::runtime_error(png_path + ": rendering failed: " + msg);
  }
  cairo_surface_flush(s.s);
  const std::string tmp = png_path + ".tmp";
  if (cairo_surface_write_to_png(s.s, tmp.c_str()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cannot write " + tmp);
  std::filesystem::rename(tmp, png_path);
}

#else

bool png_available() {
  return false;
}

void svg_to_png(const std::string&, const std::string& png_path, double) {
  throw std::runtime_error(
      png_path +
      ": PNG export is not available: pelorus_eval was built without "
      "librsvg-2.0/cairo (install librsvg2-dev libcairo2-dev and reconfigure)");
}

#endif

int eval_png_main(const std::vector<std::string>& args) {
  if (args.empty() || args.size() % 2 != 0) {
    std::cerr << "usage: pelorus eval-png SVG PNG [SVG PNG]...\n";
    return 1;
  }
  int rc = 0;
  for (size_t i = 0; i + 1 < args.size(); i += 2) {
    try {
      std::ifstream f(args[i], std::ios::binary);
      if (!f) throw std::runtime_error("cannot read " + args[i]);
      std::stringstream ss;
      ss << f.rdbuf();
      svg_to_png(ss.str(), args[i + 1]);
    } catch (const std::exception& e) {
      std::cerr << "eval-png: " << e.what() << "\n";
      rc = 2;
    }
  }
  return rc;
}

}  // namespace pelorus::eval
