#include <spsph/io/AtomicFile.hpp>
#include <spsph/io/PngImage.hpp>

#include <cairo.h>

#include <cstring>
#include <stdexcept>

namespace spsph::io {

namespace {

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

void PngImage::SurfaceDeleter::operator()(cairo_surface_t* surface) const { cairo_surface_destroy(surface); }

PngImage::PngImage(int width, int height, Rgb background) : width_(width), height_(height) {
  if (width < 1 || height < 1 || width > max_extent || height > max_extent)
    throw std::invalid_argument("image size " + std::to_string(width) + " x " + std::to_string(height) +
                                " outside 1.." + std::to_string(max_extent));
  // cairo returns an "error surface" instead of null; it must still be destroyed.
  surface_.reset(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height));
  if (cairo_surface_status(surface_.get()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cannot create a " + std::to_string(width) + " x " + std::to_string(height) +
                             " image: " + cairo_status_to_string(cairo_surface_status(surface_.get())));
  cairo_t* cr = cairo_create(surface_.get());
  cairo_set_source_rgb(cr, background.r / 255.0, background.g / 255.0, background.b / 255.0);
  cairo_paint(cr);
  cairo_destroy(cr);
}

Rgb PngImage::pixel(int x, int y) const {
  if (!contains(x, y))
    throw std::out_of_range("pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") outside the " +
                            std::to_string(width_) + " x " + std::to_string(height_) + " image");
  cairo_surface_flush(surface_.get());
  const unsigned char* row = cairo_image_surface_get_data(surface_.get()) +
                             static_cast<std::ptrdiff_t>(y) * cairo_image_surface_get_stride(surface_.get());
  // RGB24: one native-endian 32-bit word per pixel, 0x00RRGGBB.
  std::uint32_t word = 0;
  std::memcpy(&word, row + 4 * static_cast<std::ptrdiff_t>(x), sizeof word);
  return {static_cast<std::uint8_t>(word >> 16), static_cast<std::uint8_t>(word >> 8), static_cast<std::uint8_t>(word)};
}

std::string PngImage::png() const {
  std::string bytes;
  const cairo_status_t status = cairo_surface_write_to_png_stream(surface_.get(), append_to_string, &bytes);
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("cannot encode the PNG: ") + cairo_status_to_string(status));
  return bytes;
}

void write_png(const std::filesystem::path& path, const PngImage& image) {
  try {
    write_file_atomically(path, image.png());
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot write PNG '" + path.string() + "': " + e.what());
  }
}

}  // namespace spsph::io
