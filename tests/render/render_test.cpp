// Renderer tests on synthetic snapshots (no simulation): the projection is checked against an
// independent pinhole-camera calculation written here, rows come out top-down, the cut-away hull
// shows the pendulum an opaque hull hides, the HUD only touches its panel, the free surface is
// drawn from snapshot.free_surface, and frames are deterministic.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <set>

#include "capture/png_io.hpp"
#include "core/error.hpp"
#include "geometry/hull_surface.hpp"
#include "render/renderer.hpp"

using namespace bs;
using render::Image;

namespace {

render::FrameRenderer& renderer() {
  static render::FrameRenderer fr;
  return fr;
}

FrameSnapshot empty_scene() {
  FrameSnapshot s;
  s.hull_radius = 0.25;
  s.waves.amplitude = 0;
  s.waves.k = 1.0;
  s.waves.omega = 3.0;
  return s;
}

render::RenderOptions orbit(double az, double el, double dist, const Vec3& target, int w = 320,
                            int h = 180) {
  render::RenderOptions o;
  o.width = w;
  o.height = h;
  o.hud = false;
  o.wireframe = false;
  o.camera = render::camera_preset("orbit", 0.25);
  o.camera.azimuth_deg = az;
  o.camera.elevation_deg = el;
  o.camera.distance = dist;
  o.camera.target = target;
  o.camera.follow = false;  // a fixed point (the presets follow the hull)
  o.camera.fov_deg = 40;
  return o;
}

// Independent pinhole projection: eye = target + d (cos el cos az, cos el sin az, sin el),
// world z up (or, looking straight down, -(cos az, sin az, 0) up); pixel rows counted from the top.
Vec2 project(const render::RenderOptions& o, const Vec3& p) {
  const double az = o.camera.azimuth_deg * kPi / 180, el = o.camera.elevation_deg * kPi / 180;
  const Vec3 d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  const Vec3 eye = o.camera.target + o.camera.distance * d;
  const Vec3 f = (o.camera.target - eye).normalized();
  Vec3 up = std::abs(d.z()) > 0.999 ? Vec3(-std::cos(az), -std::sin(az), 0) : Vec3::UnitZ();
  const Vec3 r = f.cross(up).normalized();
  const Vec3 u = r.cross(f);
  const Vec3 q = p - eye;
  const double tan_half = std::tan(o.camera.fov_deg * kPi / 360);
  const double aspect = static_cast<double>(o.width) / o.height;
  const double nx = q.dot(r) / (q.dot(f) * tan_half * aspect);
  const double ny = q.dot(u) / (q.dot(f) * tan_half);
  return Vec2((nx + 1) / 2 * o.width, (1 - ny) / 2 * o.height);
}

const std::uint8_t* at(const Image& img, const Vec2& px) {
  return img.pixel(static_cast<int>(px.x()), static_cast<int>(px.y()));
}

// Every test image goes to captures/test-output/render/ for a look.
void dump(const std::string& name, const Image& img) {
  const std::string d = std::string(BUOYSCOPE_SOURCE_DIR) + "/captures/test-output/render";
  std::filesystem::create_directories(d);
  capture::write_png(d + "/" + name + ".png", img);
}

bool reddish(const std::uint8_t* p) {
  return p[0] > 2 * p[1] && p[0] > 2 * p[2] && p[0] > 60;
}

// Red somewhere within 2 pixels of px (the centre of a lit sphere may show the white highlight).
bool reddish_near(const Image& img, const Vec2& px) {
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) {
      const int x = static_cast<int>(px.x()) + dx, y = static_cast<int>(px.y()) + dy;
      if (x >= 0 && y >= 0 && x < img.width && y < img.height && reddish(img.pixel(x, y)))
        return true;
    }
  return false;
}

void add_pendulum(FrameSnapshot& s, const Vec3& pivot, const Vec3& bob) {
  s.pendulum = true;
  s.pendulum_pivot = pivot;
  s.pendulum_bob = bob;
  s.pendulum_axis = Vec3::UnitZ();
  s.pendulum_mass = 1.0;
}

// A 0.25 m hemispherical hull with its pendulum's bob at depth bob_z under the pivot (0, 0, -0.1),
// seen from straight above through the cut-away.
struct HullAndBob {
  FrameSnapshot s;
  Vec3 bob;
  render::RenderOptions o;
};
HullAndBob cutaway_hull_with_bob(double bob_z) {
  HullAndBob h{empty_scene(), Vec3(0.2 * std::cos(0.7), 0.2 * std::sin(0.7), bob_z),
               orbit(-90, 90, 2.0, Vec3::Zero())};
  h.s.hull =
      std::make_shared<SurfaceMesh>(geom::make_hemisphere_hull(0.25, 0.1, 32, 12).triangles());
  add_pendulum(h.s, Vec3(0, 0, -0.1), h.bob);
  h.o.hull_style = render::HullStyle::Cutaway;
  return h;
}
}  // namespace

TEST(Render, ProjectionMatchesPinholeModel) {
  // A red bob in the air, seen from two orbit cameras: its centre lands on the predicted pixel.
  for (auto [az, el] : {std::pair{30.0, 20.0}, std::pair{-140.0, 35.0}}) {
    FrameSnapshot s = empty_scene();
    const Vec3 bob(0.3, -0.2, 0.35);
    add_pendulum(s, Vec3(0.3, -0.2, 0.75), bob);
    s.pendulum_mass = 50.0;  // bob radius at its upper clamp, 0.3 R
    const auto o = orbit(az, el, 2.0, Vec3(0, 0, 0.2));
    const Image img = renderer().render(s, o);
    dump("projection-" + std::to_string(static_cast<int>(az)), img);
    const Vec2 c = project(o, bob);
    ASSERT_GT(c.x(), 5);
    ASSERT_LT(c.x(), o.width - 5);
    EXPECT_TRUE(reddish_near(img, c)) << "az " << az << ": bob not at (" << c.transpose() << ")";
    // 0.25 m below the bob there is no bob.
    EXPECT_FALSE(reddish_near(img, project(o, bob + Vec3(0, 0, -0.25))));
  }
}

TEST(Render, RowsTopDownSkyAboveWater) {
  const auto o = orbit(-90, 5, 3.0, Vec3::Zero());
  const Image img = renderer().render(empty_scene(), o);
  // Top row: sky (bright, blue above red); bottom row: water (darker than the sky).
  const auto* top = img.pixel(o.width / 2, 1);
  const auto* bottom = img.pixel(o.width / 2, o.height - 2);
  EXPECT_GT(top[2], top[0]);
  EXPECT_GT(top[0] + top[1] + top[2], bottom[0] + bottom[1] + bottom[2]);
  EXPECT_EQ(top[3], 255);
}

// The far sea of a regular wave seen from a low camera (the three-quarter view of the default
// scenario's wave: A = 0.032 m at 0.9 Hz) has no thin dark lines: no pixel of the upper part of
// the frame is darker than both the pixel above and the pixel below it by more than 5 levels.
// Such lines were the back slopes of distant crests (a dashed seam: the normal's wave fade
// measured on nearly edge-on triangles, and reflections into the dark lower sky) and the last
// sub-pixel gap between the far field's end and the horizon (a dark row).
TEST(Render, FarSeaHasNoThinDarkLines) {
  FrameSnapshot s = empty_scene();
  const double w = 2 * kPi * 0.9;
  s.waves.amplitude = 0.032;
  s.waves.k = w * w / 9.80665;
  s.waves.omega = w;
  s.waves.t = 5.0;
  s.waves.components.push_back({0.032, s.waves.k, w, Vec2(1, 0), 0.0});
  s.wave_amplitude = 0.032;
  const auto o = orbit(-125, 8, 1.75, Vec3::Zero(), 1280, 720);
  const Image img = renderer().render(s, o);
  auto luma = [&](int x, int y) {
    const auto* p = img.pixel(x, y);
    return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
  };
  long dark = 0;
  for (int y = 1; y < o.height * 2 / 5; ++y)
    for (int x = 0; x < o.width; ++x)
      dark += std::min(luma(x, y - 1), luma(x, y + 1)) - luma(x, y) > 5;
  if (dark > 20) dump("far_sea_lines", img);
  EXPECT_LE(dark, 20);
}

// render.backend: an EGL renderer (surfaceless Mesa here; a GPU where EGL offers one) says
// what it runs on and draws the frames of the OSMesa one (byte for byte on the same llvmpipe,
// within the golden tolerance on a GPU).
TEST(Render, EglBackendDrawsTheSameFrames) {
  render::FrameRenderer egl(render::GlBackend::Egl);
  EXPECT_EQ(egl.context_description().rfind("EGL ", 0), 0u) << egl.context_description();
  FrameSnapshot s = empty_scene();
  add_pendulum(s, Vec3(0, 0, 0.1), Vec3(0.05, 0, -0.1));
  s.waves.amplitude = 0.02;
  s.waves.components.push_back({0.02, 3.0, 5.4, Vec2(1, 0), 0.0});
  s.wave_amplitude = 0.02;
  const auto o = orbit(-125, 12, 1.5, Vec3::Zero());
  const Image a = renderer().render(s, o), b = egl.render(s, o);
  ASSERT_EQ(a.rgba.size(), b.rgba.size());
  double sq = 0;
  for (size_t i = 0; i < a.rgba.size(); ++i) sq += std::pow(double(a.rgba[i]) - b.rgba[i], 2);
  const double rms = std::sqrt(sq / static_cast<double>(a.rgba.size()));
  const bool same_rasterizer =
      egl.context_description().find("llvmpipe") != std::string::npos &&
      renderer().context_description().find("llvmpipe") != std::string::npos;
  if (same_rasterizer)
    EXPECT_EQ(rms, 0.0);
  else
    EXPECT_LE(rms, 2.0) << egl.context_description();
}

TEST(Render, TopViewAxes) {
  // Looking straight down with azimuth -90 deg: +x to the right, +y up the image.
  FrameSnapshot s = empty_scene();
  add_pendulum(s, Vec3(0.4, 0, 0.6), Vec3(0.4, 0, 0.1));
  s.pendulum_mass = 50;
  auto o = orbit(-90, 90, 2.5, Vec3::Zero());
  Image img = renderer().render(s, o);
  const Vec2 c = project(o, Vec3(0.4, 0, 0.1));
  EXPECT_GT(c.x(), o.width / 2 + 20);
  EXPECT_TRUE(reddish_near(img, c));
  s.pendulum_pivot = Vec3(0, 0.4, 0.6);
  s.pendulum_bob = Vec3(0, 0.4, 0.1);
  img = renderer().render(s, o);
  const Vec2 c2 = project(o, Vec3(0, 0.4, 0.1));
  EXPECT_LT(c2.y(), o.height / 2 - 20);
  EXPECT_TRUE(reddish_near(img, c2));
}

TEST(Render, CutawayHullShowsPendulumOpaqueHides) {
  auto [s, bob, o] = cutaway_hull_with_bob(-0.1);
  const Image cut = renderer().render(s, o);
  o.hull_style = render::HullStyle::Opaque;
  const Image solid = renderer().render(s, o);
  const Vec2 c = project(o, bob);
  dump("cutaway", cut);
  dump("opaque", solid);
  EXPECT_TRUE(reddish_near(cut, c));
  EXPECT_FALSE(reddish_near(solid, c));
  o.hull_style = render::HullStyle::Transparent;
  const Image glass = renderer().render(s, o);
  const auto* g = at(glass, c);
  EXPECT_GT(g[0], g[2]) << "bob should tint the transparent hull red";
}

TEST(Render, WettedHullPartDistinguishable) {
  // A hull at rest in calm water seen from 25 deg above: just below the waterline the hull shows
  // its wetted (red-brown) colour through the water, just above it the light topside colour.
  FrameSnapshot s = empty_scene();
  s.hull = std::make_shared<SurfaceMesh>(geom::make_hemisphere_hull(0.25, 0.1, 32, 12).triangles());
  auto o = orbit(-90, 25, 1.6, Vec3::Zero());
  o.hull_style = render::HullStyle::Opaque;
  const Image img = renderer().render(s, o);
  dump("wetted", img);
  const auto* dry = at(img, project(o, Vec3(0, -0.25, 0.05)));
  const auto* wet = at(img, project(o, Vec3(0, -0.25, -0.04)));
  const auto* water = at(img, project(o, Vec3(0.6, -0.25, -0.04)));
  EXPECT_GT(dry[0] + dry[1] + dry[2], 400);  // light topside
  EXPECT_GT(wet[0] - wet[2], water[0] - water[2] + 15) << "wetted part not redder than water";
}

TEST(Render, HudTouchesOnlyItsPanel) {
  FrameSnapshot s = empty_scene();
  s.t = 12.5;
  s.wave_frequency_hz = 0.9;
  auto o = orbit(-125, 16, 2.0, Vec3::Zero(), 480, 270);
  const Image off = renderer().render(s, o);
  o.hud = true;
  const Image on = renderer().render(s, o);
  dump("hud-off", off);
  dump("hud-on", on);
  long changed_panel = 0, changed_elsewhere = 0;
  for (int y = 0; y < o.height; ++y)
    for (int x = 0; x < o.width; ++x) {
      const bool diff = std::memcmp(off.pixel(x, y), on.pixel(x, y), 4) != 0;
      if (x < 40 && y < 30) changed_panel += diff;
      if (x > 300 || y > 150) changed_elsewhere += diff;  // panel: about 250 x 120 pixels
    }
  EXPECT_GT(changed_panel, 200);
  EXPECT_EQ(changed_elsewhere, 0);
}

// The HUD keeps a small share of the frame at every size (its font follows the height), and
// shows the pendulum: before 2026-12-25 it covered about 40 % of a 640 x 360 frame with no
// pendulum line.
TEST(Render, HudIsASmallShareOfAnyFrame) {
  FrameSnapshot s = empty_scene();
  s.t = 12.5;
  s.wave_frequency_hz = 0.9;
  s.eta7 = 1.0;
  for (const auto& [w, h] : {std::pair{640, 360}, std::pair{1280, 720}}) {
    auto o = orbit(-125, 16, 2.0, Vec3::Zero(), w, h);
    const Image off = renderer().render(s, o);
    o.hud = true;
    const Image on = renderer().render(s, o);
    int x1 = 0, y1 = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (std::memcmp(off.pixel(x, y), on.pixel(x, y), 4) != 0) {
          x1 = std::max(x1, x);
          y1 = std::max(y1, y);
        }
    const double share = static_cast<double>(x1 + 1) * (y1 + 1) / (static_cast<double>(w) * h);
    EXPECT_GT(share, 0.03) << w << " x " << h;
    EXPECT_LT(share, 0.12) << w << " x " << h << ": the HUD box " << x1 << " x " << y1;
    // Eight lines and the pendulum's: taller than eight lines of its font.
    EXPECT_GT(y1, 9 * std::max(8, h * 13 / 540)) << "the pendulum line missing?";
  }
}

TEST(Render, FreeSurfaceDrawnFromSnapshot) {
  // A structured free-surface grid with a disturbance bump: the top view changes at the bump and
  // not far from it.
  FrameSnapshot s = empty_scene();
  auto& fs = s.free_surface;
  fs.nx = fs.ny = 41;
  for (int j = 0; j < fs.ny; ++j)
    for (int i = 0; i < fs.nx; ++i) {
      const double x = -1 + 0.05 * i, y = -1 + 0.05 * j;
      fs.nodes.emplace_back(x, y, 0.0);
      fs.sources.emplace_back(x, y, 0.05);
      fs.disturbance_eta.push_back(0.0);
      fs.disturbance_phi.push_back(0.0);
    }
  auto o = orbit(-90, 90, 3.0, Vec3::Zero());
  const Image flat = renderer().render(s, o);
  for (size_t n = 0; n < fs.nodes.size(); ++n) {
    const Vec3& p = fs.nodes[n];
    fs.disturbance_eta[n] =
        0.03 * std::exp(-(p.x() * p.x() + (p.y() - 0.4) * (p.y() - 0.4)) / 0.02);
  }
  s.wave_amplitude = 0.03;
  const Image bump = renderer().render(s, o);
  const auto* a = at(flat, project(o, Vec3(0, 0.4, 0)));
  const auto* b = at(bump, project(o, Vec3(0, 0.4, 0.03)));
  EXPECT_GT(std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]), 30);
  const auto* fa = at(flat, project(o, Vec3(-0.8, -0.6, 0)));
  const auto* fb = at(bump, project(o, Vec3(-0.8, -0.6, 0)));
  EXPECT_LE(std::abs(fa[1] - fb[1]) + std::abs(fa[2] - fb[2]), 2);
  // Wireframe on: the source mesh lines and points add light pixels.
  o.wireframe = true;
  const Image wire = renderer().render(s, o);
  long brighter = 0;
  for (size_t i = 0; i < wire.rgba.size(); i += 4) brighter += wire.rgba[i] > bump.rgba[i] + 20;
  EXPECT_GT(brighter, 500);
}

// The renderer keeps caches between frames (the uploaded hull, the far-field rings): a frame
// drawn after a different scene (another hull, the BIM source mesh, other waves, another style
// and size) is the same, pixel for pixel, as the frame drawn first.
TEST(Render, NoStateLeaksBetweenFrames) {
  FrameSnapshot s = empty_scene();
  s.hull = std::make_shared<SurfaceMesh>(geom::make_hemisphere_hull(0.25, 0.1, 32, 12).triangles());
  s.waves.amplitude = 0.03;
  s.waves.k = 3.26;
  s.waves.t = 1.3;
  add_pendulum(s, Vec3(0, 0, -0.1), Vec3(0.2, 0, -0.1));
  auto o = orbit(-125, 16, 2.0, Vec3::Zero(), 240, 136);
  o.hud = true;
  const Image first = renderer().render(s, o);
  FrameSnapshot other = s;
  other.hull =
      std::make_shared<SurfaceMesh>(geom::make_hemisphere_hull(0.4, 0.2, 8, 4).triangles());
  other.waves.amplitude = 0.08;
  other.waves.k = 1.5;
  other.waves.t = 7.0;
  other.position = Vec3(0.5, -0.3, 0.05);
  other.markers = {Vec3(1, 0, 0), Vec3(-1, 0.5, 0)};
  other.free_surface.nodes = {Vec3(-1, -1, 0), Vec3(1, -1, 0), Vec3(1, 1, 0), Vec3(-1, 1, 0)};
  other.free_surface.sources = other.free_surface.nodes;
  other.free_surface.triangles = {{0, 1, 2}, {0, 2, 3}};
  auto o2 = orbit(40, 30, 3.0, Vec3::Zero(), 320, 200);
  o2.hull_style = render::HullStyle::Transparent;
  const Image between = renderer().render(other, o2);
  EXPECT_NE(between.rgba.size(), first.rgba.size());
  const Image again = renderer().render(s, o);
  EXPECT_EQ(again.rgba, first.rgba);
}

TEST(Render, MultisamplingAndPostProcessSmoothEdges) {
  FrameSnapshot s = empty_scene();
  add_pendulum(s, Vec3(0, 0, 0.8), Vec3(0, 0, 0.3));
  s.pendulum_mass = 50;
  auto o = orbit(-90, 10, 1.5, Vec3(0, 0, 0.3));
  o.msaa = 1;
  o.fxaa = false;
  const Image hard = renderer().render(s, o);
  o.fxaa = true;
  const Image post = renderer().render(s, o);
  o.msaa = 4;
  const Image soft = renderer().render(s, o);
  o.fxaa = false;
  EXPECT_EQ(renderer().render(s, o).rgba, soft.rgba);  // with msaa > 1, fxaa does nothing
  auto colours = [](const Image& img) {
    std::set<std::uint32_t> c;
    for (int y = 0; y < img.height; ++y)
      for (int x = img.width / 2 - 30; x < img.width / 2 + 30; ++x) {
        const auto* p = img.pixel(x, y);
        c.insert(p[0] << 16 | p[1] << 8 | p[2]);
      }
    return c.size();
  };
  EXPECT_GT(colours(soft), colours(hard) + 20);
  EXPECT_GT(colours(post), colours(hard) + 20);
  // The post-process filter only touches edges: away from the pendulum the pixels stay within
  // rounding (the sky is put under the scene in the filter's pass) of the unfiltered ones.
  long same = 0, total = 0;
  for (int y = 0; y < hard.height; ++y)
    for (int x = 0; x < 40; ++x, ++total) {
      int d = 0;
      for (int c = 0; c < 4; ++c)
        d = std::max(d, std::abs(hard.pixel(x, y)[c] - post.pixel(x, y)[c]));
      same += d <= 1;
    }
  EXPECT_GT(same, total * 99 / 100);
}

TEST(Camera, PresetsAndErrors) {
  for (const auto& n : render::camera_presets()) EXPECT_NO_THROW(render::camera_preset(n, 0.25));
  EXPECT_THROW(render::camera_preset("fisheye", 0.25), InputError);
  EXPECT_TRUE(render::camera_preset("follow", 0.25).follow);
  // Follow: the view target moves with the hull.
  const auto v =
      render::make_view(render::camera_preset("follow", 0.25), Vec3(5, 1, 0), 320, 180, 0.25);
  EXPECT_NEAR(v.target.x(), 5, 1e-12);
  EXPECT_NEAR(v.target.y(), 1, 1e-12);
}

TEST(Camera, MatricesMapTargetToScreenCentre) {
  const auto c = render::camera_preset("three-quarter", 0.25);
  const auto v = render::make_view(c, Vec3::Zero(), 320, 180, 0.25);
  const Eigen::Vector4f p = v.view_proj() * Eigen::Vector4f(0, 0, 0, 1);
  EXPECT_NEAR(p.x() / p.w(), 0, 1e-6);
  EXPECT_NEAR(p.y() / p.w(), 0, 1e-6);
  // Near and far planes map to -1 and +1.
  const Eigen::Vector4f n = v.proj * Eigen::Vector4f(0, 0, -static_cast<float>(v.near_plane), 1);
  const Eigen::Vector4f f = v.proj * Eigen::Vector4f(0, 0, -static_cast<float>(v.far_plane), 1);
  EXPECT_NEAR(n.z() / n.w(), -1, 1e-5);
  EXPECT_NEAR(f.z() / f.w(), 1, 1e-4);
}

TEST(Render, OverlayDrawsEachBodyInItsTint) {
  // Two runs' bodies in one scene (the explorer's overlay), seen from above: the frame's own
  // hull at the origin tinted orange, the other run's hull 0.7 m along +x tinted blue. Each hull
  // shows its tint where it is, and without the overlay the second place is water.
  FrameSnapshot a = empty_scene();
  a.hull = std::make_shared<SurfaceMesh>(geom::make_hemisphere_hull(0.25, 0.1, 32, 12).triangles());
  FrameSnapshot b = a;
  b.position = Vec3(0.7, 0, 0);
  auto o = orbit(-90, 90, 3.0, Vec3(0.35, 0, 0), 320, 180);
  o.hull_style = render::HullStyle::Opaque;
  const Image plain = renderer().render(a, o);
  o.tint = Vec3(1.0, 0.55, 0.1);
  o.bodies.push_back({&b, Vec3(0.2, 0.55, 1.0)});
  const Image both = renderer().render(a, o);
  dump("overlay", both);
  // A deck point of each hull, off the pendulum.
  const auto* pa = at(both, project(o, Vec3(-0.15, 0.1, 0.1)));
  const auto* pb = at(both, project(o, Vec3(0.55, 0.1, 0.1)));
  const auto* pw = at(plain, project(o, Vec3(0.55, 0.1, 0.1)));
  EXPECT_GT(pa[0], pa[2] + 60) << "the frame's hull in its orange tint";
  EXPECT_GT(pb[2], pb[0] + 60) << "the second hull in its blue tint";
  const auto* qa = at(plain, project(o, Vec3(-0.15, 0.1, 0.1)));
  EXPECT_LT(std::abs(qa[0] - qa[2]), 40) << "untinted hull without the overlay";
  EXPECT_GT(std::abs(pb[0] - pw[0]) + std::abs(pb[1] - pw[1]) + std::abs(pb[2] - pw[2]), 60)
      << "no second hull without the overlay";
}

// The near field's triangles that may meet the hull are drawn with the clipping shader, the
// others without: seen from above through the cut-away, the bob under the waterline looks the
// same in calm water and with a wave whose surface crosses the hull above it (water drawn inside
// the hull would put 55 % of the water colour over it).
TEST(Render, NoWaterInsideTheCutawayHull) {
  auto [s, bob, o] = cutaway_hull_with_bob(-0.12);
  const Image calm = renderer().render(s, o);
  s.waves.amplitude = 0.04;
  s.waves.k = 3.26;
  s.waves.components = {{0.04, 3.26, 5.65, Vec2(1, 0), 0.0}};
  s.waves.t = 0.0;
  const Image wavy = renderer().render(s, o);
  dump("cutaway-wavy", wavy);
  const Vec2 c = project(o, bob);
  const auto* a = at(calm, c);
  const auto* b = at(wavy, c);
  EXPECT_TRUE(reddish_near(wavy, c));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], 12) << "channel " << k;
}

// The incident-wave near field is drawn on every 4th node where its cells stay within a tenth of
// the wavelength; the wireframe's lines are drawn by the water shader on that surface, its nodes
// as points lifted toward the eye by the chords' bound, so that they stay visible in the
// troughs, where the coarser surface lies above them (seen from above, where the water's polygon
// offset has no depth slope to work with: all 1917 nodes in the picture show; without the lift
// 49 are hidden). Against a
// grid of 47 cells (no coarser surface: 47 has no factor 2 or 4) the wireframe lights about as
// many pixels.
TEST(Render, WireframeStaysVisibleOverACoarserSurface) {
  FrameSnapshot s = empty_scene();
  s.waves.amplitude = 0.03;
  s.waves.k = 3.26;
  s.waves.components = {{0.03, 3.26, 5.65, Vec2(1, 0), 0.0}};
  s.waves.t = 0.4;
  auto o = orbit(-110, 85, 2.2, Vec3::Zero(), 480, 270);  // near-vertical: no depth slope
  Image off, on;
  auto lit_by_wire = [&](int cells) {
    o.surface_cells = cells;
    o.wireframe = false;
    off = renderer().render(s, o);
    o.wireframe = true;
    on = renderer().render(s, o);
    dump("wire-cells-" + std::to_string(cells), on);
    long n = 0;
    for (size_t i = 0; i < on.rgba.size(); i += 4) n += on.rgba[i] > off.rgba[i] + 6;
    return n;
  };
  const long fine = lit_by_wire(47), coarse = lit_by_wire(48);
  EXPECT_GT(fine, 2000);
  EXPECT_GT(coarse, fine * 9 / 10);
  EXPECT_LT(coarse, fine * 12 / 10);
  // Every node of the 48-cell grid (half width 1 m = 4 R, cell 1/24 m, centred at the origin)
  // inside the picture shows as a point brighter than the water without the wireframe.
  int nodes = 0, shown = 0;
  for (int j = 0; j <= 48; ++j)
    for (int i = 0; i <= 48; ++i) {
      const double x = -1 + i / 24.0, y = -1 + j / 24.0;
      const Vec2 px = project(o, Vec3(x, y, s.waves.elevation(x, y)));
      if (px.x() < 2 || px.y() < 2 || px.x() > o.width - 3 || px.y() > o.height - 3) continue;
      ++nodes;
      bool lit = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int xx = static_cast<int>(px.x()) + dx, yy = static_cast<int>(px.y()) + dy;
          lit = lit || on.pixel(xx, yy)[0] > off.pixel(xx, yy)[0] + 70;
        }
      shown += lit;
    }
  EXPECT_GT(nodes, 400);
  EXPECT_GE(shown, nodes * 995 / 1000) << shown << " of " << nodes << " nodes shown";
}

// The off-screen post-process runs on the CPU (render/post_process.hpp); the explorer's window
// runs the same filter as a GL pass. The two agree within rounding on a full scene (hull cut
// away, pendulum, waves to the horizon, the source mesh's wireframe and points, the HUD) and on
// a view into the sun (the sky's gradient and disc), and without the filter (fxaa off: the GL
// draws the lines into the scene and the sky in a pass of its own). Measured: mean 0.037 /
// 0.000 / 0.088 levels, worst 2 / 1 / 2. The filter's edge test is a threshold: where rounding
// puts a pixel on the other side of it, that pixel alone differs by up to ~10 levels (none here,
// 0.17 % of the pixels of the golden default-t0 off by more than 1).
TEST(Render, CpuPostProcessMatchesTheGlPass) {
  HullAndBob h = cutaway_hull_with_bob(-0.15);
  h.s.waves.amplitude = 0.02;
  h.s.waves.k = 4.0;
  h.s.waves.omega = 6.2;
  h.s.waves.t = 0.3;
  h.s.wave_amplitude = 0.02;
  auto& fs = h.s.free_surface;
  fs.nx = fs.ny = 21;
  for (int j = 0; j < fs.ny; ++j)
    for (int i = 0; i < fs.nx; ++i) {
      fs.nodes.emplace_back(-1 + 0.1 * i, -1 + 0.1 * j, 0.0);
      fs.sources.emplace_back(-1 + 0.1 * i, -1 + 0.1 * j, 0.1);
      fs.disturbance_eta.push_back(0.0);
      fs.disturbance_phi.push_back(0.0);
    }
  render::RenderOptions scene = orbit(-125, 16, 1.75, Vec3::Zero(), 480, 270);
  scene.hud = true;
  scene.wireframe = true;
  // Into the sun (azimuth -150 deg, 45 deg up): the eye below the target, looking up at it.
  render::RenderOptions sun = orbit(30, -45, 1.0, Vec3(0, 0, 5), 480, 270);
  render::RenderOptions plain = scene;  // no filter: the sky put under only
  plain.fxaa = false;
  for (const auto& [name, o] :
       {std::pair{"scene", scene}, std::pair{"sun", sun}, std::pair{"unfiltered", plain}}) {
    SCOPED_TRACE(name);
    renderer().set_cpu_post(false);
    const Image gl = renderer().render(h.s, o);
    renderer().set_cpu_post(true);
    const Image cpu = renderer().render(h.s, o);
    dump(std::string("post_process_gl_") + name, gl);
    dump(std::string("post_process_cpu_") + name, cpu);
    ASSERT_EQ(gl.rgba.size(), cpu.rgba.size());
    double sum = 0;
    int worst = 0;
    long off = 0;
    for (size_t i = 0; i < gl.rgba.size(); i += 4) {
      int d = 0;
      for (size_t c = 0; c < 3; ++c) {
        const int e = std::abs(int(gl.rgba[i + c]) - int(cpu.rgba[i + c]));
        sum += e;
        d = std::max(d, e);
      }
      worst = std::max(worst, d);
      off += d > 1;
      EXPECT_EQ(cpu.rgba[i + 3], 255);
    }
    const double px = static_cast<double>(gl.rgba.size() / 4);
    std::printf("%s: mean %.3f levels, worst %d, %.3f %% of pixels off by more than 1\n", name,
                sum / (3 * px), worst, 100.0 * static_cast<double>(off) / px);
    EXPECT_LT(sum / (3 * px), 0.15);
    EXPECT_LE(worst, 12);
    EXPECT_LT(static_cast<double>(off) / px, 0.005);
  }
}
