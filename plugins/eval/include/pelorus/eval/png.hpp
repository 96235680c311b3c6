// PNG copies of the report's SVG plots, for papers and slides.
//
// Rendering is done in-process by librsvg + cairo (Debian librsvg2-dev, libcairo2-dev) when
// they were found at configure time; otherwise png_available() is false and svg_to_png throws
// a message saying so, and `pelorus eval` says once that it writes SVG only.
#pragma once

#include <string>

namespace pelorus::eval {

/// True when this build can render PNG (librsvg found at configure time).
bool png_available();

/// Renders the SVG document `svg` to `png_path` at `scale` x its intrinsic size (width/height
/// or viewBox, in CSS pixels) on a white background. Throws std::runtime_error naming the file
/// when the SVG does not parse, has no size, or the file cannot be written.
void svg_to_png(const std::string& svg, const std::string& png_path, double scale = 2.0);

}  // namespace pelorus::eval
