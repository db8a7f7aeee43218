// PNG writing/reading with libpng (see png_io.hpp).
#include "capture/png_io.hpp"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace bs::capture {

namespace {
// libpng reports errors through this (instead of printing to stderr): the message and errno are
// kept for the InputError, then it jumps back to the setjmp of the caller.
struct PngError {
  std::string message;
  int err = 0;
};
extern "C" void png_error_fn(png_structp png, png_const_charp msg) {
  auto* e = static_cast<PngError*>(png_get_error_ptr(png));
  e->err = errno;
  e->message = msg ? msg : "libpng error";
  png_longjmp(png, 1);
}
extern "C" void png_warning_fn(png_structp, png_const_charp) {}

struct ReadFile {
  std::FILE* f = nullptr;
  ~ReadFile() {
    if (f) std::fclose(f);
  }
};
}  // namespace

void write_png(const std::string& path, const render::Image& img, bool keep_alpha) {
  if (img.empty()) throw InputError(path + ": cannot write an empty image");
  AtomicFile file(path);
  PngError perr;
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &perr, &png_error_fn, &png_warning_fn);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, &info);
    throw InputError(path + ": libpng cannot start");
  }
  const int channels = keep_alpha ? 4 : 3;
  std::vector<png_byte> row(static_cast<size_t>(img.width) * channels);
  errno = 0;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    // The temporary file is removed (AtomicFile); a short write says why (disk full, ...).
    throw InputError(path + ": write failed (" +
                     (perr.err ? std::string(std::strerror(perr.err)) : perr.message) + ")");
  }
  png_init_io(png, file.get());
  png_set_IHDR(png, info, static_cast<png_uint_32>(img.width), static_cast<png_uint_32>(img.height),
               8, keep_alpha ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 3);  // zlib level 3: about twice as fast as 6, ~10 % larger
  png_set_filter(png, 0, PNG_FILTER_SUB | PNG_FILTER_UP | PNG_FILTER_PAETH);
  png_write_info(png, info);
  for (int y = 0; y < img.height; ++y) {
    const std::uint8_t* src = img.pixel(0, y);
    for (int x = 0; x < img.width; ++x)
      for (int c = 0; c < channels; ++c)
        row[static_cast<size_t>(x * channels + c)] = src[x * 4 + c];
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  file.commit();
}

render::Image read_png(const std::string& path) {
  // Low-level libpng reading: the stored values as they are (the simplified API would apply a
  // file's gAMA/cHRM chunks, which must not change what the image comparison sees).
  ReadFile file;
  file.f = std::fopen(path.c_str(), "rb");
  if (!file.f) throw InputError(path + ": cannot read PNG (" + std::strerror(errno) + ")");
  unsigned char sig[8];
  if (std::fread(sig, 1, 8, file.f) != 8 || png_sig_cmp(sig, 0, 8) != 0)
    throw InputError(path + ": cannot read PNG (not a PNG file)");
  PngError perr;
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, &perr, &png_error_fn, &png_warning_fn);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw InputError(path + ": libpng cannot start");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw InputError(path + ": cannot decode PNG (" + perr.message + ")");
  }
  png_init_io(png, file.f);
  png_set_sig_bytes(png, 8);
  png_read_png(png, info,
               PNG_TRANSFORM_STRIP_16 | PNG_TRANSFORM_PACKING | PNG_TRANSFORM_EXPAND |
                   PNG_TRANSFORM_GRAY_TO_RGB,
               nullptr);
  const int w = static_cast<int>(png_get_image_width(png, info));
  const int h = static_cast<int>(png_get_image_height(png, info));
  const int ch = png_get_channels(png, info);
  png_bytepp rows = png_get_rows(png, info);
  render::Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const png_byte* p = rows[y] + static_cast<size_t>(x) * ch;
      std::uint8_t* q = img.pixel(x, y);
      q[0] = p[0], q[1] = p[1], q[2] = p[2];
      q[3] = ch == 4 ? p[3] : 255;
    }
  png_destroy_read_struct(&png, &info, nullptr);
  return img;
}

}  // namespace bs::capture
