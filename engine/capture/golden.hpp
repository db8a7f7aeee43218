// Golden-image lists for `buoyscope golden check|update` and the golden tests.
//
// A list is a TOML file:
//   baselines = "."                  # baseline folder, relative to the list file
//   [[case]]
//   name = "default-t0"              # baseline <baselines>/<name>.png
//   scenario = "../../assets/scenarios/default.toml"   # relative to the list file
//   times = [0.0]                    # one baseline per time and camera; with several times or
//   cameras = ["three-quarter"]      # cameras the name gets "_t<time>" / "_<camera>" appended
//   width = 480                      # optional, default render.width/height of the scenario
//   height = 270
//   set = ["render.hud=false"]       # optional overrides, --set syntax
//   tolerance = { rms = 2.0, pixel = 32, bad_fraction = 0.002 }   # optional
// check renders every entry and compares it with its baseline (capture/image_compare.hpp);
// failures write actual.png, diff.png and baseline.png to <out>/<baseline name>/.
// update writes the baselines; look at every one before committing it.
#pragma once

#include <string>
#include <vector>

#include "capture/image_compare.hpp"
#include "render/renderer.hpp"

namespace bs::capture {

struct GoldenShot {
  std::string name;      // baseline file stem
  std::string scenario;  // resolved path
  double time = 0;
  std::string camera;         // "" = the scenario's preset
  int width = 0, height = 0;  // 0 = the scenario's
  std::vector<std::string> sets;
  CompareTolerance tolerance;
};

struct GoldenList {
  std::string path;
  std::string baselines;  // resolved folder
  std::vector<GoldenShot> shots;
};

// Throws InputError naming the file, case and key.
GoldenList load_golden_list(const std::string& path);

struct GoldenOutcome {
  std::string name;
  bool passed = false, missing = false;
  CompareResult result;
  std::string images_dir;  // a failed (or missing) case's actual/diff/baseline PNGs are here
};

// Render one shot (simulating its scenario up to its time).
render::Image render_golden_shot(const GoldenShot& shot, render::FrameRenderer& fr);

// mode "check" or "update"; `only` selects names (empty = all); out_root gets failure images.
std::vector<GoldenOutcome> run_golden(const GoldenList& list, const std::string& mode,
                                      const std::vector<std::string>& only,
                                      const std::string& out_root);

}  // namespace bs::capture
