// The one image comparison of buoyscope, used by the golden tests and
// `buoyscope golden check`.
//
// Metric, over the RGB channels (alpha ignored), values 0..255:
//   rms        = sqrt(mean over all pixels and channels of (a - b)^2)
//   bad        = fraction of pixels whose largest channel difference exceeds pixel_tolerance
// Images match when the sizes agree, rms <= rms_tolerance and bad <= bad_fraction.
// Defaults: pixel_tolerance 32, rms_tolerance 2.0, bad_fraction 0.002 (0.2 % of the pixels).
// Rationale: the same machine image renders byte-identical frames (rms 0); a different CPU
// running llvmpipe may round shading differently by a level or two (rms well below 1, no bad
// pixels), while a visible change - an object moved by a pixel, a changed colour - gives rms of
// several levels or a cluster of bad pixels (tests/capture check both directions).
#pragma once

#include <string>

#include "render/image.hpp"

namespace bs::capture {

struct CompareTolerance {
  int pixel_tolerance = 32;
  double rms_tolerance = 2.0;
  double bad_fraction = 0.002;
};

struct CompareResult {
  bool size_match = false;
  double rms = 0;
  double bad_fraction = 0;
  int max_diff = 0;
  long bad_pixels = 0;
  bool passed = false;
  render::Image diff;  // |a - b| x 10 in grey, bad pixels in magenta
  std::string summary() const;
};

CompareResult compare_images(const render::Image& actual, const render::Image& baseline,
                             const CompareTolerance& tol = {});

// Compare and, on failure, write actual.png and diff.png (and baseline.png) into out_dir.
CompareResult compare_and_report(const render::Image& actual, const std::string& baseline_png,
                                 const std::string& out_dir, const CompareTolerance& tol = {});

}  // namespace bs::capture
