// PNG copies of the report's SVG plots, for papers and slides.
//
// Rendering is done in-process by librsvg + cairo (Debian librsvg2-dev, libcairo2-dev) when
// they were found at configure time; otherwise png_available() is false and svg_to_png throws
// a message saying so, and `pelorus eval` says once that it writes SVG only.
#pragma once

#include <string>
#include <vector>

namespace pelorus::eval {

/// True when this build can render PNG (librsvg found at configure time).
bool png_available();

/// Renders the SVG document `svg` to `png_path` at `scale` x its intrinsic size (width/height
/// or viewBox, in CSS pixels) on a white background. Throws std::runtime_error naming the file
/// when the SVG does not parse, has no size, or the file cannot be written.
void svg_to_png(const std::string& svg, const std::string& png_path, double scale = 2.0);

/// `pelorus eval-png SVG PNG [SVG PNG]...`: renders each SVG file to the PNG after it (2x).
/// `pelorus eval` runs it as a child process per run, so that librsvg, pango and fontconfig
/// (whose process-lifetime caches LeakSanitizer reports as leaks, and which are not ours to
/// free) stay out of the suite process. Returns 0, 1 on usage errors, 2 if a file failed
/// (message on stderr naming it).
int eval_png_main(const std::vector<std::string>& args);

}  // namespace pelorus::eval
