// Shader compilation with readable errors, uniform lookup, interleaved vertex buffers, scoped GL
// state, readback.
#include "render/gl_util.hpp"

#include <algorithm>
#include <stdexcept>

namespace bs::render {

namespace {

std::string source_of(const std::string& name, const std::string& defines) {
  const char* common = embedded_shader("common.glsl");
  const char* body = embedded_shader(name);
  if (!common || !body) throw std::runtime_error("shader not embedded: " + name);
  return std::string("#version 330 core\n") + defines + common + "\n#line 1\n" + body;
}

GLuint compile(GLenum type, const std::string& name, const std::string& defines) {
  const std::string src = source_of(name, defines);
  GLuint s = glCreateShader(type);
  const char* p = src.c_str();
  glShaderSource(s, 1, &p, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    glDeleteShader(s);
    throw std::runtime_error("shader " + name + " does not compile:\n" + log);
  }
  return s;
}

}  // namespace

Program::Program(const std::string& vert, const std::string& frag, const std::string& defines) {
  GLuint vs = compile(GL_VERTEX_SHADER, vert, defines),
         fs = compile(GL_FRAGMENT_SHADER, frag, defines);
  id_ = glCreateProgram();
  glAttachShader(id_, vs);
  glAttachShader(id_, fs);
  glLinkProgram(id_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetProgramInfoLog(id_, sizeof log, nullptr, log);
    throw std::runtime_error("shaders " + vert + " + " + frag + " do not link:\n" + log);
  }
}

Program::~Program() {
  if (id_) glDeleteProgram(id_);
}

Program::Program(Program&& o) noexcept : id_(o.id_), locs_(std::move(o.locs_)) {
  o.id_ = 0;
}

Program& Program::operator=(Program&& o) noexcept {
  if (this != &o) {
    if (id_) glDeleteProgram(id_);
    id_ = o.id_;
    locs_ = std::move(o.locs_);
    o.id_ = 0;
  }
  return *this;
}

GLint Program::loc(const char* name) {
  auto it = locs_.find(name);
  if (it != locs_.end()) return it->second;
  GLint l = glGetUniformLocation(id_, name);
  locs_.emplace(name, l);
  return l;
}

void Program::set(const char* name, const Vec3& v) {
  glUniform3f(loc(name), static_cast<float>(v.x()), static_cast<float>(v.y()),
              static_cast<float>(v.z()));
}
void Program::set(const char* name, const Vec2& v) {
  glUniform2f(loc(name), static_cast<float>(v.x()), static_cast<float>(v.y()));
}
void Program::set(const char* name, float x, float y, float z, float w) {
  glUniform4f(loc(name), x, y, z, w);
}
void Program::set(const char* name, const Mat4f& m) {
  glUniformMatrix4fv(loc(name), 1, GL_FALSE, m.data());  // Eigen is column-major like GL
}
void Program::set(const char* name, const Eigen::Matrix3f& m) {
  glUniformMatrix3fv(loc(name), 1, GL_FALSE, m.data());
}

Mesh::Mesh(std::vector<int> layout) : layout_(std::move(layout)) {
  for (int c : layout_) stride_ += c;
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glGenBuffers(1, &ebo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
  size_t off = 0;
  for (size_t i = 0; i < layout_.size(); ++i) {
    glEnableVertexAttribArray(static_cast<GLuint>(i));
    glVertexAttribPointer(static_cast<GLuint>(i), layout_[i], GL_FLOAT, GL_FALSE,
                          stride_ * static_cast<GLsizei>(sizeof(float)),
                          reinterpret_cast<const void*>(off * sizeof(float)));
    off += static_cast<size_t>(layout_[i]);
  }
  glBindVertexArray(0);
}

Mesh::~Mesh() {
  glDeleteBuffers(1, &vbo_);
  glDeleteBuffers(1, &ebo_);
  glDeleteVertexArrays(1, &vao_);
}

void Mesh::upload(const std::vector<float>& v, const std::vector<unsigned>& idx) {
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data(),
               GL_DYNAMIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(idx.size() * sizeof(unsigned)),
               idx.data(), GL_DYNAMIC_DRAW);
  glBindVertexArray(0);
  vertex_count_ = static_cast<int>(v.size() / static_cast<size_t>(stride_));
  index_count_ = static_cast<int>(idx.size());
}

void Mesh::draw(GLenum mode) const {
  draw(mode, 0, index_count_ > 0 ? index_count_ : vertex_count_);
}

void Mesh::draw(GLenum mode, int first, int count) const {
  const int n = index_count_ > 0 ? index_count_ : vertex_count_;
  first = std::clamp(first, 0, n);
  count = std::clamp(count, 0, n - first);
  if (count == 0) return;
  glBindVertexArray(vao_);
  if (index_count_ > 0)
    glDrawElements(mode, count, GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(static_cast<size_t>(first) * sizeof(unsigned)));
  else
    glDrawArrays(mode, first, count);
  glBindVertexArray(0);
}

namespace {

void enable(GLenum cap, bool on) {
  if (on)
    glEnable(cap);
  else
    glDisable(cap);
}

}  // namespace

GlStateScope::GlStateScope(const GlState& want) : want_(want) {
  if (want_.blend) {
    blend_ = glIsEnabled(GL_BLEND);
    glGetIntegerv(GL_BLEND_SRC_RGB, &blend_func_[0]);
    glGetIntegerv(GL_BLEND_DST_RGB, &blend_func_[1]);
    glGetIntegerv(GL_BLEND_SRC_ALPHA, &blend_func_[2]);
    glGetIntegerv(GL_BLEND_DST_ALPHA, &blend_func_[3]);
    enable(GL_BLEND, *want_.blend != Blend::Off);
    if (*want_.blend == Blend::Over)
      glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    else if (*want_.blend == Blend::Under)
      glBlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_ONE);
  }
  if (want_.depth_test) {
    depth_test_ = glIsEnabled(GL_DEPTH_TEST);
    enable(GL_DEPTH_TEST, *want_.depth_test);
  }
  if (want_.depth_write) {
    GLboolean mask = GL_TRUE;
    glGetBooleanv(GL_DEPTH_WRITEMASK, &mask);
    depth_write_ = mask == GL_TRUE;
    glDepthMask(*want_.depth_write ? GL_TRUE : GL_FALSE);
  }
  if (want_.cull_face) {
    cull_face_ = glIsEnabled(GL_CULL_FACE);
    enable(GL_CULL_FACE, *want_.cull_face);
  }
  if (want_.polygon_offset) {
    polygon_offset_ = glIsEnabled(GL_POLYGON_OFFSET_FILL);
    enable(GL_POLYGON_OFFSET_FILL, *want_.polygon_offset);
  }
  if (want_.program_point_size) {
    program_point_size_ = glIsEnabled(GL_PROGRAM_POINT_SIZE);
    enable(GL_PROGRAM_POINT_SIZE, *want_.program_point_size);
  }
}

GlStateScope::~GlStateScope() {
  if (want_.program_point_size) enable(GL_PROGRAM_POINT_SIZE, program_point_size_);
  if (want_.polygon_offset) enable(GL_POLYGON_OFFSET_FILL, polygon_offset_);
  if (want_.cull_face) enable(GL_CULL_FACE, cull_face_);
  if (want_.depth_write) glDepthMask(depth_write_ ? GL_TRUE : GL_FALSE);
  if (want_.depth_test) enable(GL_DEPTH_TEST, depth_test_);
  if (want_.blend) {
    glBlendFuncSeparate(static_cast<GLenum>(blend_func_[0]), static_cast<GLenum>(blend_func_[1]),
                        static_cast<GLenum>(blend_func_[2]), static_cast<GLenum>(blend_func_[3]));
    enable(GL_BLEND, blend_);
  }
}

void read_rows(GLuint fb, int width, int first, int rows, std::uint8_t* rgba) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fb);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, first, width, rows, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace bs::render
