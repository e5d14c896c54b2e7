// Particle pictures (io/ParticleRender.hpp) and their PNG files (io/PngImage.hpp). Every picture
// checked here is written to a file and read back with cairo's own PNG reader
// (cairo_image_surface_create_from_png); its pixels are checked against where the particles are
// and the colours their values map to, and the colour bar against the range it shows.

#include <spsph/io/AtomicFile.hpp>
#include <spsph/io/ParticleRender.hpp>
#include <spsph/io/PngImage.hpp>

#include <cairo.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using spsph::io::PngImage;
using spsph::io::Rgb;
using spsph::io::viridis;

namespace {

constexpr Rgb white{255, 255, 255};

// ---- reading PNG files back with cairo ----------------------------------------------------------

struct DecodedPng {
  int width = 0, height = 0;
  std::vector<Rgb> pixels;  // row-major
  Rgb at(int x, int y) const {
    if (x < 0 || y < 0 || x >= width || y >= height) throw std::out_of_range("pixel outside the PNG");
    return pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)];
  }
};

DecodedPng read_png(const fs::path& file) {
  cairo_surface_t* surface = cairo_image_surface_create_from_png(file.c_str());
  const cairo_status_t status = cairo_surface_status(surface);
  if (status != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(surface);
    throw std::runtime_error(file.string() + ": " + cairo_status_to_string(status));
  }
  const cairo_format_t format = cairo_image_surface_get_format(surface);
  DecodedPng png;
  png.width = cairo_image_surface_get_width(surface);
  png.height = cairo_image_surface_get_height(surface);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  for (int y = 0; y < png.height; ++y)
    for (int x = 0; x < png.width; ++x) {
      std::uint32_t word = 0;  // RGB24 / ARGB32: 0xAARRGGBB, native endian
      std::memcpy(&word, data + static_cast<std::ptrdiff_t>(y) * stride + 4 * x, sizeof word);
      if (format == CAIRO_FORMAT_ARGB32 && (word >> 24) != 0xFF) {
        cairo_surface_destroy(surface);
        throw std::runtime_error(file.string() + ": not opaque");
      }
      png.pixels.push_back({static_cast<std::uint8_t>(word >> 16), static_cast<std::uint8_t>(word >> 8),
                            static_cast<std::uint8_t>(word)});
    }
  cairo_surface_destroy(surface);
  if (format != CAIRO_FORMAT_RGB24 && format != CAIRO_FORMAT_ARGB32)
    throw std::runtime_error(file.string() + ": unexpected pixel format");
  return png;
}

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

int channel_distance(Rgb a, Rgb b) { return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)}); }

bool is_text(Rgb c) { return c.r < 110 && c.g < 110 && c.b < 110 && c.r == c.g && c.g == c.b; }  // dark grey

class RenderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::random_device random;
    dir_ =
        fs::temp_directory_path() / ("spsph_render_" + std::string(info->name()) + "_" + std::to_string(random()) +
                                     "_" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  /// Renders, writes the PNG, reads it back with cairo.
  DecodedPng render_and_read(const spsph::io::RenderInput& in, const spsph::io::RenderOptions& opt,
                             spsph::io::RenderLayout& layout) {
    const PngImage image = spsph::io::render_particles(in, opt, &layout);
    const fs::path file = dir_ / ("picture" + std::to_string(count_++) + ".png");
    spsph::io::write_png(file, image);
    EXPECT_FALSE(fs::exists(spsph::io::partial_path(file)));
    DecodedPng png = read_png(file);
    EXPECT_EQ(png.width, image.width());
    EXPECT_EQ(png.height, image.height());
    return png;
  }
  fs::path dir_;
  int count_ = 0;
};

/// Four particles with values 10, 15, 20 and NaN on a 10 m x 4 m viewport, two grey ones.
spsph::io::RenderInput four_particles() {
  spsph::io::RenderInput in;
  in.x = {1.0, 3.0, 5.0, 7.0};
  in.y = {1.0, 1.0, 2.0, 1.0};
  in.value = {10.0, 15.0, 20.0, std::nan("")};
  in.grey_x = {1.0, 9.0};
  in.grey_y = {3.0, 3.0};
  return in;
}

spsph::io::RenderOptions four_particle_options() {
  spsph::io::RenderOptions opt;
  opt.width = 400;
  opt.diameter = 1.0;
  opt.viewport = spsph::io::Viewport{0, 10, 0, 4};
  opt.field_label = "eps_p";
  opt.time = 2.5;
  return opt;
}

}  // namespace

// ---- PngImage -----------------------------------------------------------------------------------

TEST_F(RenderTest, PngFileDecodesToTheImagesPixels) {
  PngImage image(37, 23, Rgb{10, 20, 30});
  // Draw a rectangle through the image's own surface, as ParticleRender does.
  cairo_t* cr = cairo_create(image.surface());
  cairo_set_source_rgb(cr, 200 / 255.0, 100 / 255.0, 50 / 255.0);
  cairo_rectangle(cr, 5, 3, 10, 4);  // pixels x 5..14, y 3..6
  cairo_fill(cr);
  cairo_destroy(cr);
  EXPECT_EQ(image.pixel(5, 3), (Rgb{200, 100, 50}));
  EXPECT_EQ(image.pixel(14, 6), (Rgb{200, 100, 50}));
  EXPECT_EQ(image.pixel(15, 6), (Rgb{10, 20, 30}));
  EXPECT_EQ(image.pixel(36, 22), (Rgb{10, 20, 30}));

  const fs::path file = dir_ / "rect.png";
  spsph::io::write_png(file, image);
  EXPECT_FALSE(fs::exists(spsph::io::partial_path(file)));
  EXPECT_EQ(read_bytes(file), image.png());
  const DecodedPng png = read_png(file);
  ASSERT_EQ(png.width, 37);
  ASSERT_EQ(png.height, 23);
  for (int y = 0; y < 23; ++y)
    for (int x = 0; x < 37; ++x) {
      const bool inside = x >= 5 && x < 15 && y >= 3 && y < 7;
      ASSERT_EQ(png.at(x, y), inside ? (Rgb{200, 100, 50}) : (Rgb{10, 20, 30})) << x << ", " << y;
    }
}

TEST(PngImage, SizeIsChecked) {
  EXPECT_THROW(PngImage(0, 5), std::invalid_argument);
  EXPECT_THROW(PngImage(5, PngImage::max_extent + 1), std::invalid_argument);
  const PngImage image(3, 3);
  EXPECT_EQ(image.pixel(2, 2), white);
  EXPECT_THROW(image.pixel(3, 0), std::out_of_range);
  EXPECT_THROW(image.pixel(0, -1), std::out_of_range);
}

TEST_F(RenderTest, WriteFailureNamesThePathAndLeavesNothing) {
  const fs::path missing = dir_ / "no_such_dir" / "x.png";
  try {
    spsph::io::write_png(missing, PngImage(4, 4));
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(missing));
  EXPECT_FALSE(fs::exists(spsph::io::partial_path(missing)));
  // A directory where the file should go: the error names it, the directory stays.
  fs::create_directories(dir_ / "taken.png");
  EXPECT_THROW(spsph::io::write_png(dir_ / "taken.png", PngImage(2, 2)), std::runtime_error);
  EXPECT_TRUE(fs::is_directory(dir_ / "taken.png"));
  EXPECT_FALSE(fs::exists(spsph::io::partial_path(dir_ / "taken.png")));
}

// ---- colour map and spacing ---------------------------------------------------------------------

TEST(ParticleRender, ViridisEndpointsAndMiddle) {
  EXPECT_EQ(viridis(0.0), (Rgb{68, 1, 84}));
  EXPECT_EQ(viridis(1.0), (Rgb{253, 231, 37}));
  EXPECT_EQ(viridis(-3.0), (Rgb{68, 1, 84}));
  EXPECT_EQ(viridis(7.0), (Rgb{253, 231, 37}));
  EXPECT_EQ(viridis(std::nan("")), (Rgb{68, 1, 84}));
  // matplotlib's entry 128 of 256 is (33, 145, 140).
  EXPECT_LE(channel_distance(viridis(128.0 / 255.0), Rgb{33, 145, 140}), 2);
}

TEST(ParticleRender, MedianNearestDistanceOfALattice) {
  std::vector<double> x, y;
  for (int j = 0; j < 21; ++j)
    for (int i = 0; i < 31; ++i) {
      x.push_back(0.25 * i - 3);
      y.push_back(0.25 * j + 1);
    }
  EXPECT_NEAR(spsph::io::median_nearest_distance(x, y), 0.25, 1e-12);
  // A duplicate and a far outlier change nothing; a line of points works too.
  x.push_back(x[5]);
  y.push_back(y[5]);
  x.push_back(1e4);
  y.push_back(-1e4);
  EXPECT_NEAR(spsph::io::median_nearest_distance(x, y), 0.25, 1e-12);
  std::vector<double> line_x, line_y;
  for (int i = 0; i < 50; ++i) {
    line_x.push_back(0.1 * i);
    line_y.push_back(0);
  }
  EXPECT_NEAR(spsph::io::median_nearest_distance(line_x, line_y), 0.1, 1e-12);
  EXPECT_EQ(spsph::io::median_nearest_distance({1.0}, {2.0}), 0.0);
}

// ---- pictures -----------------------------------------------------------------------------------

TEST_F(RenderTest, DiscsAreWhereTheParticlesAre) {
  spsph::io::RenderLayout layout;
  const DecodedPng png = render_and_read(four_particles(), four_particle_options(), layout);
  EXPECT_EQ(png.width, 400);
  EXPECT_DOUBLE_EQ(layout.range_min, 10.0);
  EXPECT_DOUBLE_EQ(layout.range_max, 20.0);
  EXPECT_DOUBLE_EQ(layout.diameter, 1.0);
  EXPECT_EQ(layout.plot_x1 - layout.plot_x0, static_cast<int>(std::lround(10 * layout.pixels_per_metre)));
  EXPECT_NEAR(layout.plot_y1 - layout.plot_y0, 4 * layout.pixels_per_metre, 1.0);
  ASSERT_GT(0.5 * layout.pixels_per_metre, 8) << "discs too small for this test";

  // The pixel holding the point (x, y) [m].
  const auto at = [&](double x, double y) {
    return png.at(static_cast<int>(std::floor(layout.column(x))), static_cast<int>(std::floor(layout.row(y))));
  };
  // Disc centres: exactly the colour of the value (value - min) / (max - min), on white.
  EXPECT_EQ(at(1, 1), viridis(0.0));
  EXPECT_EQ(at(3, 1), viridis(0.5));
  EXPECT_EQ(at(5, 2), viridis(1.0));
  EXPECT_EQ(at(7, 1), spsph::io::render_invalid);
  EXPECT_EQ(at(1, 3), spsph::io::render_grey);
  EXPECT_EQ(at(9, 3), spsph::io::render_grey);
  // Inside the radius (0.5 m) coloured, outside white.
  EXPECT_EQ(at(1.4, 1), viridis(0.0));
  EXPECT_EQ(at(1, 0.6), viridis(0.0));
  EXPECT_EQ(at(1.6, 1), white);
  EXPECT_EQ(at(1.4, 1.4), white);  // 0.57 m from the centre
  EXPECT_EQ(at(5, 3.2), white);
  EXPECT_EQ(at(8.5, 0.3), white);
  // Antialiased rim: the pixel across the disc's edge is a blend of disc and background.
  const Rgb rim = png.at(static_cast<int>(std::floor(layout.column(5.0))),
                         static_cast<int>(std::floor(layout.row(2.0) - 0.5 * layout.pixels_per_metre)));
  const Rgb yellow = viridis(1.0);
  EXPECT_NE(rim, yellow);
  EXPECT_NE(rim, white);
  EXPECT_GE(rim.b, yellow.b);  // between yellow (37) and white (255) in the blue channel
}

TEST_F(RenderTest, ColourBarRunsFromTheMinimumToTheMaximum) {
  spsph::io::RenderLayout layout;
  const DecodedPng png = render_and_read(four_particles(), four_particle_options(), layout);
  ASSERT_GT(layout.bar_x1 - layout.bar_x0, 100);
  EXPECT_GT(layout.bar_y0, layout.plot_y1);
  EXPECT_LT(layout.bar_y1, png.height);
  const int row = (layout.bar_y0 + layout.bar_y1) / 2;
  // The ends of the bar have the colours of the particles with the smallest and largest values.
  const Rgb min_particle =
      png.at(static_cast<int>(std::floor(layout.column(1))), static_cast<int>(std::floor(layout.row(1))));
  const Rgb max_particle =
      png.at(static_cast<int>(std::floor(layout.column(5))), static_cast<int>(std::floor(layout.row(2))));
  EXPECT_EQ(png.at(layout.bar_x0, row), min_particle);
  EXPECT_EQ(png.at(layout.bar_x1 - 1, row), max_particle);
  EXPECT_EQ(png.at(layout.bar_x0, row), viridis(0.0));
  EXPECT_EQ(png.at(layout.bar_x1 - 1, row), viridis(1.0));
  // The middle particle (15) matches the bar half way.
  EXPECT_LE(channel_distance(
                png.at((layout.bar_x0 + layout.bar_x1 - 1) / 2, row),
                png.at(static_cast<int>(std::floor(layout.column(3))), static_cast<int>(std::floor(layout.row(1))))),
            2);
  // Outside the bar, just left and right of its frame: background.
  EXPECT_EQ(png.at(layout.bar_x0 - 3, row), white);
  EXPECT_EQ(png.at(layout.bar_x1 + 2, row), white);

  // Ticks: inside the range, labelled with their value, where the bar has their colour.
  ASSERT_GE(layout.bar_ticks.size(), 2u);
  for (const auto& tick : layout.bar_ticks) {
    EXPECT_GE(tick.value, 10.0);
    EXPECT_LE(tick.value, 20.0);
    EXPECT_NEAR(std::stod(tick.label), tick.value, 1e-9) << tick.label;
    const Rgb expected = viridis((tick.value - 10.0) / 10.0);
    EXPECT_LE(channel_distance(png.at(static_cast<int>(std::floor(tick.x)), row), expected), 2) << tick.label;
  }
  EXPECT_DOUBLE_EQ(layout.bar_ticks.front().value, 10.0);  // 10..20 has nice ends
  EXPECT_DOUBLE_EQ(layout.bar_ticks.back().value, 20.0);
}

TEST_F(RenderTest, ColourBarTicksAreNiceForAnyRange) {
  spsph::io::RenderInput in;
  in.x = {0.0, 1.0};
  in.y = {0.0, 0.0};
  struct Range {
    double lo, hi;
  };
  for (const Range r : {Range{0, 1}, Range{-58359.5, 7266.21}, Range{-3.35249, 0.824432}, Range{1e-6, 3.2e-6},
                        Range{2e5, 9.5e5}, Range{-1e-4, 1e-4}}) {
    in.value = {r.lo, r.hi};
    spsph::io::RenderOptions opt;
    opt.width = 900;
    spsph::io::RenderLayout layout;
    spsph::io::render_particles(in, opt, &layout);
    const auto& ticks = layout.bar_ticks;
    ASSERT_GE(ticks.size(), 3u) << r.lo << ".." << r.hi;
    EXPECT_LE(ticks.size(), 12u);
    const double step = ticks[1].value - ticks[0].value;
    const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    EXPECT_TRUE(std::abs(mantissa - 1) < 1e-6 || std::abs(mantissa - 2) < 1e-6 || std::abs(mantissa - 5) < 1e-6)
        << "step " << step;
    for (std::size_t k = 0; k < ticks.size(); ++k) {
      EXPECT_GE(ticks[k].value, r.lo);
      EXPECT_LE(ticks[k].value, r.hi);
      EXPECT_NEAR(ticks[k].value, ticks[0].value + static_cast<double>(k) * step, 1e-9 * step);
      EXPECT_NEAR(std::stod(ticks[k].label), ticks[k].value, 1e-6 * step) << ticks[k].label;
      // Where the tick sits on the bar: its value's share of the range.
      const double t = (ticks[k].value - r.lo) / (r.hi - r.lo);
      EXPECT_NEAR(ticks[k].x, layout.bar_x0 + 0.5 + t * (layout.bar_x1 - layout.bar_x0 - 1), 0.5);
      if (k > 0) {
        EXPECT_NE(ticks[k].label, ticks[k - 1].label);
      }
    }
    EXPECT_LT(ticks.front().value - r.lo, step);  // no room for another tick at either end
    EXPECT_LT(r.hi - ticks.back().value, step);
  }
}

TEST_F(RenderTest, TextIsDrawnAroundThePlotAndInsideTheImage) {
  spsph::io::RenderLayout layout;
  const DecodedPng png = render_and_read(four_particles(), four_particle_options(), layout);
  // Dark text pixels: the title above the plot, the x labels under it, the y labels left of it,
  // the colour-bar labels under the bar.
  int title = 0, x_labels = 0, y_labels = 0, bar_labels = 0;
  for (int y = 0; y < png.height; ++y)
    for (int x = 0; x < png.width; ++x) {
      if (!is_text(png.at(x, y))) continue;
      if (y < layout.plot_y0 - 2) ++title;
      if (y > layout.plot_y1 + 2 && y < layout.bar_y0 - 2) ++x_labels;
      if (x < layout.plot_x0 - 8 && y > layout.plot_y0 && y < layout.plot_y1) ++y_labels;
      if (y > layout.bar_y1 + 2) ++bar_labels;
    }
  EXPECT_GT(title, 40);
  EXPECT_GT(x_labels, 40);
  EXPECT_GT(y_labels, 20);
  EXPECT_GT(bar_labels, 20);
  // Nothing reaches the image's edges (no cut-off text).
  for (int x = 0; x < png.width; ++x)
    for (int y : {0, 1, 2, png.height - 3, png.height - 2, png.height - 1})
      ASSERT_EQ(png.at(x, y), white) << x << ", " << y;
  for (int y = 0; y < png.height; ++y)
    for (int x : {0, 1, 2, png.width - 3, png.width - 2, png.width - 1})
      ASSERT_EQ(png.at(x, y), white) << x << ", " << y;
}

TEST_F(RenderTest, DefaultsAndClipping) {
  spsph::io::RenderInput in;
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 8; ++i) {
      in.x.push_back(0.5 * i);
      in.y.push_back(0.5 * j);
      in.value.push_back(i + j);
    }
  spsph::io::RenderOptions opt;
  spsph::io::RenderLayout layout;
  const DecodedPng png = render_and_read(in, opt, layout);
  EXPECT_EQ(png.width, 1200);
  EXPECT_DOUBLE_EQ(layout.diameter, 0.5);  // the lattice spacing
  EXPECT_DOUBLE_EQ(layout.range_min, 0.0);
  EXPECT_DOUBLE_EQ(layout.range_max, 11.0);
  EXPECT_LT(layout.viewport.xmin, -0.25);
  EXPECT_GT(layout.viewport.xmax, 3.75);
  EXPECT_LT(layout.viewport.ymin, -0.25);
  EXPECT_GT(layout.viewport.ymax, 2.25);
  EXPECT_EQ(png.at(static_cast<int>(layout.column(0)), static_cast<int>(layout.row(0))), viridis(0.0));
  EXPECT_EQ(png.at(static_cast<int>(layout.column(3.5)), static_cast<int>(layout.row(2))), viridis(1.0));

  // A given range clamps; a small viewport clips the discs to the plot.
  opt.range_min = 2;
  opt.range_max = 4;
  opt.viewport = spsph::io::Viewport{0.9, 1.6, 0.9, 1.6};
  const DecodedPng zoomed = render_and_read(in, opt, layout);
  const int row = static_cast<int>(layout.row(1.0));
  EXPECT_EQ(zoomed.at(static_cast<int>(layout.column(1.0)), row), viridis(1.0));  // value 4
  EXPECT_EQ(zoomed.at(layout.plot_x1 - 2, row), viridis(1.0));  // the disc at x = 1.5 (value 5) reaches the edge
  EXPECT_EQ(zoomed.at(layout.plot_x1 + 3, row), white);         // ... and stops there

  opt.range_min = 4;
  EXPECT_THROW(spsph::io::render_particles(in, opt), std::invalid_argument);
  opt.range_max.reset();
  opt.range_min = 20;  // above every value: no range left
  EXPECT_THROW(spsph::io::render_particles(in, opt), std::invalid_argument);
  opt.range_min.reset();
  opt.diameter = -1;
  EXPECT_THROW(spsph::io::render_particles(in, opt), std::invalid_argument);
  opt.diameter.reset();
  opt.width = 50;
  EXPECT_THROW(spsph::io::render_particles(in, opt), std::invalid_argument);
  opt.width = 400;
  in.value.pop_back();
  EXPECT_THROW(spsph::io::render_particles(in, opt), std::invalid_argument);
}

TEST_F(RenderTest, ConstantFieldAndStrayParticles) {
  // Every value equal: every disc gets the middle colour, which the bar's one tick marks.
  spsph::io::RenderInput in;
  in.x = {0.0, 1.0, 2.0, std::nan(""), 1e300, -1e300};
  in.y = {0.0, 0.0, 0.0, 0.0, 0.0, std::numeric_limits<double>::infinity()};
  in.value.assign(in.x.size(), 7.0);
  spsph::io::RenderOptions opt;
  opt.width = 600;
  opt.viewport = spsph::io::Viewport{-1, 3, -1, 1};
  spsph::io::RenderLayout layout;
  const DecodedPng png = render_and_read(in, opt, layout);
  EXPECT_EQ(png.at(static_cast<int>(layout.column(1)), static_cast<int>(layout.row(0))), viridis(0.5));
  ASSERT_EQ(layout.bar_ticks.size(), 1u);
  EXPECT_EQ(layout.bar_ticks[0].label, "7");
  const int row = (layout.bar_y0 + layout.bar_y1) / 2;
  EXPECT_LE(channel_distance(png.at(static_cast<int>(layout.bar_ticks[0].x), row), viridis(0.5)), 2);
}

// Categories (spsph render --field phase): fixed colours, the first category drawn on top, a
// legend (swatches) in place of the colour bar.
TEST_F(RenderTest, CategoriesGetFixedColoursTheFirstOnTopAndALegend) {
  spsph::io::RenderInput in;
  in.x = {1.0, 3.0, 3.0, 5.0};
  in.y = {1.0, 1.0, 1.0, 2.0};
  in.value = {0, 1, 0, 1};  // at (3, 1) a soil node over a water node
  in.category_names = {"soil", "water"};
  spsph::io::RenderLayout layout;
  const DecodedPng png = render_and_read(in, four_particle_options(), layout);
  const auto at = [&](double x, double y) {
    return png.at(static_cast<int>(std::floor(layout.column(x))), static_cast<int>(std::floor(layout.row(y))));
  };
  const Rgb soil = spsph::io::category_colour(0), water = spsph::io::category_colour(1);
  EXPECT_NE(soil, water);
  EXPECT_EQ(at(1, 1), soil);
  EXPECT_EQ(at(5, 2), water);
  EXPECT_EQ(at(3, 1), soil) << "the first category lies on top";
  EXPECT_TRUE(layout.bar_ticks.empty()) << "no colour bar";
  // The legend's first swatch sits at the bar's left end, in the first category's colour.
  const int row = (layout.bar_y0 + layout.bar_y1) / 2;
  EXPECT_EQ(png.at(layout.bar_x0 + 3, row), soil);
}
