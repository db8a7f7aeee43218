// A plain 8-bit RGBA image, rows top-down (what PNG and the video encoder expect). The renderer
// produces it from the GL framebuffer (rows flipped after readback); capture writes and compares
// it.
#pragma once

#include <cstdint>
#include <vector>

namespace bs::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes, row 0 = top

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<size_t>(w) * h * 4, 0) {}
  std::uint8_t* pixel(int x, int y) { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
  const std::uint8_t* pixel(int x, int y) const {
    return &rgba[(static_cast<size_t>(y) * width + x) * 4];
  }
  bool empty() const { return width == 0 || height == 0; }
};

}  // namespace bs::render
