// camera_from_params: a preset's camera, overridden by keys given on the command line whatever
// their value (the declared default -125 deg included), and by file keys only where they differ
// from the declared default (a resolved scenario file lists every key and keeps the preset).
#include "render/camera.hpp"

#include <gtest/gtest.h>

#include "core/params.hpp"

using namespace bs;
using namespace bs::render;

TEST(Camera, SetKeyOverridesThePresetEvenAtItsDefaultValue) {
  Scenario p;
  p.apply_override("render.camera.preset=\"side\"");
  const double preset_azimuth = camera_preset("side", 0.25).azimuth_deg;
  ASSERT_NE(preset_azimuth, -125.0);
  EXPECT_EQ(camera_from_params(p, 0.25).azimuth_deg, preset_azimuth);
  p.apply_override("render.camera.azimuth_deg=-125");  // the declared default
  EXPECT_EQ(camera_from_params(p, 0.25).azimuth_deg, -125.0);
}

TEST(Camera, ResolvedFileKeepsThePresetsCamera) {
  Scenario p;
  p.apply_override("render.camera.preset=\"side\"");
  const Scenario q = Scenario::load_string(p.to_toml(), "resolved.toml");
  EXPECT_EQ(camera_from_params(q, 0.25).azimuth_deg, camera_preset("side", 0.25).azimuth_deg);
  Scenario r = Scenario::load_string(p.to_toml(), "resolved.toml");
  r.apply_override("render.camera.azimuth_deg=30");
  EXPECT_EQ(camera_from_params(r, 0.25).azimuth_deg, 30.0);
}
