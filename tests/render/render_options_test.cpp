// RenderOptions from the [render] parameters (render/render_options.cpp): the hull style resolved
// once to its enum, its names both ways, an unknown name refused with the choices.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/params.hpp"
#include "render/renderer.hpp"

using namespace bs;
using namespace bs::render;

TEST(RenderOptions, HullStyleNamesBothWays) {
  for (HullStyle s : {HullStyle::Cutaway, HullStyle::Transparent, HullStyle::Opaque})
    EXPECT_EQ(hull_style_from_name(hull_style_name(s)), s);
  EXPECT_STREQ(hull_style_name(HullStyle::Transparent), "transparent");
  try {
    hull_style_from_name("glass");
    FAIL() << "an unknown style was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cutaway, transparent or opaque"), std::string::npos);
  }
}

TEST(RenderOptions, FromParamsResolvesTheHullStyle) {
  Scenario p;
  EXPECT_EQ(RenderOptions::from_params(p, 0.25).hull_style, HullStyle::Cutaway);  // default
  p.apply_override("render.hull_style=\"transparent\"");
  EXPECT_EQ(RenderOptions::from_params(p, 0.25).hull_style, HullStyle::Transparent);
  p.apply_override("render.hull_style=\"opaque\"");
  EXPECT_EQ(RenderOptions::from_params(p, 0.25).hull_style, HullStyle::Opaque);
}
