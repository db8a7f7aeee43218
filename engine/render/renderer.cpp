// Scene drawing from a FrameSnapshot (see renderer.hpp for the pass order).
#include "render/renderer.hpp"

#include <glad/gl.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

#include "render/gl_util.hpp"
#include "render/hud.hpp"
#include "render/hull_mesh.hpp"
#include "render/pass_timer.hpp"
#include "render/scene_target.hpp"
#include "render/shape_mesh.hpp"
#include "render/water_mesh.hpp"

namespace bs::render {

namespace {

constexpr int kWaveMore = 127;  // further wave components drawn; must match shaders/common.glsl
const Vec3 kTopside(0.80, 0.80, 0.76);
// Source-mesh wireframe lines: colour (linear) and opacity.
const Eigen::Vector4f kWireColor(0.85f, 0.93f, 1.0f, 0.20f);
const Vec3 kSunDir =
    Vec3(std::cos(45 * kDegToRad) * std::cos(-150 * kDegToRad),
         std::cos(45 * kDegToRad) * std::sin(-150 * kDegToRad), std::sin(45 * kDegToRad));

Mat4f translate_rotate(const Vec3& t, const Mat3& R) {
  Mat4f m = Mat4f::Identity();
  m.block<3, 3>(0, 0) = R.cast<float>();
  m.block<3, 1>(0, 3) = t.cast<float>();
  return m;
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
  SceneTarget scene;  // the scene's own single-sample target for the post-process anti-aliasing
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
    sphere.upload(sphere_mesh(32, 16));
    cylinder.upload(cylinder_mesh(24));
    glGenVertexArrays(1, &empty_vao);
  }
  ~Impl() { glDeleteVertexArrays(1, &empty_vao); }

  // The scene texture filtered into framebuffer fb (viewport w x h), the sky put under it in the
  // same pass (see draw_background).
  void draw_fxaa(const FrameSnapshot& s, const View& view, const Mat4f& vp, GLuint fb, int w,
                 int h) {
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    glViewport(0, 0, w, h);
    const GlStateScope state({.blend = Blend::Off, .depth_test = false});
    set_common(fxaa, s, view, false);
    fxaa.set("u_inv_view_proj", Mat4f(vp.inverse()));
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, scene.color());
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

  // The far field from the near field's boundary loop (see far_field), rebuilt only when its
  // inputs changed.
  void update_far_field(const std::vector<Vec2>& loop, const Vec2& centre, double fade_end,
                        size_t max_points, double wavelength) {
    std::vector<float> key;
    for (const auto& q : loop) {
      key.push_back(static_cast<float>(q.x()));
      key.push_back(static_cast<float>(q.y()));
    }
    key.insert(key.end(), {static_cast<float>(fade_end), static_cast<float>(max_points),
                           static_cast<float>(wavelength)});
    if (key == far_key) return;
    far_key = key;
    const FarField ff = far_field(loop, centre, fade_end, max_points, wavelength);
    far_flat_first = ff.flat_first;
    far.upload(ff.v, ff.idx);
  }

  // Near field (snapshot free surface or incident grid) with its wireframe and points, and the
  // far field from the near field's boundary outward; returns the near field's centre.
  Vec2 build_surface(const FrameSnapshot& s, const RenderOptions& o, double fade_end) {
    const double R = s.hull_radius > 0 ? s.hull_radius : 0.25;
    NearField nf =
        !s.free_surface.nodes.empty()
            ? near_from_free_surface(s.free_surface, R)
            : near_from_incident(s.waves, s.position, o.surface_half_width, o.surface_cells, R);
    if (s.hull) split_at_hull(nf, s.position, profile.bound);  // no hull: nothing is clipped
    near_clip = nf.idx_clip;
    wire_clip = nf.line_clip;
    grid = nf.grid;
    near.upload(nf.v, nf.idx);
    wire.upload(nf.lines);
    nodes.upload(nf.pts);
    sources.upload(nf.src);
    update_far_field(nf.loop, nf.centre, fade_end,
                     std::max(nf.loop.size(), static_cast<size_t>(nf.loop_points)), fade_end / 4);
    line_lift = nf.line_lift;
    return nf.centre;
  }

  // Sky and deep-sea background (one full-screen triangle, no depth), put under what was drawn:
  // the scene's alpha is its coverage (clear 0, "over" blending accumulates it), so adding the
  // sky weighted by 1 - alpha gives the same picture as drawing the sky first.
  void draw_background(const FrameSnapshot& s, const View& view, const Mat4f& vp) {
    const GlStateScope state({.blend = Blend::Under, .depth_test = false});
    set_common(sky, s, view, false);
    sky.set("u_inv_view_proj", Mat4f(vp.inverse()));
    glBindVertexArray(empty_vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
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
      const GlStateScope state({.blend = Blend::Over, .depth_write = false, .cull_face = true});
      glCullFace(GL_FRONT);
      draw_lit(hull, model, topside, alpha, 32.0f);
      glCullFace(GL_BACK);
      draw_lit(hull, model, topside, alpha, 32.0f);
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
    if (o.hull_style == HullStyle::Transparent) {
      hull_pass(s, 1, 0.38f);
      return;
    }
    if (o.hull_style == HullStyle::Cutaway) {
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
    const GlStateScope state({.blend = Blend::Over, .polygon_offset = true});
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
    lap(&PassTimes::water_far);
  }

  // Source mesh: wireframe, nodes and source points (blended, no depth writes).
  // Single-sampled (smooth): point edges drawn with their coverage. (Lines with theirs,
  // GL_LINE_SMOOTH, cost llvmpipe three times the plain lines: measured, not used.)
  void draw_source_mesh(const FrameSnapshot& s, const View& view, const Mat4f& vp, int h,
                        bool smooth) {
    const GlStateScope state(
        {.blend = Blend::Over, .depth_write = false, .program_point_size = true});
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
  }

  // Where this frame is drawn and how (draw's passes share it).
  struct Frame {
    GLuint target_fb = 0;  // the framebuffer bound by the caller: the frame ends there
    bool single = true;    // single-sampled: the target and the options (o.msaa)
    bool post_aa = false;  // the scene into the scene target, for the post-process
    Mat4f vp = Mat4f::Identity();
    double R = 0.25;  // hull radius
  };

  void draw(const FrameSnapshot& s, const View& view, const RenderOptions& o, int w, int h) {
    update_hull(s);
    GLint target_fb = 0, target_samples = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target_fb);
    glGetIntegerv(GL_SAMPLES, &target_samples);
    Frame f;
    f.target_fb = static_cast<GLuint>(target_fb);
    // The scene goes into the renderer's own texture for the post-process: the GL pass (fxaa) or
    // the caller's CPU (post_on_cpu: with or without the filter), single-sampled only.
    f.single = o.msaa <= 1 && target_samples <= 1;
    f.post_aa = f.single && (o.fxaa || post_on_cpu);
    f.vp = view.view_proj();
    f.R = s.hull_radius > 0 ? s.hull_radius : 0.25;
    if (f.post_aa) scene.bind(w, h, f.target_fb);
    // The state every frame starts from (the passes set theirs for their scope).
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
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    draw_scene(s, view, o, f, h, lap);
    glDisable(GL_DEPTH_TEST);  // from here on: the picture composed, the overlay over it
    post = {};
    if (f.post_aa) {
      finish_post(s, view, o, f, w, h, lap);
    } else {
      draw_background(s, view, f.vp);
      lap(&PassTimes::sky);
    }
    topside = kTopside;
    if (o.hud) draw_hud(s, w, h);
    lap(&PassTimes::hud);
    if (profile_times) ++profile_times->frames;
  }

  // The 3-D scene, depth-tested: the bodies (this frame's and the overlay's), the water, the
  // source mesh (unless the post-process comes first) and the dry parts of transparent hulls.
  void draw_scene(const FrameSnapshot& s, const View& view, const RenderOptions& o, const Frame& f,
                  int h, Lap& lap) {
    const bool transparent = o.hull_style == HullStyle::Transparent;
    topside = o.tint.value_or(kTopside);
    const Vec3 bob = o.tint ? Vec3(0.75 * *o.tint) : Vec3(0.80, 0.10, 0.06);
    if (transparent) {  // its wetted part is blended over the pendulum
      draw_pendulum_and_markers(s, view, f.vp, f.R, bob);
      draw_hull(s, view, o);
    } else {  // opaque first: the pendulum's hidden pixels then fail the depth test unshaded
      begin_lit(s, view, f.vp);
      draw_hull(s, view, o);
      draw_pendulum_and_markers(s, view, f.vp, f.R, bob);
    }
    draw_bodies(view, o, f.vp, f.R, 0);
    update_hull(s);
    topside = o.tint.value_or(kTopside);
    lap(&PassTimes::bodies);
    draw_water(s, view, o, f.vp, f.R, lap);
    if (o.wireframe && !f.post_aa) draw_source_mesh(s, view, f.vp, h, f.single);
    lap(&PassTimes::wireframe);
    if (transparent) {
      begin_lit(s, view, f.vp);
      hull_pass(s, 2, 0.38f);
      draw_bodies(view, o, f.vp, f.R, 2);
      update_hull(s);
    }
    lap(&PassTimes::bodies);
  }

  // The scene target into the caller's framebuffer: filtered by the GL pass, or left to the
  // caller's CPU (pending_post) with the framebuffer cleared for the overlay; then the source
  // mesh over the filtered picture (it would blur the lines), tested against the scene's depth.
  void finish_post(const FrameSnapshot& s, const View& view, const RenderOptions& o, const Frame& f,
                   int w, int h, Lap& lap) {
    if (post_on_cpu) {  // the post-process is the caller's (compose_frame): overlay over nothing
      glBindFramebuffer(GL_FRAMEBUFFER, f.target_fb);
      glViewport(0, 0, w, h);
      glClearColor(0, 0, 0, 0);
      glClear(GL_COLOR_BUFFER_BIT);
      post.pending = true;
      post.filter = o.fxaa;
      post.sky_rays = sky_rays(view.view, view.proj);
    } else {
      draw_fxaa(s, view, f.vp, f.target_fb, w, h);
    }
    lap(&PassTimes::aa);
    if (!o.wireframe) return;
    if (scene.own_depth()) {  // the target's depth is not shared: copy the scene's
      glBindFramebuffer(GL_READ_FRAMEBUFFER, scene.framebuffer());
      glBindFramebuffer(GL_DRAW_FRAMEBUFFER, f.target_fb);
      glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, f.target_fb);
    {
      const GlStateScope state({.depth_test = true});
      glDepthFunc(GL_LEQUAL);
      draw_source_mesh(s, view, f.vp, h, true);
    }
    if (wire.vertex_count() + nodes.vertex_count() + sources.vertex_count() > 0)
      post.overlay_rows = {0, h};
    lap(&PassTimes::wireframe);
  }

  // The HUD over the frame; the rows it drew on join the overlay's.
  void draw_hud(const FrameSnapshot& s, int w, int h) {
    if (!hud) hud = std::make_unique<Hud>();
    const auto rows = hud->draw(s, w, h);
    auto& r = post.overlay_rows;
    if (rows.second > rows.first)
      r = r.second > r.first
              ? std::pair{std::min(rows.first, r.first), std::max(rows.second, r.second)}
              : rows;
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
  const SceneTarget& t = impl_->scene;
  rgba.resize(static_cast<size_t>(t.width()) * t.height() * 4);
  read_rows(t.framebuffer(), t.width(), 0, t.height(), rgba.data());
}

Vec3 Renderer::sun_dir() {
  return kSunDir;
}

}  // namespace bs::render
