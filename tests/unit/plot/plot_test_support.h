// Helpers for the plot tests: the PNG header, and PNG pixels read back with cairo.
#pragma once

#include <cairo.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dancecut/plot/figure.h"

namespace dancecut::plot_testing {

// Width and height from a PNG's signature and IHDR chunk, or nothing if they are not there.
inline std::optional<std::pair<std::uint32_t, std::uint32_t>> png_size(const std::string& bytes) {
  static const char k_signature[] = "\x89PNG\r\n\x1a\n";
  if (bytes.size() < 33 || bytes.compare(0, 8, std::string(k_signature, 8)) != 0) return std::nullopt;
  if (bytes.compare(12, 4, "IHDR") != 0) return std::nullopt;
  const auto be32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  if (be32(8) != 13) return std::nullopt;  // IHDR length
  return std::make_pair(be32(16), be32(20));
}

// A decoded PNG: RGB per pixel in [0, 1].
struct decoded_png {
  int width = 0;
  int height = 0;
  std::vector<color> pixels;
  bool ok() const { return width > 0 && height > 0; }
  color at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)]; }
  // True when the pixel is within `tolerance` of `c` in every channel.
  bool near(int x, int y, color c, double tolerance) const {
    if (x < 0 || y < 0 || x >= width || y >= height) return false;
    const color p = at(x, y);
    return std::fabs(p.r - c.r) <= tolerance && std::fabs(p.g - c.g) <= tolerance && std::fabs(p.b - c.b) <= tolerance;
  }
};

struct png_reader_state {
  const std::string* bytes;
  std::size_t at = 0;
};

inline cairo_status_t read_png_bytes(void* closure, unsigned char* data, unsigned int length) {
  auto* s = static_cast<png_reader_state*>(closure);
  if (s->at + length > s->bytes->size()) return CAIRO_STATUS_READ_ERROR;
  std::memcpy(data, s->bytes->data() + s->at, length);
  s->at += length;
  return CAIRO_STATUS_SUCCESS;
}

// Decodes PNG bytes with cairo_image_surface_create_from_png_stream (empty on failure).
inline decoded_png decode_png(const std::string& bytes) {
  decoded_png out;
  png_reader_state st{&bytes, 0};
  cairo_surface_t* s = cairo_image_surface_create_from_png_stream(read_png_bytes, &st);
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(s);
    return out;
  }
  cairo_surface_flush(s);
  out.width = cairo_image_surface_get_width(s);
  out.height = cairo_image_surface_get_height(s);
  const int stride = cairo_image_surface_get_stride(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  out.pixels.resize(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height));
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      std::uint32_t px = 0;
      std::memcpy(&px, data + static_cast<std::ptrdiff_t>(y) * stride + x * 4, 4);  // native-endian ARGB/xRGB
      out.pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(out.width) + static_cast<std::size_t>(x)] =
          color::hex(px & 0xffffffu);
    }
  }
  cairo_surface_destroy(s);
  return out;
}

}  // namespace dancecut::plot_testing
