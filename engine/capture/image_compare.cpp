// Image comparison (metric and thresholds documented in image_compare.hpp).
#include "capture/image_compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "capture/png_io.hpp"
#include "core/atomic_file.hpp"

namespace bs::capture {

std::string CompareResult::summary() const {
  char buf[256];
  if (!size_match) return "image sizes differ";
  std::snprintf(buf, sizeof buf, "rms %.3f, max diff %d, bad pixels %ld (%.4f %%): %s", rms,
                max_diff, bad_pixels, 100 * bad_fraction, passed ? "match" : "MISMATCH");
  return buf;
}

CompareResult compare_images(const render::Image& a, const render::Image& b,
                             const CompareTolerance& tol) {
  CompareResult r;
  r.size_match = a.width == b.width && a.height == b.height && !a.empty();
  if (!r.size_match) return r;
  r.diff = render::Image(a.width, a.height);
  double sum = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const auto* pa = a.pixel(x, y);
      const auto* pb = b.pixel(x, y);
      int m = 0;
      for (int c = 0; c < 3; ++c) {
        const int d = std::abs(static_cast<int>(pa[c]) - static_cast<int>(pb[c]));
        sum += static_cast<double>(d) * d;
        m = std::max(m, d);
      }
      r.max_diff = std::max(r.max_diff, m);
      auto* pd = r.diff.pixel(x, y);
      if (m > tol.pixel_tolerance) {
        ++r.bad_pixels;
        pd[0] = 255, pd[1] = 0, pd[2] = 255;
      } else {
        const auto g = static_cast<std::uint8_t>(std::min(255, 10 * m));
        pd[0] = pd[1] = pd[2] = g;
      }
      pd[3] = 255;
    }
  const double n = static_cast<double>(a.width) * a.height;
  r.rms = std::sqrt(sum / (3 * n));
  r.bad_fraction = static_cast<double>(r.bad_pixels) / n;
  r.passed = r.rms <= tol.rms_tolerance && r.bad_fraction <= tol.bad_fraction;
  return r;
}

CompareResult compare_and_report(const render::Image& actual, const std::string& baseline_png,
                                 const std::string& out_dir, const CompareTolerance& tol) {
  CompareResult r;
  render::Image base;
  bool have = std::filesystem::exists(baseline_png);
  if (have) {
    base = read_png(baseline_png);
    r = compare_images(actual, base, tol);
  }
  if (!r.passed) {
    make_dir(out_dir);
    write_png(out_dir + "/actual.png", actual);
    if (have && r.size_match) write_png(out_dir + "/diff.png", r.diff);
    if (have) write_png(out_dir + "/baseline.png", base);
  }
  return r;
}

}  // namespace bs::capture
