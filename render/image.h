// An 8-bit RGB image, top row first, and its PNG form.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace sliderlab::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3 bytes, top row first

  const std::uint8_t* pixel(int column, int row) const {
    return rgb.data() + (static_cast<size_t>(row) * width + column) * 3;
  }
};

// Fast settings: zlib level 1 and the SUB filter. Throws std::runtime_error on failure.
void write_png(const Image& image, const std::filesystem::path& path);
// Reads an 8-bit RGB or RGBA PNG (alpha dropped). Throws std::runtime_error on failure.
Image read_png(const std::filesystem::path& path);

}  // namespace sliderlab::render
