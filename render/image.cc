#include "render/image.h"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

namespace sliderlab::render {
namespace {

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

struct PngError {
  char message[256] = "";
};

// libpng reports errors by longjmp; the message is kept for the exception thrown later
[[noreturn]] void on_png_error(png_structp png, png_const_charp message) {
  auto* error = static_cast<PngError*>(png_get_error_ptr(png));
  std::snprintf(error->message, sizeof error->message, "%s", message);
  std::longjmp(png_jmpbuf(png), 1);
}

void on_png_warning(png_structp, png_const_charp) {}

// Only plain data lives across setjmp here, so the longjmp skips no destructor.
bool write_rows(std::FILE* file, int width, int height, png_bytepp rows, PngError* error) {
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, error, on_png_error, on_png_warning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_compression_level(png, 1);
  png_set_filter(png, 0, PNG_FILTER_SUB);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_rows(png, info, rows);
  png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

bool read_rows(std::FILE* file, Image* image, PngError* error) {
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, error, on_png_error, on_png_warning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_init_io(png, file);
  png_read_png(png, info,
               PNG_TRANSFORM_STRIP_16 | PNG_TRANSFORM_STRIP_ALPHA | PNG_TRANSFORM_PACKING |
                   PNG_TRANSFORM_EXPAND | PNG_TRANSFORM_GRAY_TO_RGB,
               nullptr);
  const size_t width = png_get_image_width(png, info);
  const size_t height = png_get_image_height(png, info);
  const png_bytepp rows = png_get_rows(png, info);
  const bool rgb = png_get_channels(png, info) == 3;
  if (rgb) {
    image->width = static_cast<int>(width);
    image->height = static_cast<int>(height);
    image->rgb.resize(width * height * 3);
    for (size_t r = 0; r < height; ++r)
      std::memcpy(image->rgb.data() + r * width * 3, rows[r], width * 3);
  } else {
    std::snprintf(error->message, sizeof error->message, "not an RGB image");
  }
  png_destroy_read_struct(&png, &info, nullptr);
  return rgb;
}

}  // namespace

void write_png(const Image& image, const std::filesystem::path& path) {
  File file(std::fopen(path.c_str(), "wb"));
  if (!file) throw std::runtime_error(path.string() + ": cannot open for writing");
  std::vector<png_bytep> rows(static_cast<size_t>(image.height));
  for (int r = 0; r < image.height; ++r)
    // libpng's row type is non-const although writing only reads the rows
    rows[static_cast<size_t>(r)] =
        const_cast<png_bytep>(image.pixel(0, r));  // NOLINT(cppcoreguidelines-pro-type-const-cast)
  PngError error;
  if (!write_rows(file.get(), image.width, image.height, rows.data(), &error))
    throw std::runtime_error(path.string() + ": " + error.message);
  if (std::fflush(file.get()) != 0 || std::ferror(file.get()))
    throw std::runtime_error(path.string() + ": write failed");
}

Image read_png(const std::filesystem::path& path) {
  File file(std::fopen(path.c_str(), "rb"));
  if (!file) throw std::runtime_error(path.string() + ": cannot open");
  Image image;
  PngError error;
  if (!read_rows(file.get(), &image, &error))
    throw std::runtime_error(path.string() + ": " + error.message);
  return image;
}

}  // namespace sliderlab::render
