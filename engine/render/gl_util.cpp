// Shader compilation with readable errors, uniform lookup, interleaved vertex buffers.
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

}  // namespace bs::render
