#pragma once
// An RGB picture in memory and its PNG file. The pixels live in a cairo image surface (cairo's
// RGB24 format), which is what ParticleRender draws on; cairo's own PNG encoder writes the file.
// <cairo.h> is not included here: users of this header need no cairo headers.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

// cairo's own declaration of its surface type (repeating a typedef is allowed in C++).
typedef struct _cairo_surface cairo_surface_t;

namespace spsph::io {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb& a, const Rgb& b) { return a.r == b.r && a.g == b.g && a.b == b.b; }
  friend bool operator!=(const Rgb& a, const Rgb& b) { return !(a == b); }
};

/// RGB pixels, (0, 0) at the top left; pixel (i, j) covers [i, i + 1) x [j, j + 1) in cairo's
/// device coordinates. Move-only (it owns the surface).
class PngImage {
 public:
  /// A `width` x `height` image filled with `background`. Throws std::invalid_argument unless
  /// 1 <= width, height <= max_extent, std::runtime_error if cairo cannot allocate it.
  PngImage(int width, int height, Rgb background = {255, 255, 255});

  static constexpr int max_extent = 16384;

  int width() const { return width_; }
  int height() const { return height_; }
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  /// Throws std::out_of_range outside the image. Flushes pending cairo drawing first.
  Rgb pixel(int x, int y) const;

  /// The surface to draw on (cairo_create); owned by the image.
  cairo_surface_t* surface() const { return surface_.get(); }

  /// The complete PNG file (8-bit RGB), encoded by cairo. Throws std::runtime_error on failure.
  std::string png() const;

 private:
  struct SurfaceDeleter {
    void operator()(cairo_surface_t* surface) const;
  };
  int width_ = 0, height_ = 0;
  std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface_;
};

/// Writes `image.png()` to `path` atomically (via `<path>.partial`, see AtomicFile.hpp). Throws
/// std::runtime_error naming the path on failure; no file is left behind then (an older `path` is kept).
void write_png(const std::filesystem::path& path, const PngImage& image);

}  // namespace spsph::io
