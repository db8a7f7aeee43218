// PNG files through libpng: 8-bit RGB (alpha dropped: frames are opaque) or RGBA, no time
// stamps or other metadata, fixed compression settings, so the same image always gives the same
// bytes. Reading accepts any PNG libpng understands and returns RGBA.
#pragma once

#include <string>

#include "render/image.hpp"

namespace bs::capture {

// Writes atomically (temporary file + rename); throws InputError naming the file on failure.
void write_png(const std::string& path, const render::Image& img, bool keep_alpha = false);
// Throws InputError naming the file when it is missing or not a PNG.
render::Image read_png(const std::string& path);

}  // namespace bs::capture
