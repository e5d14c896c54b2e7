#include "AxisTicks.hpp"

#include <spsph/io/ParticleRender.hpp>

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace spsph::io {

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

constexpr double pi = 3.14159265358979323846;

// ---- numbers as text ----------------------------------------------------------------------------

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

constexpr Rgb background{255, 255, 255};
constexpr Rgb text_colour{30, 30, 30};
constexpr Rgb axis_colour{110, 110, 110};  // plot frame and its ticks

// ---- cairo --------------------------------------------------------------------------------------

/// A drawing context on a surface, destroyed with the object.
class Context {
 public:
  explicit Context(cairo_surface_t* surface) : cr_(cairo_create(surface)) {}
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
  ~Context() { cairo_destroy(cr_); }
  cairo_t* get() const { return cr_; }

 private:
  cairo_t* cr_;
};

void set_colour(cairo_t* cr, Rgb c) { cairo_set_source_rgb(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0); }

void set_font(cairo_t* cr, double size) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

struct FontMetrics {
  double size = 0, ascent = 0, descent = 0;
  double line() const { return ascent + descent; }
};

FontMetrics font_metrics(cairo_t* cr, double size) {
  set_font(cr, size);
  cairo_font_extents_t e;
  cairo_font_extents(cr, &e);
  return {size, e.ascent, e.descent};
}

double text_advance(cairo_t* cr, const std::string& text) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  return e.x_advance;
}

/// `text` (in the current font) on the baseline `y`, with its left end, centre or right end
/// (`align` 0, 0.5, 1) at `x`.
void show_text(cairo_t* cr, const std::string& text, double x, double y, double align) {
  cairo_move_to(cr, x - align * text_advance(cr, text), y);
  cairo_show_text(cr, text.c_str());
}

/// The centre of the pixel holding `v`: one-pixel lines drawn there are crisp.
double pixel_centre(double v) { return std::floor(v) + 0.5; }

struct Rect {
  int x0, y0, x1, y1;  // [x0, x1) x [y0, y1)
};

/// A one-pixel line just outside `r`.
void outline(cairo_t* cr, const Rect& r, Rgb colour) {
  set_colour(cr, colour);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, r.x0 - 0.5, r.y0 - 0.5, r.x1 - r.x0 + 1, r.y1 - r.y0 + 1);
  cairo_stroke(cr);
}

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
  if (lo > hi || (options.range_min && options.range_max && !(lo < hi)))
    throw std::invalid_argument("render: colour range minimum " + format_value(lo) + " is not below the maximum " +
                                format_value(hi));
  if (!std::isfinite(lo) || !std::isfinite(hi)) throw std::invalid_argument("render: colour range is not finite");
  return {lo, hi};
}

/// Where everything goes, in pixels (see the layout in ParticleRender.hpp).
struct Frame {
  int width = 0, height = 0;
  FontMetrics label, title;
  double margin = 0, gap = 0, tick = 0;  // outer margin, spacing around text, tick length
  Rect plot{}, bar{};
  double px_per_m = 1;
  detail::AxisTicks x_ticks, y_ticks;
  double title_baseline = 0, x_labels_baseline = 0, x_title_baseline = 0, field_baseline = 0, bar_labels_baseline = 0;
  double y_labels_right = 0, y_title_baseline_x = 0;
};

Frame plan_frame(cairo_t* measure, const RenderOptions& options, const Viewport& vp) {
  Frame f;
  f.width = options.width;
  const double size = std::max(10.0, f.width / 75.0);  // label font size [px]
  f.label = font_metrics(measure, size);
  f.title = font_metrics(measure, 1.15 * size);
  f.margin = std::max(8.0, f.width / 60.0);
  f.gap = 0.4 * size;
  f.tick = std::max(3.0, 0.35 * size);
  const double tick_spacing = 5 * size;  // aimed-at distance between axis ticks
  const double view_w = vp.xmax - vp.xmin, view_h = vp.ymax - vp.ymin;
  const auto tick_count = [&](double pixels) { return std::max(2, static_cast<int>(pixels / tick_spacing) + 1); };

  // Across: "y [m]" (rotated), the y labels, their ticks, the plot, room for half an x label. The
  // y ticks depend on the plot's height and the plot's width on their labels: the ticks come from a
  // first guess at the label width (any ticks inside the viewport will do), the width from them.
  const double right = f.margin + 1.5 * size;
  const auto plot_width = [&](double left) { return std::max(20.0, std::floor(f.width - left - right)); };
  f.y_ticks = detail::nice_ticks(vp.ymin, vp.ymax,
                                 tick_count(view_h * plot_width(f.margin + f.label.line() + 4 * size) / view_w));
  set_font(measure, size);
  double widest = 0;
  for (const double v : f.y_ticks.values)
    widest = std::max(widest, text_advance(measure, detail::tick_label(v, f.y_ticks.step)));
  const double left = std::ceil(f.margin + f.label.line() + 1.5 * f.gap + widest + f.tick);
  const double plot_w = plot_width(left);
  f.px_per_m = plot_w / view_w;
  f.x_ticks = detail::nice_ticks(vp.xmin, vp.xmax, tick_count(plot_w));
  f.y_title_baseline_x = f.margin + f.label.ascent;
  f.y_labels_right = left - f.tick - 0.5 * f.gap;

  // Down: title, plot, x labels, "x [m]", field name, colour bar, its labels.
  double y = f.margin;
  if (options.time) {
    f.title_baseline = y + f.title.ascent;
    y += f.title.line() + f.gap;
  }
  const double plot_h = view_h * f.px_per_m;
  const double bar_h = std::max(10.0, std::round(0.9 * size));
  const double field_h = options.field_label.empty() ? 0 : f.label.line() + 0.5 * f.gap;
  const double below = 2 * (f.tick + f.gap + f.label.line()) + f.label.line() + 1.2 * size + field_h + bar_h + f.margin;
  if (!(std::round(y) + plot_h + below < PngImage::max_extent))
    throw std::invalid_argument("render: the viewport is too tall for its width (the image would exceed " +
                                std::to_string(PngImage::max_extent) +
                                " pixels); give a --viewport or a smaller width");
  const int plot_x0 = static_cast<int>(left), plot_y0 = static_cast<int>(std::round(y));
  f.plot = {plot_x0, plot_y0, plot_x0 + static_cast<int>(plot_w),
            plot_y0 + std::max(1, static_cast<int>(std::lround(plot_h)))};
  f.x_labels_baseline = f.plot.y1 + f.tick + 0.5 * f.gap + f.label.ascent;
  f.x_title_baseline = f.x_labels_baseline + f.label.descent + 0.5 * f.gap + f.label.ascent;
  y = f.x_title_baseline + f.label.descent + 1.2 * size;
  if (!options.field_label.empty()) {
    f.field_baseline = y + f.label.ascent;
    y += field_h;
  }
  const int bar_w = static_cast<int>(std::min(plot_w, std::max(180.0, f.width / 2.0)));
  const int bar_x0 = static_cast<int>(std::round(0.5 * (f.plot.x0 + f.plot.x1 - bar_w)));
  const int bar_y0 = static_cast<int>(std::ceil(y));
  f.bar = {bar_x0, bar_y0, bar_x0 + bar_w, bar_y0 + static_cast<int>(bar_h)};
  f.bar_labels_baseline = f.bar.y1 + f.tick + 0.5 * f.gap + f.label.ascent;
  f.height = static_cast<int>(std::ceil(f.bar_labels_baseline + f.label.descent + f.margin));
  return f;
}

/// The grey set, then the coloured set on top, as antialiased discs of `radius` pixels clipped to
/// the plot.
void draw_discs(cairo_t* cr, const RenderInput& input, const RenderLayout& mapping, const Rect& plot, double radius,
                ColourRange range) {
  cairo_save(cr);
  cairo_rectangle(cr, plot.x0, plot.y0, plot.x1 - plot.x0, plot.y1 - plot.y0);
  cairo_clip(cr);
  const auto add_disc = [&](double x, double y) {
    const double cx = mapping.column(x), cy = mapping.row(y);
    // Off the plot (or NaN): nothing to draw, and nothing sent beyond cairo's coordinate range.
    if (!(cx > plot.x0 - radius && cx < plot.x1 + radius && cy > plot.y0 - radius && cy < plot.y1 + radius))
      return false;
    cairo_new_sub_path(cr);
    cairo_arc(cr, cx, cy, radius, 0, 2 * pi);
    return true;
  };
  for (std::size_t i = 0; i < input.grey_x.size(); ++i) add_disc(input.grey_x[i], input.grey_y[i]);
  set_colour(cr, render_grey);
  cairo_fill(cr);  // one path: overlapping grey discs merge
  const double span = range.hi - range.lo;
  if (!input.category_names.empty()) {
    // The last category first, so the first lies on top (the soil over the water it is soaked in).
    for (std::size_t k = input.category_names.size(); k-- > 0;) {
      for (std::size_t i = 0; i < input.x.size(); ++i)
        if (input.value[i] == static_cast<double>(k)) add_disc(input.x[i], input.y[i]);
      set_colour(cr, category_colour(k));
      cairo_fill(cr);
    }
  } else {
    for (std::size_t i = 0; i < input.x.size(); ++i) {
      if (!add_disc(input.x[i], input.y[i])) continue;
      const double v = input.value[i];
      set_colour(cr, std::isfinite(v) ? viridis(span > 0 ? (v - range.lo) / span : 0.5) : render_invalid);
      cairo_fill(cr);
    }
  }
  cairo_restore(cr);
}

/// In the colour bar's place: a swatch and the name of each category, side by side.
void draw_legend(cairo_t* cr, const Frame& f, const std::vector<std::string>& names) {
  const Rect& bar = f.bar;
  const double slot = static_cast<double>(bar.x1 - bar.x0) / static_cast<double>(names.size());
  const double side = bar.y1 - bar.y0;
  set_font(cr, f.label.size);
  for (std::size_t k = 0; k < names.size(); ++k) {
    const double x0 = bar.x0 + k * slot;
    cairo_rectangle(cr, std::round(x0), bar.y0, side, side);
    set_colour(cr, category_colour(k));
    cairo_fill(cr);
    outline(cr, {static_cast<int>(std::round(x0)), bar.y0, static_cast<int>(std::round(x0 + side)), bar.y1},
            text_colour);
    set_colour(cr, text_colour);
    show_text(cr, names[k], x0 + side + 0.5 * f.gap, bar.y1 - 0.25 * side, 0);
  }
}

/// The plot's frame, ticks pointing out, tick labels and the axis titles.
void draw_axes(cairo_t* cr, const Frame& f, const RenderLayout& mapping) {
  outline(cr, f.plot, axis_colour);
  for (const double v : f.x_ticks.values) {
    const double x = pixel_centre(mapping.column(v));
    cairo_move_to(cr, x, f.plot.y1 + 1);
    cairo_line_to(cr, x, f.plot.y1 + 1 + f.tick);
  }
  for (const double v : f.y_ticks.values) {
    const double y = pixel_centre(mapping.row(v));
    cairo_move_to(cr, f.plot.x0 - 1, y);
    cairo_line_to(cr, f.plot.x0 - 1 - f.tick, y);
  }
  cairo_stroke(cr);

  set_colour(cr, text_colour);
  set_font(cr, f.label.size);
  for (const double v : f.x_ticks.values)
    show_text(cr, detail::tick_label(v, f.x_ticks.step), pixel_centre(mapping.column(v)), f.x_labels_baseline, 0.5);
  const double digit_middle = 0.5 * (f.label.ascent - f.label.descent);  // baseline offset centring a label
  for (const double v : f.y_ticks.values)
    show_text(cr, detail::tick_label(v, f.y_ticks.step), f.y_labels_right, pixel_centre(mapping.row(v)) + digit_middle,
              1.0);
  show_text(cr, "x [m]", 0.5 * (f.plot.x0 + f.plot.x1), f.x_title_baseline, 0.5);
  cairo_save(cr);
  cairo_translate(cr, f.y_title_baseline_x, 0.5 * (f.plot.y0 + f.plot.y1));
  cairo_rotate(cr, -0.5 * pi);
  show_text(cr, "y [m]", 0, 0, 0.5);
  cairo_restore(cr);
}

/// Below the plot: the field name, the colour bar (column u has the colour of u / (width - 1)),
/// ticks and their labels. Returns the ticks.
std::vector<RenderLayout::BarTick> draw_colour_bar(cairo_t* cr, const Frame& f, const std::string& field_label,
                                                   ColourRange range) {
  const Rect& bar = f.bar;
  const int w = bar.x1 - bar.x0;
  for (int u = 0; u < w; ++u) {
    set_colour(cr, viridis(w > 1 ? u / double(w - 1) : 0.5));
    cairo_rectangle(cr, bar.x0 + u, bar.y0, 1, bar.y1 - bar.y0);
    cairo_fill(cr);
  }
  outline(cr, bar, text_colour);

  std::vector<RenderLayout::BarTick> ticks;
  const double span = range.hi - range.lo;
  const auto column_centre = [&](double t) { return bar.x0 + std::round(t * (w - 1)) + 0.5; };
  set_font(cr, f.label.size);
  if (span > 0) {
    // Fewer ticks while the labels would crowd (wider than 2/3 of the space between ticks).
    for (int count = std::max(2, static_cast<int>(w / (5 * f.label.size)) + 1); count >= 2; --count) {
      const auto nice = detail::nice_ticks(range.lo, range.hi, count);
      ticks.clear();
      double widest = 0;
      for (const double v : nice.values) {
        ticks.push_back({v, column_centre((v - range.lo) / span), detail::tick_label(v, nice.step)});
        widest = std::max(widest, text_advance(cr, ticks.back().label));
      }
      if (1.5 * widest <= nice.step / span * (w - 1)) break;
    }
  } else {
    ticks.push_back({range.lo, column_centre(0.5), format_value(range.lo)});  // every particle has the middle colour
  }
  cairo_set_line_width(cr, 1);
  for (const auto& tick : ticks) {
    cairo_move_to(cr, tick.x, bar.y1 + 1);
    cairo_line_to(cr, tick.x, bar.y1 + 1 + f.tick);
  }
  cairo_stroke(cr);

  for (const auto& tick : ticks) {
    const double half = 0.5 * text_advance(cr, tick.label);  // kept inside the image
    show_text(cr, tick.label, std::clamp(tick.x, f.margin + half, f.width - f.margin - half), f.bar_labels_baseline,
              0.5);
  }
  if (!field_label.empty()) show_text(cr, field_label, 0.5 * (bar.x0 + bar.x1), f.field_baseline, 0.5);
  return ticks;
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

Rgb category_colour(std::size_t k) {
  static constexpr Rgb colours[] = {{166, 118, 29}, {31, 120, 180}, {51, 160, 44}, {227, 26, 28}, {106, 61, 154}};
  return colours[k % (sizeof(colours) / sizeof(colours[0]))];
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
  Frame f;
  {
    const PngImage scratch(1, 1);  // the layout measures text, which needs a context
    const Context measure(scratch.surface());
    f = plan_frame(measure.get(), options, vp);
  }

  PngImage image(f.width, f.height, background);
  const Context context(image.surface());
  cairo_t* cr = context.get();
  RenderLayout mapping;
  mapping.plot_x0 = f.plot.x0;
  mapping.plot_y0 = f.plot.y0;
  mapping.plot_x1 = f.plot.x1;
  mapping.plot_y1 = f.plot.y1;
  mapping.bar_x0 = f.bar.x0;
  mapping.bar_y0 = f.bar.y0;
  mapping.bar_x1 = f.bar.x1;
  mapping.bar_y1 = f.bar.y1;
  mapping.viewport = vp;
  mapping.pixels_per_metre = f.px_per_m;
  mapping.diameter = diameter;
  mapping.range_min = range.lo;
  mapping.range_max = range.hi;
  // At least a visible dot; at most what cairo's fixed-point coordinates hold.
  const double radius = std::clamp(0.5 * diameter * f.px_per_m, 0.75, 4.0 * PngImage::max_extent);
  draw_discs(cr, input, mapping, f.plot, radius, range);
  draw_axes(cr, f, mapping);
  if (options.time.has_value()) {
    set_colour(cr, text_colour);
    set_font(cr, f.title.size);
    show_text(cr, format_time(*options.time), f.plot.x0, f.title_baseline, 0);
  }
  if (input.category_names.empty())
    mapping.bar_ticks = draw_colour_bar(cr, f, options.field_label, range);
  else
    draw_legend(cr, f, input.category_names);
  if (cairo_status(cr) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("render: cairo failed: ") + cairo_status_to_string(cairo_status(cr)));
  if (layout != nullptr) *layout = mapping;
  return image;
}

}  // namespace spsph::io
