// Small RAII helpers over GL objects: shader programs built from the embedded shaders/ sources
// (common.glsl prepended), vertex buffers with interleaved float attributes, the GL state of one
// pass set for a scope, and framebuffer readback.
#pragma once

#include <glad/gl.h>

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "render/camera.hpp"
#include "render/mesh_data.hpp"

namespace bs::render {

// Source text of shaders/NAME, embedded at build time (nullptr when unknown).
const char* embedded_shader(const std::string& name);

class Program {
 public:
  Program() = default;
  // File names in shaders/; defines ("#define X\n" lines) go before common.glsl.
  Program(const std::string& vert, const std::string& frag, const std::string& defines = "");
  ~Program();
  Program(Program&& o) noexcept;
  Program& operator=(Program&& o) noexcept;
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  void use() const { glUseProgram(id_); }
  GLint loc(const char* name);
  void set(const char* name, int v) { glUniform1i(loc(name), v); }
  void set(const char* name, float v) { glUniform1f(loc(name), v); }
  void set(const char* name, double v) { glUniform1f(loc(name), static_cast<float>(v)); }
  void set(const char* name, const Vec3& v);
  void set(const char* name, const Vec2& v);
  void set(const char* name, float x, float y, float z, float w);
  void set(const char* name, const Mat4f& m);
  void set(const char* name, const Eigen::Matrix3f& m);
  void set_array(const char* name, const float* v, int n) { glUniform1fv(loc(name), n, v); }
  void set_array4(const char* name, const float* v, int n) { glUniform4fv(loc(name), n, v); }

 private:
  GLuint id_ = 0;
  std::unordered_map<std::string, GLint> locs_;
};

// Vertex array with one interleaved float buffer and an optional index buffer.
class Mesh {
 public:
  // layout: components per attribute, attribute i at location i.
  explicit Mesh(std::vector<int> layout = {3, 3});
  ~Mesh();
  Mesh(const Mesh&) = delete;
  Mesh& operator=(const Mesh&) = delete;

  void upload(const std::vector<float>& vertices, const std::vector<unsigned>& indices = {});
  void upload(const MeshData& m) { upload(m.vertices, m.indices); }
  void draw(GLenum mode) const;
  void draw(GLenum mode, int first, int count) const;  // indices (or vertices) [first, +count)
  int index_count() const { return index_count_; }
  int vertex_count() const { return vertex_count_; }

 private:
  GLuint vao_ = 0, vbo_ = 0, ebo_ = 0;
  std::vector<int> layout_;
  int stride_ = 0, vertex_count_ = 0, index_count_ = 0;
};

// Blending of one pass: off; "over" (straight alpha; the destination alpha accumulates the
// coverage); or what is drawn put under the picture, weighted by 1 - destination alpha (the sky).
enum class Blend { Off, Over, Under };

// The GL state one pass needs: only what is named is set (the rest is left as it is).
struct GlState {
  std::optional<Blend> blend{};
  std::optional<bool> depth_test{}, depth_write{}, cull_face{}, polygon_offset{},
      program_point_size{};
};

// Sets a GlState for a scope and puts back, when the scope ends, what it changed (the enables,
// the depth write mask and the blend function as they were).
class GlStateScope {
 public:
  explicit GlStateScope(const GlState& want);
  ~GlStateScope();
  GlStateScope(const GlStateScope&) = delete;
  GlStateScope& operator=(const GlStateScope&) = delete;

 private:
  GlState want_;
  bool blend_ = false, depth_test_ = false, depth_write_ = true, cull_face_ = false;
  bool polygon_offset_ = false, program_point_size_ = false;
  GLint blend_func_[4] = {GL_ONE, GL_ZERO, GL_ONE, GL_ZERO};  // src/dst RGB, src/dst alpha
};

// Rows [first, first + rows) of framebuffer fb's colour, RGBA8 in GL row order, into rgba; the
// framebuffer binding is 0 afterwards.
void read_rows(GLuint fb, int width, int first, int rows, std::uint8_t* rgba);

}  // namespace bs::render
