#pragma once
// Pictures of 2D particle frames, drawn with cairo: each particle an antialiased disc coloured by
// a scalar (viridis) on a white background, an optional second point set (walls, dummy nodes) in
// grey underneath, axes in metres, and below the plot a horizontal colour bar with the field name
// and tick labels; the frame time above the plot. Text is set in the system's sans-serif font
// (fontconfig; DejaVu Sans on Debian).
//
// Layout, top to bottom: margin, title ("t = 2.50 s"), plot (the viewport, x to the right, y up,
// equal scales, grey frame with ticks and labels; "y [m]" to its left), "x [m]", field name, colour
// bar (column u of the bar has the colour of t = u / (width - 1)), its tick labels, margin.
// Particles are clipped to the plot. Non-finite values are drawn magenta and ignored by the
// automatic range.

#include <spsph/io/PngImage.hpp>

#include <optional>
#include <string>
#include <vector>

namespace spsph::io {

struct Viewport {
  double xmin = 0, xmax = 1, ymin = 0, ymax = 1;
};

struct RenderInput {
  std::vector<double> x, y, value;     // the coloured set (same sizes)
  std::vector<double> grey_x, grey_y;  // optional set drawn in grey (may be empty)
  /// Non-empty: `value` holds category numbers 0, 1, ... (e.g. the phase of each node), drawn in
  /// the fixed colours of `category_colour` and named in a legend in place of the colour bar.
  std::vector<std::string> category_names;
};

struct RenderOptions {
  int width = 1200;                            // image width in pixels (height follows the viewport)
  std::optional<double> diameter;              // disc diameter [m]; default: median_nearest_distance
  std::optional<double> range_min, range_max;  // colour range; default: min / max of the finite values
  std::optional<Viewport> viewport;            // default: bounding box of both sets + margin
  std::string field_label;                     // drawn above the colour bar
  std::optional<double> time;                  // drawn as "t = 2.50 s"
};

/// Where `render_particles` put things, and what it chose for the defaults.
struct RenderLayout {
  int plot_x0 = 0, plot_y0 = 0, plot_x1 = 0, plot_y1 = 0;  // plot rectangle in pixels, [x0, x1) x [y0, y1)
  int bar_x0 = 0, bar_y0 = 0, bar_x1 = 0, bar_y1 = 0;      // colour bar, likewise
  Viewport viewport;
  double pixels_per_metre = 1;
  double diameter = 0;                  // [m]
  double range_min = 0, range_max = 0;  // colour range used
  /// The colour bar's ticks: `x` is the centre of the bar column whose colour the value has.
  struct BarTick {
    double value = 0, x = 0;
    std::string label;
  };
  std::vector<BarTick> bar_ticks;
  /// The continuous pixel coordinates of the point (x, y): pixel (i, j) covers [i, i + 1) x [j, j + 1).
  double column(double x) const { return plot_x0 + (x - viewport.xmin) * pixels_per_metre; }
  double row(double y) const { return plot_y0 + (viewport.ymax - y) * pixels_per_metre; }
};

/// Colour of the grey set, and of non-finite values.
constexpr Rgb render_grey{175, 175, 175};
/// Colours of the categories 0, 1, ...: soil brown, water blue, then green, red, purple (cycled).
Rgb category_colour(std::size_t k);
constexpr Rgb render_invalid{255, 0, 255};

/// The viridis colour map (matplotlib), 16 tabulated points, linear in between; t clamped to [0, 1].
Rgb viridis(double t);

/// Median over the points of the distance to the nearest other point (a lattice's spacing); 0 for
/// fewer than two points or when every point coincides with another.
double median_nearest_distance(const std::vector<double>& x, const std::vector<double>& y);

/// The viewport `render_particles` uses by default: the bounding box of both sets grown by half a
/// diameter, plus 4 % of the larger extent on every side (a degenerate extent gets 10 diameters).
Viewport automatic_viewport(const RenderInput& input, double diameter);

/// Throws std::invalid_argument for inconsistent input (array sizes, no particles, width outside
/// 200..PngImage::max_extent, diameter <= 0, range_min > range_max (or equal when both are given),
/// an empty viewport). `layout`, when given, receives the layout and the defaults chosen.
PngImage render_particles(const RenderInput& input, const RenderOptions& options, RenderLayout* layout = nullptr);

}  // namespace spsph::io
