// GlStateScope (render/gl_util.cpp) in a headless context: it sets only the state it names and
// puts back what it changed when it ends, nested scopes included.
#include <glad/gl.h>
#include <gtest/gtest.h>

#include "render/gl_context.hpp"
#include "render/gl_util.hpp"

using namespace bs::render;

namespace {

bool depth_write() {
  GLboolean m = GL_FALSE;
  glGetBooleanv(GL_DEPTH_WRITEMASK, &m);
  return m == GL_TRUE;
}

GLint get(GLenum e) {
  GLint v = 0;
  glGetIntegerv(e, &v);
  return v;
}

}  // namespace

TEST(GlState, ScopeSetsWhatItNamesAndRestoresIt) {
  OsMesaContext ctx;
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);
  glEnable(GL_SCISSOR_TEST);  // named by no scope: left alone
  glBlendFunc(GL_ONE, GL_ZERO);
  {
    const GlStateScope s({.blend = Blend::Over, .depth_write = false, .cull_face = true});
    EXPECT_TRUE(glIsEnabled(GL_BLEND));
    EXPECT_EQ(get(GL_BLEND_SRC_RGB), GL_SRC_ALPHA);
    EXPECT_EQ(get(GL_BLEND_DST_RGB), GL_ONE_MINUS_SRC_ALPHA);
    EXPECT_EQ(get(GL_BLEND_SRC_ALPHA), GL_ONE);
    EXPECT_EQ(get(GL_BLEND_DST_ALPHA), GL_ONE_MINUS_SRC_ALPHA);
    EXPECT_FALSE(depth_write());
    EXPECT_TRUE(glIsEnabled(GL_CULL_FACE));
    EXPECT_TRUE(glIsEnabled(GL_DEPTH_TEST));  // not named
    {
      const GlStateScope inner({.blend = Blend::Under, .depth_test = false});
      EXPECT_TRUE(glIsEnabled(GL_BLEND));
      EXPECT_EQ(get(GL_BLEND_SRC_RGB), GL_ONE_MINUS_DST_ALPHA);
      EXPECT_EQ(get(GL_BLEND_DST_ALPHA), GL_ONE);
      EXPECT_FALSE(glIsEnabled(GL_DEPTH_TEST));
    }
    EXPECT_EQ(get(GL_BLEND_SRC_RGB), GL_SRC_ALPHA);  // the outer scope's again
    EXPECT_TRUE(glIsEnabled(GL_DEPTH_TEST));
    {
      const GlStateScope off(
          {.blend = Blend::Off, .polygon_offset = true, .program_point_size = true});
      EXPECT_FALSE(glIsEnabled(GL_BLEND));
      EXPECT_TRUE(glIsEnabled(GL_POLYGON_OFFSET_FILL));
      EXPECT_TRUE(glIsEnabled(GL_PROGRAM_POINT_SIZE));
    }
    EXPECT_TRUE(glIsEnabled(GL_BLEND));
    EXPECT_FALSE(glIsEnabled(GL_POLYGON_OFFSET_FILL));
    EXPECT_FALSE(glIsEnabled(GL_PROGRAM_POINT_SIZE));
  }
  EXPECT_FALSE(glIsEnabled(GL_BLEND));
  EXPECT_EQ(get(GL_BLEND_SRC_RGB), GL_ONE);
  EXPECT_EQ(get(GL_BLEND_DST_RGB), GL_ZERO);
  EXPECT_TRUE(depth_write());
  EXPECT_FALSE(glIsEnabled(GL_CULL_FACE));
  EXPECT_TRUE(glIsEnabled(GL_DEPTH_TEST));
  EXPECT_TRUE(glIsEnabled(GL_SCISSOR_TEST));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}
