#include "BitmapFont.hpp"

#include <spsph/io/ParticleRender.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace spsph::io {

using detail::glyph_height;

namespace {

// ---- colour map ---------------------------------------------------------------------------------

// matplotlib's viridis (CC0), entries 0, 17, 34, ..., 255 of its 256-entry table.
constexpr double viridis_table[16][3] = {
    {0.267004, 0.004874, 0.329415}, {0.282656, 0.100196, 0.422160}, {0.277134, 0.185228, 0.489898},
    {0.253935, 0.265254, 0.529983}, {0.221989, 0.339161, 0.548752}, {0.190631, 0.407061, 0.556089},
    {0.163625, 0.471133, 0.558148}, {0.139147, 0.533812, 0.555298}, {0.120565, 0.596422, 0.543611},
    {0.134692, 0.658636, 0.517649}, {0.208030, 0.718701, 0.472873}, {0.327796, 0.773980, 0.406640},
    {0.477504, 0.821444, 0.318195}, {0.647257, 0.858400, 0.209861}, {0.824940, 0.884720, 0.106217},
    {0.993248, 0.906157, 0.143936}};

std::uint8_t to_byte(double v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); }

// ---- drawing ------------------------------------------------------------------------------------

struct Rect {
  int x0, y0, x1, y1;  // [x0, x1) x [y0, y1)
};

/// Pixels whose centres lie within `r` of (cx, cy) (continuous pixel coordinates: pixel (i, j)
/// covers [i, i + 1) x [j, j + 1)), clipped to `clip`; at least the pixel under the centre.
void fill_disc(PngImage& image, double cx, double cy, double r, Rgb colour, const Rect& clip) {
  const double limit = static_cast<double>(PngImage::max_extent) + 1.0;
  if (!(std::abs(cx) < limit + r && std::abs(cy) < limit + r)) return;  // far off (or NaN): nothing to draw
  const int i0 = std::max(clip.x0, static_cast<int>(std::floor(cx - r)));
  const int i1 = std::min(clip.x1 - 1, static_cast<int>(std::ceil(cx + r)));
  const int j0 = std::max(clip.y0, static_cast<int>(std::floor(cy - r)));
  const int j1 = std::min(clip.y1 - 1, static_cast<int>(std::ceil(cy + r)));
  bool any = false;
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const double dx = i + 0.5 - cx, dy = j + 0.5 - cy;
      if (dx * dx + dy * dy <= r * r) {
        image.set_pixel(i, j, colour);
        any = true;
      }
    }
  if (!any) {
    const int i = static_cast<int>(std::floor(cx)), j = static_cast<int>(std::floor(cy));
    if (i >= clip.x0 && i < clip.x1 && j >= clip.y0 && j < clip.y1) image.set_pixel(i, j, colour);
  }
}

void draw_outline(PngImage& image, const Rect& r, Rgb colour) {  // one pixel just outside `r`
  image.fill_rect(r.x0 - 1, r.y0 - 1, r.x1 + 1, r.y0, colour);
  image.fill_rect(r.x0 - 1, r.y1, r.x1 + 1, r.y1 + 1, colour);
  image.fill_rect(r.x0 - 1, r.y0, r.x0, r.y1, colour);
  image.fill_rect(r.x1, r.y0, r.x1 + 1, r.y1, colour);
}

std::string format_value(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", v);
  return buffer;
}

std::string format_time(double t) {
  char buffer[48];
  if (t == 0 || std::abs(t) >= 0.1)
    std::snprintf(buffer, sizeof buffer, "t = %.2f s", t);
  else
    std::snprintf(buffer, sizeof buffer, "t = %.3g s", t);
  return buffer;
}

constexpr Rgb text_colour{20, 20, 20};
constexpr Rgb frame_colour{190, 190, 190};

// ---- render_particles' steps --------------------------------------------------------------------

void check_input(const RenderInput& input, const RenderOptions& options) {
  const std::size_t n = input.x.size();
  if (input.y.size() != n || input.value.size() != n)
    throw std::invalid_argument("render: x, y and value arrays differ in size (" + std::to_string(n) + ", " +
                                std::to_string(input.y.size()) + ", " + std::to_string(input.value.size()) + ")");
  if (input.grey_x.size() != input.grey_y.size())
    throw std::invalid_argument("render: the grey set's x and y arrays differ in size");
  if (n == 0 && input.grey_x.empty()) throw std::invalid_argument("render: no particles to draw");
  if (options.width < 200 || options.width > PngImage::max_extent)
    throw std::invalid_argument("render: image width " + std::to_string(options.width) + " outside 200.." +
                                std::to_string(PngImage::max_extent));
}

/// The option, else the coloured set's spacing, else the grey set's; 0 when none is known.
double choose_diameter(const RenderInput& input, const RenderOptions& options) {
  double diameter = 0;
  if (options.diameter) {
    diameter = *options.diameter;
    if (!(diameter > 0) || !std::isfinite(diameter))
      throw std::invalid_argument("render: particle diameter must be > 0 (got " + format_value(diameter) + ")");
  } else {
    diameter = median_nearest_distance(input.x, input.y);
    if (!(diameter > 0)) diameter = median_nearest_distance(input.grey_x, input.grey_y);
  }
  return diameter;
}

Viewport choose_viewport(const RenderInput& input, const RenderOptions& options, double diameter) {
  Viewport vp;
  if (options.viewport) {
    vp = *options.viewport;
    if (!(vp.xmax > vp.xmin) || !(vp.ymax > vp.ymin) || !std::isfinite(vp.xmax - vp.xmin) ||
        !std::isfinite(vp.ymax - vp.ymin))
      throw std::invalid_argument("render: empty viewport (need xmin < xmax and ymin < ymax)");
  } else {
    vp = automatic_viewport(input, diameter);
  }
  return vp;
}

struct ColourRange {
  double lo, hi;
};

ColourRange colour_range(const RenderInput& input, const RenderOptions& options) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double v : input.value)
    if (std::isfinite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  if (!(lo <= hi)) lo = hi = 0;  // no finite value
  if (options.range_min) lo = *options.range_min;
  if (options.range_max) hi = *options.range_max;
  if (options.range_min && options.range_max && !(lo < hi))
    throw std::invalid_argument("render: colour range minimum " + format_value(lo) + " is not below the maximum " +
                                format_value(hi));
  if (!std::isfinite(lo) || !std::isfinite(hi)) throw std::invalid_argument("render: colour range is not finite");
  return {lo, hi};
}

/// Pixel sizes and positions of the image's parts (see the layout in ParticleRender.hpp).
struct PixelLayout {
  int width, scale, margin, gap, text_h, plot_w, bar_w, bar_h, above, below, plot_h, height;
  double px_per_m;
};

PixelLayout plan_layout(const RenderOptions& options, const Viewport& vp) {
  const int width = options.width;
  const int s = std::max(1, width / 400);  // font scale
  const int margin = std::max(8, width / 40);
  const int gap = std::max(4, width / 100);
  const int text_h = glyph_height * s;
  const int plot_w = width - 2 * margin;
  const double px_per_m = plot_w / (vp.xmax - vp.xmin);
  const double plot_h_real = (vp.ymax - vp.ymin) * px_per_m;
  const int bar_w = std::min(plot_w, std::max(180, width / 2));
  const int bar_h = std::max(8, width / 60);
  const bool has_title = options.time.has_value();
  const int below = 2 * gap + text_h + s * 3 + bar_h + s * 3 + text_h + margin;
  const int above = margin + (has_title ? text_h + gap : 0);
  if (!(plot_h_real < PngImage::max_extent - above - below))
    throw std::invalid_argument("render: the viewport is too tall for its width (the image would exceed " +
                                std::to_string(PngImage::max_extent) +
                                " pixels); give a --viewport or a smaller width");
  const int plot_h = std::max(1, static_cast<int>(std::lround(plot_h_real)));
  const int height = above + plot_h + below;
  return {width, s, margin, gap, text_h, plot_w, bar_w, bar_h, above, below, plot_h, height, px_per_m};
}

/// The grey set, then the coloured set on top, as discs of `radius` pixels clipped to the plot.
void draw_discs(PngImage& image, const RenderInput& input, const RenderLayout& mapping, const Rect& plot, double radius,
                ColourRange range) {
  for (std::size_t i = 0; i < input.grey_x.size(); ++i)
    fill_disc(image, mapping.column(input.grey_x[i]), mapping.row(input.grey_y[i]), radius, render_grey, plot);
  const double span = range.hi - range.lo;
  for (std::size_t i = 0; i < input.x.size(); ++i) {
    const double v = input.value[i];
    Rgb c = render_invalid;
    if (std::isfinite(v)) c = viridis(span > 0 ? (v - range.lo) / span : 0.5);
    fill_disc(image, mapping.column(input.x[i]), mapping.row(input.y[i]), radius, c, plot);
  }
}

/// Below the plot: the field name, the colour bar, its min / max labels. Returns the bar.
Rect draw_colour_bar(PngImage& image, const PixelLayout& l, const Rect& plot, const std::string& field_label,
                     ColourRange range) {
  const int s = l.scale;
  int y = plot.y1 + 2 * l.gap;
  const int bar_x0 = (l.width - l.bar_w) / 2;
  if (!field_label.empty())
    draw_text(image, (l.width - text_width(field_label, s)) / 2, y, field_label, s, text_colour);
  y += l.text_h + 3 * s;
  const Rect bar{bar_x0, y, bar_x0 + l.bar_w, y + l.bar_h};
  for (int u = 0; u < l.bar_w; ++u)
    image.fill_rect(bar.x0 + u, bar.y0, bar.x0 + u + 1, bar.y1, viridis(l.bar_w > 1 ? u / double(l.bar_w - 1) : 0.5));
  draw_outline(image, bar, text_colour);
  y = bar.y1 + 3 * s;
  const std::string min_label = format_value(range.lo), max_label = format_value(range.hi);
  draw_text(image, bar.x0, y, min_label, s, text_colour);
  draw_text(image, bar.x1 - text_width(max_label, s), y, max_label, s, text_colour);
  return bar;
}

}  // namespace

// ---- public -------------------------------------------------------------------------------------

Rgb viridis(double t) {
  if (!(t >= 0)) t = 0;  // NaN too
  if (t > 1) t = 1;
  const double s = t * 15.0;
  const int k = std::min(static_cast<int>(s), 14);
  const double f = s - k;
  const double* a = viridis_table[k];
  const double* b = viridis_table[k + 1];
  return {to_byte(a[0] + (b[0] - a[0]) * f), to_byte(a[1] + (b[1] - a[1]) * f), to_byte(a[2] + (b[2] - a[2]) * f)};
}

Viewport automatic_viewport(const RenderInput& input, double diameter) {
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  auto include = [&](const std::vector<double>& xs, const std::vector<double>& ys) {
    for (std::size_t i = 0; i < xs.size() && i < ys.size(); ++i) {
      if (!std::isfinite(xs[i]) || !std::isfinite(ys[i])) continue;
      xmin = std::min(xmin, xs[i]);
      xmax = std::max(xmax, xs[i]);
      ymin = std::min(ymin, ys[i]);
      ymax = std::max(ymax, ys[i]);
    }
  };
  include(input.x, input.y);
  include(input.grey_x, input.grey_y);
  if (!(xmin <= xmax)) return Viewport{};  // no finite point
  const double half = 0.5 * diameter;
  xmin -= half;
  xmax += half;
  ymin -= half;
  ymax += half;
  double extent = std::max(xmax - xmin, ymax - ymin);
  if (!(extent > 0)) extent = 10 * (diameter > 0 ? diameter : 1.0);
  const double pad = 0.04 * extent;
  Viewport v{xmin - pad, xmax + pad, ymin - pad, ymax + pad};
  // A degenerate direction (a 1D bar drawn at y = 0) still gets some height.
  if (!(v.xmax - v.xmin > 0.02 * extent)) {
    const double c = 0.5 * (v.xmin + v.xmax);
    v.xmin = c - 0.05 * extent;
    v.xmax = c + 0.05 * extent;
  }
  if (!(v.ymax - v.ymin > 0.02 * extent)) {
    const double c = 0.5 * (v.ymin + v.ymax);
    v.ymin = c - 0.05 * extent;
    v.ymax = c + 0.05 * extent;
  }
  return v;
}

PngImage render_particles(const RenderInput& input, const RenderOptions& options, RenderLayout* layout) {
  check_input(input, options);
  double diameter = choose_diameter(input, options);
  const Viewport vp = choose_viewport(input, options, diameter);
  if (!(diameter > 0)) diameter = 0.01 * (vp.xmax - vp.xmin);  // a single point: a visible dot
  const ColourRange range = colour_range(input, options);
  const PixelLayout l = plan_layout(options, vp);
  const double px_per_m = l.px_per_m;
  const int margin = l.margin, above = l.above;

  PngImage image(l.width, l.height, Rgb{255, 255, 255});
  const Rect plot{margin, above, margin + l.plot_w, above + l.plot_h};
  const double radius = 0.5 * diameter * px_per_m;
  RenderLayout mapping;
  mapping.plot_x0 = plot.x0;
  mapping.plot_y0 = plot.y0;
  mapping.viewport = vp;
  mapping.pixels_per_metre = px_per_m;
  draw_discs(image, input, mapping, plot, radius, range);
  draw_outline(image, plot, frame_colour);

  if (options.time.has_value()) draw_text(image, margin, margin, format_time(*options.time), l.scale, text_colour);
  const Rect bar = draw_colour_bar(image, l, plot, options.field_label, range);

  if (layout != nullptr) {
    *layout = RenderLayout{plot.x0, plot.y0, plot.x1,  plot.y1,  bar.x0,   bar.y0,  bar.x1,
                           bar.y1,  vp,      px_per_m, diameter, range.lo, range.hi};
  }
  return image;
}

}  // namespace spsph::io
