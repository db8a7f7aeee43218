// Scene drawing from a FrameSnapshot (see renderer.hpp for the pass order).
#include "render/renderer.hpp"

#include <glad/gl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <map>
#include <stdexcept>

#include "render/gl_context.hpp"
#include "render/gl_util.hpp"
#include "render/hud.hpp"

namespace bs::render {

RenderOptions RenderOptions::from_params(const Scenario& p, double hull_radius) {
  RenderOptions o;
  o.width = static_cast<int>(p.integer("render.width"));
  o.height = static_cast<int>(p.integer("render.height"));
  o.msaa = static_cast<int>(p.integer("render.msaa"));
  o.fxaa = p.flag("render.fxaa");
  o.hud = p.flag("render.hud");
  o.hull_style = p.text("render.hull_style");
  o.wireframe = p.flag("render.wireframe");
  o.surface_half_width = p.real("render.surface_half_width");
  o.surface_cells = static_cast<int>(p.integer("render.surface_cells"));
  o.camera = camera_from_params(p, hull_radius);
  return o;
}

namespace {

constexpr int kProfile = 48;    // must match shaders/common.glsl
constexpr int kWaveMore = 127;  // further wave components drawn; must match shaders/common.glsl
const Vec3 kTopside(0.80, 0.80, 0.76);
// Source-mesh wireframe lines: colour (linear) and opacity.
const Eigen::Vector4f kWireColor(0.85f, 0.93f, 1.0f, 0.20f);
const Vec3 kSunDir =
    Vec3(std::cos(45 * kDegToRad) * std::cos(-150 * kDegToRad),
         std::cos(45 * kDegToRad) * std::sin(-150 * kDegToRad), std::sin(45 * kDegToRad));

void push(std::vector<float>& v, const Vec3& a) {
  v.push_back(static_cast<float>(a.x()));
  v.push_back(static_cast<float>(a.y()));
  v.push_back(static_cast<float>(a.z()));
}

// Unit sphere (lat-long) and unit cylinder (radius 1, z from 0 to 1, with caps): pos + normal.
void make_sphere(Mesh& m, int slices, int stacks) {
  std::vector<float> v;
  std::vector<unsigned> idx;
  for (int i = 0; i <= stacks; ++i) {
    const double th = kPi * i / stacks;
    for (int j = 0; j <= slices; ++j) {
      const double ph = 2 * kPi * j / slices;
      const Vec3 n(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
      push(v, n);
      push(v, n);
    }
  }
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const unsigned a = static_cast<unsigned>(i * (slices + 1) + j), b = a + slices + 1;
      idx.insert(idx.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  m.upload(v, idx);
}

void make_cylinder(Mesh& m, int slices) {
  std::vector<float> v;
  std::vector<unsigned> idx;
  for (int j = 0; j <= slices; ++j) {
    const double ph = 2 * kPi * j / slices;
    const Vec3 n(std::cos(ph), std::sin(ph), 0);
    push(v, Vec3(n.x(), n.y(), 0));
    push(v, n);
    push(v, Vec3(n.x(), n.y(), 1));
    push(v, n);
  }
  for (int j = 0; j < slices; ++j) {
    const unsigned a = static_cast<unsigned>(2 * j);
    idx.insert(idx.end(), {a, a + 2, a + 1, a + 1, a + 2, a + 3});
  }
  for (int cap = 0; cap < 2; ++cap) {
    const double z = cap;
    const Vec3 n(0, 0, cap ? 1 : -1);
    const unsigned c = static_cast<unsigned>(v.size() / 6);
    push(v, Vec3(0, 0, z));
    push(v, n);
    for (int j = 0; j <= slices; ++j) {
      const double ph = 2 * kPi * j / slices;
      push(v, Vec3(std::cos(ph), std::sin(ph), z));
      push(v, n);
    }
    for (int j = 0; j < slices; ++j) {
      const unsigned a = c + 1 + static_cast<unsigned>(j);
      if (cap)
        idx.insert(idx.end(), {c, a, a + 1});
      else
        idx.insert(idx.end(), {c, a + 1, a});
    }
  }
  m.upload(v, idx);
}

// Hull triangles with normals averaged over faces within 40 degrees of each other (keeps the
// deck edge sharp, the hemisphere smooth). One vertex per triangle corner.
std::vector<float> hull_vertices(const SurfaceMesh& mesh) {
  const size_t nt = mesh.triangles.size();
  std::vector<Vec3> fn(nt);
  std::vector<double> area(nt);
  std::vector<std::vector<int>> around(mesh.vertices.size());
  for (size_t t = 0; t < nt; ++t) {
    const auto& tri = mesh.triangles[t];
    const Vec3 c = (mesh.vertices[tri[1]] - mesh.vertices[tri[0]])
                       .cross(mesh.vertices[tri[2]] - mesh.vertices[tri[0]]);
    area[t] = c.norm();
    fn[t] = area[t] > 0 ? Vec3(c / area[t]) : Vec3(Vec3::UnitZ());
    for (int k = 0; k < 3; ++k) around[tri[k]].push_back(static_cast<int>(t));
  }
  const double crease = std::cos(40 * kDegToRad);
  std::vector<float> v;
  v.reserve(nt * 18);
  for (size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const int vi = mesh.triangles[t][k];
      Vec3 n = Vec3::Zero();
      for (int o : around[vi])
        if (fn[o].dot(fn[t]) >= crease) n += area[o] * fn[o];
      n = n.norm() > 0 ? Vec3(n.normalized()) : fn[t];
      push(v, mesh.vertices[vi]);
      push(v, n);
    }
  return v;
}

// Largest horizontal radius of the hull at kProfile body heights (slices of the triangles),
// used by the shaders to keep water out of the hull.
struct HullProfile {
  double zmin = 0, zmax = 0;
  double bound = 0;  // largest distance of a hull vertex from the body origin
  std::array<float, kProfile> r{};
};

HullProfile hull_profile(const SurfaceMesh& mesh) {
  HullProfile p;
  p.zmin = 1e300;
  p.zmax = -1e300;
  for (const auto& v : mesh.vertices) {
    p.zmin = std::min(p.zmin, v.z());
    p.zmax = std::max(p.zmax, v.z());
    p.bound = std::max(p.bound, v.norm());
  }
  if (!(p.zmax > p.zmin)) return p;
  for (int i = 0; i < kProfile; ++i) {
    const double z = p.zmin + (p.zmax - p.zmin) * i / (kProfile - 1);
    double r = 0;
    for (const auto& tri : mesh.triangles)
      for (int k = 0; k < 3; ++k) {
        const Vec3& a = mesh.vertices[tri[k]];
        const Vec3& b = mesh.vertices[tri[(k + 1) % 3]];
        if ((a.z() - z) * (b.z() - z) > 0) continue;
        const double s = a.z() == b.z() ? 0.0 : (z - a.z()) / (b.z() - a.z());
        const Vec3 q = a + s * (b - a);
        r = std::max(r, q.head<2>().norm());
        if (a.z() == b.z()) r = std::max(r, b.head<2>().norm());
      }
    p.r[static_cast<size_t>(i)] = static_cast<float>(r);
  }
  return p;
}

double wall_now() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

double cpu_now() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Adds the time since the previous lap to a PassTimes field, after waiting for the GL.
struct Lap {
  PassTimes* p;
  double t = 0, c = 0;
  explicit Lap(PassTimes* pt) : p(pt) {
    if (p) {
      t = wall_now();
      c = cpu_now();
    }
  }
  void operator()(PassTime PassTimes::*field) {
    if (!p) return;
    glFinish();
    const double n = wall_now(), nc = cpu_now();
    (p->*field).wall += n - t;
    (p->*field).cpu += nc - c;
    t = n;
    c = nc;
  }
};

Mat4f translate_rotate(const Vec3& t, const Mat3& R) {
  Mat4f m = Mat4f::Identity();
  m.block<3, 3>(0, 0) = R.cast<float>();
  m.block<3, 1>(0, 3) = t.cast<float>();
  return m;
}

// Rows [first, first + rows) of framebuffer fb's colour, RGBA8 in GL row order, into rgba.
void read_rows(GLuint fb, int width, int first, int rows, std::uint8_t* rgba) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fb);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, first, width, rows, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace

struct Renderer::Impl {
  Program sky{"sky.vert", "sky.frag"};
  // Lit meshes: without discards (the depth test then runs before shading: the pendulum's pixels
  // hidden by the hull cost nothing) and with them (cut-away hull, the transparent hull's wet and
  // dry passes). lp: the one draw_lit uses.
  Program lit{"lit.vert", "lit.frag"};
  Program lit_cut{"lit.vert", "lit.frag", "#define DISCARDS\n"};
  Program* lp = &lit;
  bool hull_cut = false;  // draw_hull set up the cut-away wedge
  // Each variant compiles only its own code (see water.frag and line.frag): the near field's
  // triangles and the wireframe's segments that may meet the hull are drawn with the clipping
  // variant, the rest without it.
  // The near field: [hull clipping][wireframe grid drawn in the shader (incident near field)].
  Program water_near[2][2] = {
      {Program{"water.vert", "water.frag"}, Program{"water.vert", "water.frag", "#define GRID\n"}},
      {Program{"water.vert", "water.frag", "#define HULL_CLIP\n"},
       Program{"water.vert", "water.frag", "#define HULL_CLIP\n#define GRID\n"}}};
  Program water_far{"water.vert", "water.frag", "#define ANALYTIC\n"};
  Program water_flat{"water.vert", "water.frag", "#define ANALYTIC\n#define FLAT_SEA\n"};
  Program line{"line.vert", "line.frag", "#define HULL_CLIP\n"};
  Program line_open{"line.vert", "line.frag"};
  Program points{"line.vert", "line.frag", "#define POINTS\n#define HULL_CLIP\n"};
  Program fxaa{"sky.vert", "fxaa.frag"};
  // The scene's own single-sample target for the post-process anti-aliasing.
  GLuint scene_fbo = 0, scene_color = 0, scene_depth = 0, scene_depth_attached = 0;
  int scene_w = 0, scene_h = 0;
  Mesh sphere, cylinder, hull;
  Mesh near{{3, 3, 1}}, far{{3, 3, 1}};
  Mesh wire{{3}}, nodes{{3}}, sources{{3}};
  GLuint empty_vao = 0;
  const SurfaceMesh* hull_key = nullptr;
  std::shared_ptr<const SurfaceMesh> hull_hold;
  HullProfile profile;
  std::unique_ptr<Hud> hud;
  // Far-field cache key; the far field's indices from far_flat_first on lie beyond the wave fade.
  std::vector<float> far_key;
  int far_flat_first = 0;
  int near_clip = 0, wire_clip = 0;  // leading near-field indices / wire vertices to clip
  double line_lift = 0;      // wireframe lifted toward the eye by this bound (NearField::line_lift)
  Vec3 grid = Vec3::Zero();  // NearField::grid of this frame
  PassTimes* profile_times = nullptr;
  // Off-screen post-process on the CPU (Renderer::set_post_on_cpu).
  bool post_on_cpu = false;
  Renderer::PendingPost post;

  Impl() {
    make_sphere(sphere, 32, 16);
    make_cylinder(cylinder, 24);
    glGenVertexArrays(1, &empty_vao);
  }
  ~Impl() {
    glDeleteVertexArrays(1, &empty_vao);
    free_scene_target();
  }

  void free_scene_target() {
    if (scene_fbo) glDeleteFramebuffers(1, &scene_fbo);
    if (scene_color) glDeleteTextures(1, &scene_color);
    if (scene_depth) glDeleteRenderbuffers(1, &scene_depth);
    scene_fbo = scene_color = scene_depth = 0;
    scene_w = scene_h = 0;
  }

  // Binds the scene texture target (w x h), creating it on first use or a size change.
  void bind_scene_target(int w, int h, GLuint target_fb) {
    if (w != scene_w || h != scene_h) {
      free_scene_target();
      glGenTextures(1, &scene_color);
      glBindTexture(GL_TEXTURE_2D, scene_color);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      glBindTexture(GL_TEXTURE_2D, 0);
      glGenRenderbuffers(1, &scene_depth);
      glBindRenderbuffer(GL_RENDERBUFFER, scene_depth);
      glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, w, h);
      glGenFramebuffers(1, &scene_fbo);
      glBindFramebuffer(GL_FRAMEBUFFER, scene_fbo);
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, scene_color, 0);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                                scene_depth);
      if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("OpenGL: anti-aliasing framebuffer incomplete");
      scene_w = w;
      scene_h = h;
      scene_depth_attached = scene_depth;
    }
    // The target's own depth-stencil buffer, when it has one of this size, is shared: the lines
    // drawn into the target after the filter then test against the scene without a copy.
    GLuint depth = scene_depth;
    if (target_fb != 0) {
      glBindFramebuffer(GL_FRAMEBUFFER, target_fb);
      GLint type = GL_NONE, name = 0, rw = 0, rh = 0, rs = 0;
      glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
                                            GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
      if (type == GL_RENDERBUFFER) {
        glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
                                              GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &name);
        glBindRenderbuffer(GL_RENDERBUFFER, static_cast<GLuint>(name));
        glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_WIDTH, &rw);
        glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_HEIGHT, &rh);
        glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &rs);
        GLint fmt = 0;
        glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_INTERNAL_FORMAT, &fmt);
        if (rw == w && rh == h && rs <= 1 && fmt == GL_DEPTH24_STENCIL8)
          depth = static_cast<GLuint>(name);
      }
    }
    // Attached every frame: a target made anew may reuse a deleted buffer's name.
    glBindFramebuffer(GL_FRAMEBUFFER, scene_fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth);
    scene_depth_attached = depth;
  }

  // The scene texture filtered into framebuffer fb (viewport w x h), the sky put under it in the
  // same pass (see draw_background).
  void draw_fxaa(const FrameSnapshot& s, const View& view, const Mat4f& vp, GLuint fb, int w,
                 int h) {
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    glViewport(0, 0, w, h);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    set_common(fxaa, s, view, false);
    fxaa.set("u_inv_view_proj", Mat4f(vp.inverse()));
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, scene_color);
    fxaa.set("u_scene", 0);
    fxaa.set("u_texel", Vec2(1.0 / w, 1.0 / h));
    glBindVertexArray(empty_vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_2D, 0);
  }

  // The first component in the scalar uniforms (a regular wave exactly as it always was), the
  // further ones (the largest kWaveMore) in u_wave_c with w t - phase reduced in double.
  static void set_waves(Program& p, const WaveDescriptor& w) {
    if (w.components.empty()) {
      p.set("u_wave_amp", 0.0);
      p.set("u_wave_k", w.k);
      p.set("u_wave_omega", w.omega);
      p.set("u_wave_t", w.t);
      p.set("u_wave_dir", w.direction);
      p.set("u_wave_n", 0);
      return;
    }
    const WaveDescriptor::Component& c0 = w.components[0];
    p.set("u_wave_amp", c0.amplitude);
    p.set("u_wave_k", c0.k);
    p.set("u_wave_omega", c0.omega);
    p.set("u_wave_t", c0.phase != 0 ? w.t - c0.phase / c0.omega : w.t);
    p.set("u_wave_dir", c0.direction);
    std::vector<const WaveDescriptor::Component*> more;
    for (size_t i = 1; i < w.components.size(); ++i) more.push_back(&w.components[i]);
    if (more.size() > static_cast<size_t>(kWaveMore)) {
      std::stable_sort(more.begin(), more.end(),
                       [](const auto* a, const auto* b) { return a->amplitude > b->amplitude; });
      more.resize(kWaveMore);
    }
    std::vector<float> v;
    for (const auto* c : more) {
      const double ph = std::fmod(c->omega * w.t - c->phase, 2 * kPi);
      v.insert(v.end(), {static_cast<float>(c->k * c->direction.x()),
                         static_cast<float>(c->k * c->direction.y()), static_cast<float>(ph),
                         static_cast<float>(c->amplitude)});
    }
    p.set("u_wave_n", static_cast<int>(more.size()));
    if (!more.empty()) p.set_array4("u_wave_c[0]", v.data(), static_cast<int>(more.size()));
  }

  void set_common(Program& p, const FrameSnapshot& s, const View& v, bool hull_clip) {
    p.use();
    p.set("u_eye", v.eye);
    p.set("u_sun_dir", kSunDir);
    p.set("u_fog_distance", std::max(90.0, 40.0 * (v.eye - v.target).norm()));
    set_waves(p, s.waves);
    p.set("u_hull_clip", hull_clip && s.hull ? 1 : 0);
    if (s.hull) {
      p.set("u_hull_rot_t",
            Eigen::Matrix3f(s.orientation.toRotationMatrix().transpose().cast<float>()));
      p.set("u_hull_pos", s.position);
      p.set("u_hull_zmin", profile.zmin);
      p.set("u_hull_zmax", profile.zmax);
      p.set_array("u_hull_profile[0]", profile.r.data(), kProfile);
    }
  }

  void draw_lit(const Mesh& m, const Mat4f& model, const Vec3& color, float alpha,
                float shininess) {
    lp->set("u_model", model);
    Eigen::Matrix3f nm = model.block<3, 3>(0, 0).inverse().transpose();
    lp->set("u_normal_matrix", nm);
    lp->set("u_color", static_cast<float>(color.x()), static_cast<float>(color.y()),
            static_cast<float>(color.z()), alpha);
    lp->set("u_shininess", shininess);
    m.draw(GL_TRIANGLES);
  }

  void draw_cylinder(const Vec3& a, const Vec3& b, double r, const Vec3& color) {
    const Vec3 d = b - a;
    const double len = d.norm();
    if (len <= 0) return;
    const Vec3 z = d / len;
    const Vec3 x = (std::abs(z.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(z).normalized();
    const Vec3 y = z.cross(x);
    Mat3 B;
    B.col(0) = x * r;
    B.col(1) = y * r;
    B.col(2) = z * len;
    draw_lit(cylinder, translate_rotate(a, B), color, 1.0f, 48.0f);
  }

  void draw_sphere(const Vec3& c, double r, const Vec3& color) {
    draw_lit(sphere, translate_rotate(c, Mat3::Identity() * r), color, 1.0f, 64.0f);
  }

  Vec3 topside = kTopside;  // the hull's colour above the wetted part (an overlay tint)

  // The overlay's other bodies (RenderOptions::bodies), each in its tint; wet_pass 2: the dry
  // parts of transparent hulls (after the water).
  void draw_bodies(const View& view, const RenderOptions& o, const Mat4f& vp, double R,
                   int wet_pass) {
    for (const auto& b : o.bodies) {
      if (!b.snap) continue;
      update_hull(*b.snap);
      topside = b.tint;
      if (wet_pass == 2) {
        begin_lit(*b.snap, view, vp);
        hull_pass(*b.snap, 2, 0.38f);
        continue;
      }
      draw_pendulum_and_markers(*b.snap, view, vp, R, 0.75 * b.tint);
      draw_hull(*b.snap, view, o);
    }
  }

  void update_hull(const FrameSnapshot& s) {
    if (s.hull.get() == hull_key) return;
    hull_key = s.hull.get();
    hull_hold = s.hull;
    if (!s.hull) return;
    hull.upload(hull_vertices(*s.hull));
    profile = hull_profile(*s.hull);
  }

  // Geometry of the near field: vertices (position, normal, elevation), triangle indices, the
  // wireframe segments, node and source points and the boundary loop (counter-clockwise) from
  // which the far field grows.
  struct NearField {
    std::vector<float> v, lines, pts, src;
    std::vector<unsigned> idx;
    std::vector<Vec2> loop;
    Vec2 centre = Vec2::Zero();
    int idx_clip = 0, line_clip = 0;  // leading indices / line vertices that may meet the hull
    int loop_points = 0;  // points of the finest far-field ring (at most; the loop may be coarser)
    double wavelength = 1;     // shortest wavelength the far field must resolve
    double line_lift = 0;      // bound of the surface below the wireframe (a coarser surface), m
    Vec3 grid = Vec3::Zero();  // a regular wireframe grid: origin x, y and cell size (0: none)
  };

  // Puts the triangles and segments that may meet the hull (some vertex within the hull's
  // bounding sphere, widened by the element's longest edge) first: only they need the
  // per-fragment clipping. No hull: nothing is clipped.
  static void split_at_hull(NearField& nf, const Vec3& centre, double bound, bool hull) {
    if (!hull) return;
    auto at = [](const std::vector<float>& v, size_t i, size_t stride) {
      return Vec3(v[i * stride], v[i * stride + 1], v[i * stride + 2]);
    };
    auto meets = [&](const Vec3* p, int n) {
      double edge = 0, d = 1e300;
      for (int k = 0; k < n; ++k) {
        edge = std::max(edge, (p[k] - p[(k + 1) % n]).norm());
        d = std::min(d, (p[k] - centre).norm());
      }
      return d <= bound + edge;
    };
    std::vector<unsigned> clip, open;
    for (size_t t = 0; t + 2 < nf.idx.size(); t += 3) {
      const Vec3 p[3] = {at(nf.v, nf.idx[t], 7), at(nf.v, nf.idx[t + 1], 7),
                         at(nf.v, nf.idx[t + 2], 7)};
      auto& dst = meets(p, 3) ? clip : open;
      dst.insert(dst.end(), nf.idx.begin() + static_cast<long>(t),
                 nf.idx.begin() + static_cast<long>(t) + 3);
    }
    nf.idx_clip = static_cast<int>(clip.size());
    clip.insert(clip.end(), open.begin(), open.end());
    nf.idx = std::move(clip);
    std::vector<float> lclip, lopen;
    for (size_t i = 0; i + 1 < nf.lines.size() / 3; i += 2) {
      const Vec3 p[2] = {at(nf.lines, i, 3), at(nf.lines, i + 1, 3)};
      auto& dst = meets(p, 2) ? lclip : lopen;
      dst.insert(dst.end(), nf.lines.begin() + static_cast<long>(3 * i),
                 nf.lines.begin() + static_cast<long>(3 * i + 6));
    }
    nf.line_clip = static_cast<int>(lclip.size() / 3);
    lclip.insert(lclip.end(), lopen.begin(), lopen.end());
    nf.lines = std::move(lclip);
  }

  // The snapshot's free surface (source mesh of a BIM run): nodes lifted by the disturbance.
  static void near_from_free_surface(const FrameSnapshot& s, double R, NearField& nf) {
    const auto& fs = s.free_surface;
    const size_t n = fs.nodes.size();
    std::vector<Vec3> p(n), nrm(n, Vec3::Zero());
    for (size_t i = 0; i < n; ++i) {
      const double de = i < fs.disturbance_eta.size() ? fs.disturbance_eta[i] : 0.0;
      p[i] = fs.nodes[i] + Vec3(0, 0, de);
    }
    std::vector<std::array<int, 3>> tris = fs.triangles;
    if (tris.empty() && fs.nx > 1 && fs.ny > 1)
      for (int j = 0; j + 1 < fs.ny; ++j)
        for (int i = 0; i + 1 < fs.nx; ++i) {
          const int a = j * fs.nx + i;
          tris.push_back({a, a + 1, a + fs.nx + 1});
          tris.push_back({a, a + fs.nx + 1, a + fs.nx});
        }
    for (const auto& t : tris) {
      const Vec3 c = (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]);
      const Vec3 up = c.z() < 0 ? Vec3(-c) : c;
      for (int k = 0; k < 3; ++k) nrm[t[k]] += up;
    }
    Vec2 lo(1e300, 1e300), hi(-1e300, -1e300);
    for (size_t i = 0; i < n; ++i) {
      push(nf.v, p[i]);
      push(nf.v, nrm[i].norm() > 0 ? Vec3(nrm[i].normalized()) : Vec3(Vec3::UnitZ()));
      nf.v.push_back(static_cast<float>(p[i].z()));
      push(nf.pts, p[i] + Vec3(0, 0, 1e-3 * R));
      lo = lo.cwiseMin(p[i].head<2>());
      hi = hi.cwiseMax(p[i].head<2>());
    }
    std::map<std::pair<int, int>, bool> edges;
    for (const auto& t : tris) {
      for (int k = 0; k < 3; ++k) {
        nf.idx.push_back(static_cast<unsigned>(t[k]));
        int a = t[k], b = t[(k + 1) % 3];
        if (a > b) std::swap(a, b);
        if (edges.emplace(std::make_pair(a, b), true).second) {
          push(nf.lines, p[a]);
          push(nf.lines, p[b]);
        }
      }
    }
    for (const auto& q : fs.sources) push(nf.src, q);
    nf.centre = 0.5 * (lo + hi);
    const int m = 64;
    for (int side = 0; side < 4; ++side)
      for (int i = 0; i < m; ++i) {
        const double f = static_cast<double>(i) / m;
        const Vec2 c[4] = {{lo.x(), lo.y()}, {hi.x(), lo.y()}, {hi.x(), hi.y()}, {lo.x(), hi.y()}};
        nf.loop.push_back(c[side] + f * (c[(side + 1) % 4] - c[side]));
      }
  }

  // No free-surface solution: a fixed Eulerian grid of the incident wave, centre snapped to the
  // cell size under the hull; the wireframe and nodes on it. The surface itself is drawn on
  // every k-th node (k = 4 or 2 where the cells stay within a tenth of the shortest wavelength):
  // llvmpipe shades whole 4x4 pixel blocks, so small triangles cost several times their pixels.
  // Its chords lie within line_lift of the waves; the wireframe is lifted toward the eye by that.
  static void near_from_incident(const FrameSnapshot& s, const RenderOptions& o, double R,
                                 NearField& nf) {
    const double lambda = s.waves.k > 0 ? 2 * kPi / s.waves.k : 4 * R;
    const double L =
        o.surface_half_width > 0 ? o.surface_half_width : std::max(4 * R, 0.5 * lambda);
    const int nc = std::max(2, o.surface_cells);
    const double h = 2 * L / nc;
    double kmax = s.waves.k > 0 ? s.waves.k : 0, lift = 0;
    for (const auto& c : s.waves.components) kmax = std::max(kmax, c.k);
    nf.wavelength = kmax > 0 ? 2 * kPi / kmax : lambda;
    int k = 1;
    for (int f : {4, 2})
      if (k == 1 && nc % f == 0 && f * h <= 0.1 * nf.wavelength) k = f;
    if (k > 1)  // chord of the cell diagonal: a (kappa d)^2 / 8 per component
      for (const auto& c : s.waves.components)
        lift += std::abs(c.amplitude) * std::pow(c.k * k * h * std::sqrt(2.0), 2) / 8;
    nf.line_lift = lift;
    nf.centre = Vec2(std::round(s.position.x() / h) * h, std::round(s.position.y() / h) * h);
    nf.grid = Vec3(nf.centre.x() - L, nf.centre.y() - L, h);  // its lines drawn by the shader
    const int n = nc + 1, nk = nc / k + 1;
    std::vector<Vec3> p(static_cast<size_t>(n) * n);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double x = nf.centre.x() - L + i * h, y = nf.centre.y() - L + j * h;
        const double eta = s.waves.elevation(x, y);
        const Vec3 q(x, y, eta);
        p[static_cast<size_t>(j * n + i)] = q;
        push(nf.pts, q + Vec3(0, 0, 1e-3 * R));
        if (i % k != 0 || j % k != 0) continue;
        const Vec2 g = s.waves.gradient(x, y);
        push(nf.v, q);
        push(nf.v, Vec3(-g.x(), -g.y(), 1).normalized());
        nf.v.push_back(static_cast<float>(eta));
      }
    for (int j = 0; j + 1 < nk; ++j)
      for (int i = 0; i + 1 < nk; ++i) {
        const unsigned a = static_cast<unsigned>(j * nk + i), m = static_cast<unsigned>(nk);
        nf.idx.insert(nf.idx.end(), {a, a + 1, a + m + 1, a, a + m + 1, a + m});
      }
    auto at = [&](int i, int j) { return p[static_cast<size_t>(j * n + i)].head<2>(); };
    for (int i = 0; i < nc; i += k) nf.loop.push_back(at(i, 0));
    for (int j = 0; j < nc; j += k) nf.loop.push_back(at(nc, j));
    for (int i = nc; i > 0; i -= k) nf.loop.push_back(at(i, nc));
    for (int j = nc; j > 0; j -= k) nf.loop.push_back(at(0, j));
    nf.loop_points = 4 * nc;
  }

  // Far field: rings scaled from the boundary loop out to ~3 km; fine rings while the waves still
  // displace the surface (spaced geometrically, cells about as long as wide, but never closer
  // than a tenth of the wavelength: the rings near the loop need not be finer than the waves;
  // a loop coarser than max_points is refined, each ring's points doubled, once its points lie
  // more than a tenth of the wavelength apart), then rings with a quarter of the points (beyond
  // the fade) growing fast (by 4 from ring to ring): far fewer tiny triangles to rasterize. Every
  // transition is a fan (no T-junctions). Everything from the coarse transition on lies beyond the
  // fade (far_flat_first). Rebuilt only when the loop moved.
  void build_far_field(const std::vector<Vec2>& loop0, const Vec2& centre, double fade_end,
                       size_t max_points, double wavelength) {
    std::vector<float> key;
    for (const auto& q : loop0) {
      key.push_back(static_cast<float>(q.x()));
      key.push_back(static_cast<float>(q.y()));
    }
    key.insert(key.end(), {static_cast<float>(fade_end), static_cast<float>(max_points),
                           static_cast<float>(wavelength)});
    if (key == far_key) return;
    far_key = key;
    std::vector<Vec2> loop = loop0;
    double r0 = 1e300, perimeter = 0;
    for (size_t j = 0; j < loop.size(); ++j) {
      r0 = std::min(r0, (loop[j] - centre).norm());
      perimeter += (loop[(j + 1) % loop.size()] - loop[j]).norm();
    }
    r0 = std::max(r0, 1e-3);
    std::vector<float> fv;
    std::vector<unsigned> fi;
    auto ring = [&](double scale, size_t step) {
      for (size_t j = 0; j < loop.size(); j += step) {
        const Vec2 q = centre + (loop[j] - centre) * scale;
        push(fv, Vec3(q.x(), q.y(), 0));
        push(fv, Vec3::UnitZ());
        fv.push_back(0);
      }
    };
    auto strip = [&](unsigned a0, unsigned b0, unsigned n) {  // two rings of n vertices
      for (unsigned j = 0; j < n; ++j) {
        const unsigned a = a0 + j, b = a0 + (j + 1) % n, c = b0 + j, d = b0 + (j + 1) % n;
        fi.insert(fi.end(), {a, b, d, a, d, c});
      }
    };
    // Ring a (n points) to ring b (n / step points): each outer edge fans over step inner ones;
    // step = -2: ring b has twice the points of ring a.
    auto fan = [&](unsigned a0, unsigned b0, unsigned n, int step) {
      if (step == -2) {
        for (unsigned j = 0; j < n; ++j) {
          const unsigned a = a0 + j, an = a0 + (j + 1) % n, b = b0 + 2 * j;
          const unsigned b1 = b0 + 2 * j + 1, b2 = b0 + (2 * j + 2) % (2 * n);
          fi.insert(fi.end(), {a, b, b1, a, b1, an, an, b1, b2});
        }
        return;
      }
      const unsigned st = static_cast<unsigned>(step), nc = n / st;
      for (unsigned j = 0; j < nc; ++j) {
        const unsigned c = b0 + j, cn = b0 + (j + 1) % nc;
        for (unsigned i = 0; i < st; ++i)
          fi.insert(fi.end(), {a0 + (j * st + i) % n, a0 + (j * st + i + 1) % n, c});
        fi.insert(fi.end(), {a0 + ((j + 1) * st) % n, cn, c});
      }
    };
    double scale = 1;
    unsigned prev = 0;
    ring(scale, 1);
    const double min_step = 0.1 * wavelength;
    while (r0 * scale < 1.05 * fade_end) {
      const size_t m = loop.size();
      scale = std::max(scale * (1.0 + 2 * kPi / static_cast<double>(m)), scale + min_step / r0);
      const bool refine = 2 * m <= max_points && perimeter * scale / m > min_step;
      if (refine) {
        std::vector<Vec2> fine;
        for (size_t j = 0; j < m; ++j)
          fine.insert(fine.end(), {loop[j], 0.5 * (loop[j] + loop[(j + 1) % m])});
        loop = std::move(fine);
      }
      ring(scale, 1);
      const unsigned next = prev + static_cast<unsigned>(m);
      if (refine)
        fan(prev, next, static_cast<unsigned>(m), -2);
      else
        strip(prev, next, static_cast<unsigned>(m));
      prev = next;
    }
    far_flat_first = static_cast<int>(fi.size());
    const size_t m = loop.size(), step = m % 4 == 0 ? 4 : 1;
    const unsigned mc = static_cast<unsigned>(m / step);
    scale *= 1.25;
    ring(scale, step);
    unsigned cur = prev + static_cast<unsigned>(m);
    fan(prev, cur, static_cast<unsigned>(m), static_cast<int>(step));
    // Out to the first radius of the 1.25 progression at or past 3000 m, in steps of 4: the sea
    // is flat here and shaded per fragment from affine varyings, so larger triangles give the
    // same pixels (checked: identical frames from three cameras) with far fewer thin slivers
    // near the horizon for the rasterizer to set up.
    double end = scale;
    while (r0 * end < 3000.0) end *= 1.25;
    while (scale < end) {
      scale = std::min(scale * 4, end);
      ring(scale, step);
      strip(cur, cur + mc, mc);
      cur += mc;
    }
    far.upload(fv, fi);
  }

  // Near field (snapshot free surface or incident grid) with its wireframe and points, and the
  // far field from the near field's boundary outward; returns the near field's centre.
  Vec2 build_surface(const FrameSnapshot& s, const RenderOptions& o, double fade_end) {
    const double R = s.hull_radius > 0 ? s.hull_radius : 0.25;
    NearField nf;
    if (!s.free_surface.nodes.empty())
      near_from_free_surface(s, R, nf);
    else
      near_from_incident(s, o, R, nf);
    split_at_hull(nf, s.position, profile.bound, s.hull != nullptr);
    near_clip = nf.idx_clip;
    wire_clip = nf.line_clip;
    grid = nf.grid;
    near.upload(nf.v, nf.idx);
    wire.upload(nf.lines);
    nodes.upload(nf.pts);
    sources.upload(nf.src);
    build_far_field(nf.loop, nf.centre, fade_end,
                    std::max(nf.loop.size(), static_cast<size_t>(nf.loop_points)), fade_end / 4);
    line_lift = nf.line_lift;
    return nf.centre;
  }

  // Sky and deep-sea background (one full-screen triangle, no depth), put under what was drawn:
  // the scene's alpha is its coverage (clear 0, "over" blending accumulates it), so adding the
  // sky weighted by 1 - alpha gives the same picture as drawing the sky first.
  void draw_background(const FrameSnapshot& s, const View& view, const Mat4f& vp) {
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_ONE);
    set_common(sky, s, view, false);
    sky.set("u_inv_view_proj", Mat4f(vp.inverse()));
    glBindVertexArray(empty_vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glDisable(GL_BLEND);
  }

  // Pendulum (shaft, hub, arm, bob) and tracer markers.
  void begin_lit(const FrameSnapshot& s, const View& view, const Mat4f& vp) {
    for (Program* p : {&lit_cut, &lit}) {
      set_common(*p, s, view, false);
      p->set("u_view_proj", vp);
      p->set("u_cut", 0);
      p->set("u_cut_deck", 0);
      p->set("u_wet_tint", 0);
      p->set("u_wet_pass", 0);
      p->set("u_color_inside", Vec3(0.3, 0.3, 0.3));
    }
    lp = &lit;  // used last: bound
    hull_cut = false;
  }

  void draw_pendulum_and_markers(const FrameSnapshot& s, const View& view, const Mat4f& vp,
                                 double R, const Vec3& bob_color = Vec3(0.80, 0.10, 0.06)) {
    begin_lit(s, view, vp);
    if (s.pendulum) {
      const Vec3 ax = s.pendulum_axis.normalized();
      draw_cylinder(s.pendulum_pivot - 0.25 * R * ax, s.pendulum_pivot + 0.65 * R * ax, 0.035 * R,
                    Vec3(0.55, 0.57, 0.60));
      draw_sphere(s.pendulum_pivot, 0.07 * R, Vec3(0.35, 0.36, 0.40));
      draw_cylinder(s.pendulum_pivot, s.pendulum_bob, 0.025 * R, Vec3(0.70, 0.72, 0.75));
      const double rb = std::cbrt(3 * std::max(s.pendulum_mass, 0.0) / (4 * kPi * 7850.0));
      draw_sphere(s.pendulum_bob, std::clamp(rb, 0.08 * R, 0.3 * R), bob_color);
    }
    for (const auto& m : s.markers) draw_sphere(m, 0.06 * R, Vec3(0.95, 0.60, 0.05));
  }

  // One pass over the hull: wet_pass 0 everything, 1 the wetted part, 2 the dry part; alpha < 1
  // blends both faces (back first).
  void hull_pass(const FrameSnapshot& s, int wet_pass, float alpha) {
    if (!s.hull) return;
    lp = wet_pass != 0 || hull_cut ? &lit_cut : &lit;
    lp->use();
    lp->set("u_wet_tint", 1);
    lp->set("u_wet_pass", wet_pass);
    lp->set("u_color_wet", Vec3(0.62, 0.12, 0.07));
    lp->set("u_color_inside", Vec3(0.50, 0.50, 0.48));
    const Mat4f model = translate_rotate(s.position, s.orientation.toRotationMatrix());
    if (alpha < 1) {
      glEnable(GL_BLEND);
      glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
      glDepthMask(GL_FALSE);
      glEnable(GL_CULL_FACE);
      glCullFace(GL_FRONT);
      draw_lit(hull, model, topside, alpha, 32.0f);
      glCullFace(GL_BACK);
      draw_lit(hull, model, topside, alpha, 32.0f);
      glDisable(GL_CULL_FACE);
      glDepthMask(GL_TRUE);
      glDisable(GL_BLEND);
    } else {
      draw_lit(hull, model, topside, 1.0f, 32.0f);
    }
    lp->set("u_wet_tint", 0);
    lp->set("u_wet_pass", 0);
    lp->set("u_cut", 0);
    lp->set("u_color_inside", Vec3(0.3, 0.3, 0.3));
    lp = &lit;
    lit.use();
    hull_cut = false;
  }

  // The hull, opaque or with the wedge facing the camera cut away (transparent: its wetted part;
  // the dry part comes after the water).
  void draw_hull(const FrameSnapshot& s, const View& view, const RenderOptions& o) {
    if (o.hull_style == "transparent") {
      hull_pass(s, 1, 0.38f);
      return;
    }
    if (o.hull_style == "cutaway") {
      const Vec3 to_eye = (view.eye - s.position).normalized();
      lit_cut.use();
      lit_cut.set("u_cut", 1);
      lit_cut.set("u_cut_center", s.position);
      lit_cut.set("u_cut_dir", to_eye);
      lit_cut.set("u_cut_cos", std::cos(50 * kDegToRad));
      lit_cut.set("u_cut_deck", to_eye.dot(s.orientation * Vec3::UnitZ()) > 0.6 ? 1 : 0);
      hull_cut = true;
    }
    hull_pass(s, 0, 1.0f);
  }

  // Water: near field coloured by elevation, far field to the horizon (translucent).
  void draw_water(const FrameSnapshot& s, const View& view, const RenderOptions& o, const Mat4f& vp,
                  double R, Lap& lap) {
    const double lambda = s.waves.k > 0 ? 2 * kPi / s.waves.k : 1.0;
    const Vec2 centre = build_surface(s, o, 4 * lambda);
    const double scale = std::max({s.wave_amplitude, s.waves.amplitude, 0.05 * R});
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
    const int g = o.wireframe && grid.z() > 0 ? 1 : 0;
    for (int clip : {1, 0}) {
      Program& p = water_near[clip][g];
      set_common(p, s, view, clip == 1);
      p.set("u_view_proj", vp);
      p.set("u_elev_scale", scale);
      p.set("u_alpha", 0.55f);
      p.set("u_grid", grid);
      p.set("u_grid_color", kWireColor.x(), kWireColor.y(), kWireColor.z(), kWireColor.w());
      if (clip == 1)
        near.draw(GL_TRIANGLES, 0, near_clip);
      else
        near.draw(GL_TRIANGLES, near_clip, near.index_count() - near_clip);
    }
    lap(&PassTimes::water_near);
    // The far field never reaches the hull: no clipping (so no discard, and the depth test runs
    // before shading); beyond the fade the flat variant skips the waves.
    for (Program* p : {&water_far, &water_flat}) {
      set_common(*p, s, view, false);
      p->set("u_view_proj", vp);
      p->set("u_elev_scale", scale);
      p->set("u_grid_center", centre);
      p->set("u_fade_start", 2 * lambda);
      p->set("u_fade_end", 4 * lambda);
      p->set("u_alpha", 0.80f);
      if (p == &water_far)
        far.draw(GL_TRIANGLES, 0, far_flat_first);
      else
        far.draw(GL_TRIANGLES, far_flat_first, far.index_count() - far_flat_first);
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
    lap(&PassTimes::water_far);
  }

  // Source mesh: wireframe, nodes and source points (blended, no depth writes).
  // Single-sampled (smooth): point edges drawn with their coverage. (Lines with theirs,
  // GL_LINE_SMOOTH, cost llvmpipe three times the plain lines: measured, not used.)
  void draw_source_mesh(const FrameSnapshot& s, const View& view, const Mat4f& vp, int h,
                        bool smooth) {
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    for (Program* p : {&line, &line_open}) {
      set_common(*p, s, view, p == &line);
      p->set("u_view_proj", vp);
      p->set("u_color", kWireColor.x(), kWireColor.y(), kWireColor.z(), kWireColor.w());
      p->set("u_lift", static_cast<float>(line_lift));
      if (p == &line)
        wire.draw(GL_LINES, 0, wire_clip);
      else
        wire.draw(GL_LINES, wire_clip, wire.vertex_count() - wire_clip);
    }
    glEnable(GL_PROGRAM_POINT_SIZE);
    set_common(points, s, view, true);
    points.set("u_view_proj", vp);
    points.set("u_smooth", smooth ? 1 : 0);
    points.set("u_lift", static_cast<float>(line_lift));
    points.set("u_point_size", static_cast<float>(std::max(2.0, h / 300.0)));
    points.set("u_color", 0.95f, 0.98f, 1.0f, 0.55f);
    nodes.draw(GL_POINTS);
    points.set("u_point_size", static_cast<float>(std::max(3.0, h / 200.0)));
    points.set("u_color", 1.0f, 0.45f, 0.15f, 0.9f);
    sources.draw(GL_POINTS);
    glDisable(GL_PROGRAM_POINT_SIZE);
    glDepthMask(GL_TRUE);
  }

  void draw(const FrameSnapshot& s, const View& view, const RenderOptions& o, int w, int h) {
    update_hull(s);
    GLint target_fb = 0, target_samples = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target_fb);
    glGetIntegerv(GL_SAMPLES, &target_samples);
    // The scene goes into the renderer's own texture for the post-process: the GL pass (fxaa) or
    // the caller's CPU (post_on_cpu: with or without the filter), single-sampled only.
    const bool single = o.msaa <= 1 && target_samples <= 1;
    const bool post_aa = single && (o.fxaa || post_on_cpu);
    if (post_aa) bind_scene_target(w, h, static_cast<GLuint>(target_fb));
    glViewport(0, 0, w, h);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glDepthMask(GL_TRUE);
    glClearColor(0, 0, 0, 0);
    glClearDepth(1.0);
    Lap lap(profile_times);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    lap(&PassTimes::clear);
    const Mat4f vp = view.view_proj();
    const double R = s.hull_radius > 0 ? s.hull_radius : 0.25;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    topside = o.tint.value_or(kTopside);
    const Vec3 bob = o.tint ? Vec3(0.75 * *o.tint) : Vec3(0.80, 0.10, 0.06);
    if (o.hull_style == "transparent") {  // its wetted part is blended over the pendulum
      draw_pendulum_and_markers(s, view, vp, R, bob);
      draw_hull(s, view, o);
    } else {  // opaque first: the pendulum's hidden pixels then fail the depth test unshaded
      begin_lit(s, view, vp);
      draw_hull(s, view, o);
      draw_pendulum_and_markers(s, view, vp, R, bob);
    }
    draw_bodies(view, o, vp, R, 0);
    update_hull(s);
    topside = o.tint.value_or(kTopside);
    lap(&PassTimes::bodies);
    draw_water(s, view, o, vp, R, lap);
    if (o.wireframe && !post_aa)
      draw_source_mesh(s, view, vp, h, target_samples <= 1 && o.msaa <= 1);
    lap(&PassTimes::wireframe);
    glDisable(GL_BLEND);
    if (o.hull_style == "transparent") {
      begin_lit(s, view, vp);
      hull_pass(s, 2, 0.38f);
      draw_bodies(view, o, vp, R, 2);
      update_hull(s);
    }
    lap(&PassTimes::bodies);
    post = {};
    if (post_aa) {
      if (post_on_cpu) {  // the post-process is the caller's (compose_frame): overlay over nothing
        glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target_fb));
        glViewport(0, 0, w, h);
        glDisable(GL_DEPTH_TEST);
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT);
        post.pending = true;
        post.filter = o.fxaa;
        post.sky_rays = sky_rays(view.view, view.proj);
      } else {
        draw_fxaa(s, view, vp, static_cast<GLuint>(target_fb), w, h);
      }
      lap(&PassTimes::aa);
      if (o.wireframe) {  // over the filtered picture (it would blur the lines), scene depth
        if (scene_depth_attached == scene_depth) {  // the target's depth is not shared
          glBindFramebuffer(GL_READ_FRAMEBUFFER, scene_fbo);
          glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(target_fb));
          glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
        }
        glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target_fb));
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LEQUAL);
        draw_source_mesh(s, view, vp, h, true);
        if (wire.vertex_count() + nodes.vertex_count() + sources.vertex_count() > 0)
          post.overlay_rows = {0, h};
        glDisable(GL_BLEND);
        glDisable(GL_DEPTH_TEST);
        lap(&PassTimes::wireframe);
      }
    } else {
      draw_background(s, view, vp);
      lap(&PassTimes::sky);
    }
    topside = kTopside;
    if (o.hud) {
      if (!hud) hud = std::make_unique<Hud>();
      const auto rows = hud->draw(s, w, h);
      auto& r = post.overlay_rows;
      if (rows.second > rows.first)
        r = r.second > r.first
                ? std::pair{std::min(rows.first, r.first), std::max(rows.second, r.second)}
                : rows;
    }
    lap(&PassTimes::hud);
    if (profile_times) ++profile_times->frames;
  }
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}
Renderer::~Renderer() = default;

void Renderer::draw(const FrameSnapshot& s, const RenderOptions& o, int w, int h) {
  draw(s, make_view(o.camera, s.position, w, h, s.hull_radius), o, w, h);
}

void Renderer::draw(const FrameSnapshot& s, const View& v, const RenderOptions& o, int w, int h) {
  impl_->draw(s, v, o, w, h);
}

void Renderer::set_profile(PassTimes* p) {
  impl_->profile_times = p;
}

void Renderer::set_post_on_cpu(bool on) {
  impl_->post_on_cpu = on;
}

const Renderer::PendingPost& Renderer::pending_post() const {
  return impl_->post;
}

void Renderer::read_scene(std::vector<std::uint8_t>& rgba) const {
  const int w = impl_->scene_w, h = impl_->scene_h;
  rgba.resize(static_cast<size_t>(w) * h * 4);
  read_rows(impl_->scene_fbo, w, 0, h, rgba.data());
}

Vec3 Renderer::sun_dir() {
  return kSunDir;
}

OffscreenTarget::OffscreenTarget(int width, int height, int samples)
    : w_(width), h_(height), samples_(samples), requested_(samples) {
  GLint max_samples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples_ = std::clamp(samples, 1, std::max(1, static_cast<int>(max_samples)));
  glGenFramebuffers(1, &fbo_ms_);
  glGenRenderbuffers(1, &color_ms_);
  glGenRenderbuffers(1, &depth_ms_);
  glBindRenderbuffer(GL_RENDERBUFFER, color_ms_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_ > 1 ? samples_ : 0, GL_RGBA8, w_, h_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_ms_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_ > 1 ? samples_ : 0,
                                   GL_DEPTH24_STENCIL8, w_, h_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_ms_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_ms_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                            depth_ms_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("OpenGL: multisampled framebuffer incomplete");
  glGenFramebuffers(1, &fbo_);
  glGenRenderbuffers(1, &color_);
  glBindRenderbuffer(GL_RENDERBUFFER, color_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w_, h_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("OpenGL: resolve framebuffer incomplete");
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

OffscreenTarget::~OffscreenTarget() {
  glDeleteFramebuffers(1, &fbo_ms_);
  glDeleteFramebuffers(1, &fbo_);
  glDeleteRenderbuffers(1, &color_ms_);
  glDeleteRenderbuffers(1, &depth_ms_);
  glDeleteRenderbuffers(1, &color_);
}

void OffscreenTarget::bind() {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_ms_);
  glViewport(0, 0, w_, h_);
}

void OffscreenTarget::resolve() {
  resolve_to(fbo_);
}

void OffscreenTarget::resolve_to(unsigned framebuffer, int x, int y) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_ms_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
  glBlitFramebuffer(0, 0, w_, h_, x, y, x + w_, y + h_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void OffscreenTarget::read(Image& out) {
  resolve_to(fbo_);
  read_resolved(out);
}

void OffscreenTarget::read_unflipped(std::vector<std::uint8_t>& rgba, int first_row, int end_row) {
  if (samples_ > 1) resolve_to(fbo_);
  first_row = std::clamp(first_row, 0, h_);
  end_row = end_row < 0 ? h_ : std::clamp(end_row, first_row, h_);
  rgba.resize(static_cast<size_t>(w_) * static_cast<size_t>(end_row - first_row) * 4);
  read_rows(samples_ > 1 ? fbo_ : fbo_ms_, w_, first_row, end_row - first_row, rgba.data());
}

void OffscreenTarget::read_resolved(Image& out) {
  if (out.width != w_ || out.height != h_) out = Image(w_, h_);
  read_rows(fbo_, w_, 0, h_, out.rgba.data());
  // GL rows are bottom-up.
  const size_t row = static_cast<size_t>(w_) * 4;
  std::vector<std::uint8_t> tmp(row);
  for (int y = 0; y < h_ / 2; ++y) {
    std::uint8_t* a = &out.rgba[static_cast<size_t>(y) * row];
    std::uint8_t* b = &out.rgba[static_cast<size_t>(h_ - 1 - y) * row];
    std::copy(a, a + row, tmp.data());
    std::copy(b, b + row, a);
    std::copy(tmp.data(), tmp.data() + row, b);
  }
}

struct FrameRenderer::Impl {
  OsMesaContext ctx;
  Renderer renderer;
  std::unique_ptr<OffscreenTarget> target;
  PassTimes* profile = nullptr;
  bool cpu_post = true;
  std::shared_ptr<const SkyImage> sky;  // of the last view (kept while its orientation holds)
  RawFrame raw;                         // render()'s own
};

void FrameRenderer::set_cpu_post(bool on) {
  impl_->cpu_post = on;
}

void FrameRenderer::set_profile(PassTimes* p) {
  impl_->profile = p;
  impl_->renderer.set_profile(p);
}

FrameRenderer::FrameRenderer() : impl_(std::make_unique<Impl>()) {}
FrameRenderer::~FrameRenderer() = default;

std::string FrameRenderer::context_description() const {
  return impl_->ctx.description();
}

void FrameRenderer::make_current() {
  impl_->ctx.make_current();
}

void FrameRenderer::render_raw(const FrameSnapshot& s, const RenderOptions& o, RawFrame& out,
                               const Overlay& overlay) {
  Impl& d = *impl_;
  d.ctx.make_current();
  auto& t = d.target;
  if (!t || t->width() != o.width || t->height() != o.height || t->requested_samples() != o.msaa)
    t = std::make_unique<OffscreenTarget>(o.width, o.height, o.msaa);
  t->bind();
  d.renderer.set_post_on_cpu(d.cpu_post);
  d.renderer.draw(s, o, o.width, o.height);
  if (overlay) overlay();
  out.width = o.width;
  out.height = o.height;
  Lap lap(d.profile);
  const Renderer::PendingPost& post = d.renderer.pending_post();
  if (!post.pending) {  // the GL made the whole picture
    out.sky.reset();
    out.scene.clear();
    out.overlay.clear();
    t->resolve();
    lap(&PassTimes::resolve);
    t->read_resolved(out.done);
    lap(&PassTimes::readback);
    return;
  }
  const Vec3 sun = Renderer::sun_dir();
  if (!d.sky || !sky_fits(*d.sky, post.sky_rays, o.width, o.height, sun))
    d.sky = make_sky_image(post.sky_rays, o.width, o.height, sun);
  out.sky = d.sky;
  out.filter = post.filter;
  d.renderer.read_scene(out.scene);
  // The overlay's rows only (the HUD's panel, or every row with the source mesh's lines).
  auto [first, end] = post.overlay_rows;
  if (overlay) first = 0, end = o.height;  // drawn by the caller: anywhere
  out.overlay_first_row = first;
  if (end > first)
    t->read_unflipped(out.overlay, first, end);
  else
    out.overlay.clear();
  lap(&PassTimes::readback);
}

void FrameRenderer::render(const FrameSnapshot& s, const RenderOptions& o, Image& out,
                           const Overlay& overlay) {
  RawFrame& raw = impl_->raw;
  render_raw(s, o, raw, overlay);
  if (!raw.sky) {  // finished by the GL: hand it over (and keep the caller's buffer for the next)
    std::swap(out, raw.done);
    return;
  }
  Lap lap(impl_->profile);
  compose_frame(raw, out);
  lap(&PassTimes::aa);
}

Image FrameRenderer::render(const FrameSnapshot& s, const RenderOptions& o) {
  Image img;
  render(s, o, img);
  return img;
}

}  // namespace bs::render
