// The CPU post-process of off-screen frames (see post_process.hpp). The sky and the filter mirror
// shaders/common.glsl (sky_color, finish) and shaders/fxaa.frag step by step, in single precision
// like the GL; Render.CpuPostProcessMatchesTheGlPass keeps the two together.
#include "render/post_process.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstring>

namespace bs::render {

static_assert(std::endian::native == std::endian::little, "pixels are read as little-endian words");

namespace {

// shaders/common.glsl's constants.
const Vec3f kSun = Vec3f(1.0f, 0.93f, 0.82f) * 2.6f;
const Vec3f kHorizon(0.62f, 0.72f, 0.82f);
const Vec3f kZenith(0.12f, 0.30f, 0.62f);
const Vec3f kDeep(0.012f, 0.05f, 0.10f);

float smoothstep(float e0, float e1, float x) {
  const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

Vec3f mix(const Vec3f& a, const Vec3f& b, float t) {
  return a + (b - a) * t;
}

// sky_color(dir) then finish(c, 1).rgb of shaders/common.glsl.
Vec3f finished_sky(const Vec3f& dir, const Vec3f& sun) {
  const float r = std::sqrt(std::abs(dir.z()));
  Vec3f c = dir.z() >= 0.0f
                ? mix(kHorizon, kZenith, r)
                : mix(kHorizon, kDeep, std::sqrt(r) * smoothstep(0.0f, 0.01f, -dir.z()));
  const float s = std::max(dir.dot(sun), 0.0f);
  const float s4 = (s * s) * (s * s);
  c += kSun * (0.9f * smoothstep(0.9990f, 0.9997f, s) + 0.05f * s4 * s4 * s4);
  Vec3f out;
  for (int i = 0; i < 3; ++i) {
    const float mapped = c[i] / (1.0f + 0.25f * c[i]);
    out[i] = std::sqrt(std::clamp(mapped, 0.0f, 1.0f));
  }
  return out;
}

// One row of RGBA8 as planar floats in [0, 1] with its luma, padded by one pixel each side
// (copies of the edge pixels: the GL filter clamps its taps to the image).
struct PlanarRow {
  std::vector<float> buf;  // r, g, b, a, l: 5 planes of w + 2
  size_t n = 0;
  void resize(int w) {
    n = static_cast<size_t>(w) + 2;
    buf.assign(5 * n, 0.0f);
  }
  // Plane i (0 r, 1 g, 2 b, 3 a, 4 luma) at pixel 0 (index -1 and w are the padding).
  const float* plane(int i) const { return buf.data() + static_cast<size_t>(i) * n + 1; }
  void load(const std::uint8_t* src, int w);
};

// A pixel as one little-endian word (R in the low byte): shifts and masks vectorize.
__attribute__((target_clones("avx2", "default"))) void unpack_row(
    const std::uint8_t* __restrict src, int w, float* __restrict r, float* __restrict g,
    float* __restrict b, float* __restrict a, float* __restrict l) {
  constexpr float k = 1.0f / 255.0f;
  for (int x = 0; x < w; ++x) {
    std::uint32_t v;
    std::memcpy(&v, src + 4 * x, 4);
    r[x] = k * static_cast<float>(static_cast<int>(v & 255u));
    g[x] = k * static_cast<float>(static_cast<int>((v >> 8) & 255u));
    b[x] = k * static_cast<float>(static_cast<int>((v >> 16) & 255u));
    a[x] = k * static_cast<float>(static_cast<int>(v >> 24));
  }
  for (int x = 0; x < w; ++x) l[x] = 0.299f * r[x] + 0.587f * g[x] + 0.114f * b[x];
}

void PlanarRow::load(const std::uint8_t* src, int w) {
  float* p[5];
  for (int i = 0; i < 5; ++i) p[i] = buf.data() + static_cast<size_t>(i) * n + 1;
  unpack_row(src, w, p[0], p[1], p[2], p[3], p[4]);
  for (float* q : p) {
    q[-1] = q[0];
    q[w] = q[w - 1];
  }
}

// min / max as the SIMD instructions do them (std::fmin's NaN rules keep loops scalar).
inline float lesser(float a, float b) {
  return a < b ? a : b;
}
inline float greater(float a, float b) {
  return a > b ? a : b;
}

// fxaa.frag's choices for one row from the luma and alpha planes of the scene's rows at (c),
// above (n) and below (s) this one and the sky's luma k: wa = 1 where the taps along x (east +
// west) are averaged, 0 along y; we = 1 at an edge pixel (filtered), 0 where it passes unchanged.
// Plain pointers, selections as arithmetic: the compiler vectorizes it.
__attribute__((target_clones("avx2", "default"))) void edge_row(
    const float* __restrict cl, const float* __restrict ca, const float* __restrict nl,
    const float* __restrict na, const float* __restrict sl, const float* __restrict sa,
    const float* __restrict kl, int w, float* __restrict wa, float* __restrict we) {
  for (int x = 0; x < w; ++x) {
    // Every tap gets this pixel's sky under it (as at() in fxaa.frag).
    const float lm = cl[x] + (1.0f - ca[x]) * kl[x];
    const float ln = nl[x] + (1.0f - na[x]) * kl[x];
    const float ls = sl[x] + (1.0f - sa[x]) * kl[x];
    const float le = cl[x + 1] + (1.0f - ca[x + 1]) * kl[x];
    const float lw = cl[x - 1] + (1.0f - ca[x - 1]) * kl[x];
    const float lo = lesser(lm, lesser(lesser(ln, ls), lesser(le, lw)));
    const float hi = greater(lm, greater(greater(ln, ls), greater(le, lw)));
    wa[x] = std::fabs(ln - ls) >= std::fabs(le - lw) ? 1.0f : 0.0f;
    we[x] = hi - lo >= greater(0.05f, 0.12f * hi) ? 1.0f : 0.0f;
  }
}

// One colour plane of fxaa.frag's result: the pixel with the sky under it (m), or at an edge
// half of it and a quarter of each tap along the edge.
__attribute__((target_clones("avx2", "default"))) void blend_row(
    const float* __restrict cc, const float* __restrict ca, const float* __restrict nc,
    const float* __restrict na, const float* __restrict sc, const float* __restrict sa,
    const float* __restrict kc, const float* __restrict wa, const float* __restrict we, int w,
    float* __restrict o) {
  for (int x = 0; x < w; ++x) {
    const float m = cc[x] + (1.0f - ca[x]) * kc[x];
    const float ew = cc[x + 1] + cc[x - 1] + (2.0f - ca[x + 1] - ca[x - 1]) * kc[x];
    const float ns = nc[x] + sc[x] + (2.0f - na[x] - sa[x]) * kc[x];
    const float a = 0.5f * m + 0.25f * (ns + wa[x] * (ew - ns));
    o[x] = m + we[x] * (a - m);
  }
}

// fxaa.frag for one row: the scene's rows below (s), at (c) and above (n) this one and the sky
// behind the row (SkyImage::planes of the row), into out (planes r, g, b of w each); wa, we:
// scratch of w each.
void filter_row(const PlanarRow& s, const PlanarRow& c, const PlanarRow& n, const float* sky, int w,
                float* wa, float* we, float* out) {
  const size_t sw = static_cast<size_t>(w);
  edge_row(c.plane(4), c.plane(3), n.plane(4), n.plane(3), s.plane(4), s.plane(3), sky + 3 * sw, w,
           wa, we);
  for (size_t i = 0; i < 3; ++i)
    blend_row(c.plane(static_cast<int>(i)), c.plane(3), n.plane(static_cast<int>(i)), n.plane(3),
              s.plane(static_cast<int>(i)), s.plane(3), sky + i * sw, wa, we, w, out + i * sw);
}

// The sky put under the row, no filter.
void sky_under_row(const PlanarRow& c, const float* sky, int w, float* __restrict out) {
  const float* __restrict ca = c.plane(3);
  for (int i = 0; i < 3; ++i) {
    const float* __restrict cc = c.plane(i);
    const float* __restrict kc = sky + static_cast<size_t>(i) * static_cast<size_t>(w);
    float* __restrict o = out + static_cast<size_t>(i) * static_cast<size_t>(w);
    for (int x = 0; x < w; ++x) o[x] = cc[x] + (1.0f - ca[x]) * kc[x];
  }
}

// The overlay (premultiplied; planes of o) over the row's colour planes rgb.
__attribute__((target_clones("avx2", "default"))) void over_row(const PlanarRow& o, int w,
                                                                float* __restrict rgb) {
  const float* __restrict oa = o.plane(3);
  for (int i = 0; i < 3; ++i) {
    const float* __restrict oc = o.plane(i);
    float* __restrict r = rgb + static_cast<size_t>(i) * static_cast<size_t>(w);
    for (int x = 0; x < w; ++x) r[x] = oc[x] + (1.0f - oa[x]) * r[x];
  }
}

// To 8 bits as a UNORM8 render target stores a colour (clamped, rounded to nearest).
std::uint32_t to_level(float v) {
  return static_cast<std::uint32_t>(
      static_cast<int>(lesser(greater(v, 0.0f), 1.0f) * 255.0f + 0.5f));
}

// Colour planes (r, g, b of w each) to RGBA8 words, alpha 255.
__attribute__((target_clones("avx2", "default"))) void pack_row(const float* __restrict rgb, int w,
                                                                std::uint8_t* __restrict dst) {
  const float* __restrict r = rgb;
  const float* __restrict g = r + w;
  const float* __restrict b = g + w;
  for (int x = 0; x < w; ++x) {
    const std::uint32_t v =
        to_level(r[x]) | to_level(g[x]) << 8 | to_level(b[x]) << 16 | 255u << 24;
    std::memcpy(dst + 4 * x, &v, 4);
  }
}

}  // namespace

Mat4f sky_rays(const Mat4f& view, const Mat4f& proj) {
  Mat4f v = view;
  v.block<3, 1>(0, 3).setZero();
  return (proj * v).inverse();
}

bool sky_fits(const SkyImage& sky, const Mat4f& rays, int width, int height, const Vec3& sun_dir) {
  return sky.width == width && sky.height == height && sky.rays == rays && sky.sun_dir == sun_dir;
}

std::shared_ptr<const SkyImage> make_sky_image(const Mat4f& rays, int width, int height,
                                               const Vec3& sun_dir) {
  auto sky = std::make_shared<SkyImage>();
  sky->width = width;
  sky->height = height;
  sky->rays = rays;
  sky->sun_dir = sun_dir;
  const size_t sw = static_cast<size_t>(width);
  sky->planes.resize(sw * static_cast<size_t>(height) * 4);
  // sky.vert: the ray through each corner of the full-screen triangle, interpolated linearly.
  auto corner = [&](float x, float y) {
    const Eigen::Vector4f a = rays * Eigen::Vector4f(x, y, -1, 1);
    const Eigen::Vector4f b = rays * Eigen::Vector4f(x, y, 1, 1);
    return Vec3f(b.head<3>() / b.w() - a.head<3>() / a.w());
  };
  const Vec3f r0 = corner(-1, -1), r1 = corner(3, -1), r2 = corner(-1, 3);
  const Vec3f sun = sun_dir.cast<float>();
  for (int y = 0; y < height; ++y) {
    const float ly = (2.0f * (static_cast<float>(y) + 0.5f) / static_cast<float>(height)) / 4.0f;
    for (int x = 0; x < width; ++x) {
      const float lx = (2.0f * (static_cast<float>(x) + 0.5f) / static_cast<float>(width)) / 4.0f;
      const Vec3f ray = r0 + lx * (r1 - r0) + ly * (r2 - r0);
      const Vec3f c = finished_sky(ray.normalized(), sun);
      float* p = sky->planes.data() + 4 * sw * static_cast<size_t>(y) + static_cast<size_t>(x);
      for (size_t i = 0; i < 3; ++i) p[i * sw] = c[static_cast<int>(i)];
      p[3 * sw] = 0.299f * c.x() + 0.587f * c.y() + 0.114f * c.z();
    }
  }
  return sky;
}

void compose_frame(const RawFrame& raw, Image& out) {
  if (!raw.sky) {
    out = raw.done;
    return;
  }
  const int w = raw.width, h = raw.height;
  if (out.width != w || out.height != h) out = Image(w, h);
  const size_t stride = static_cast<size_t>(w) * 4;
  const std::uint8_t* scene = raw.scene.data();
  const int over_first = raw.overlay_first_row;
  const int over_end = over_first + static_cast<int>(raw.overlay.size() / stride);
  PlanarRow rows[3], overlay;
  for (auto& r : rows) r.resize(w);
  overlay.resize(w);
  const size_t sw = static_cast<size_t>(w);
  std::vector<float> res(3 * sw), scratch(2 * sw);
  // rows[(y + 3) % 3] holds scene row y (a ring of three: below, at, above).
  auto slot = [](int y) { return (y + 3) % 3; };
  rows[slot(0)].load(scene, w);
  if (h > 1) rows[slot(1)].load(scene + stride, w);
  for (int y = 0; y < h; ++y) {
    const PlanarRow& c = rows[slot(y)];
    const PlanarRow& s = y > 0 ? rows[slot(y - 1)] : c;
    if (y + 1 < h && y > 0) rows[slot(y + 1)].load(scene + stride * (y + 1), w);
    const PlanarRow& n = y + 1 < h ? rows[slot(y + 1)] : c;
    const float* sky = raw.sky->planes.data() + 4 * sw * static_cast<size_t>(y);
    if (raw.filter)
      filter_row(s, c, n, sky, w, scratch.data(), scratch.data() + w, res.data());
    else
      sky_under_row(c, sky, w, res.data());
    if (y >= over_first && y < over_end) {
      overlay.load(raw.overlay.data() + stride * static_cast<size_t>(y - over_first), w);
      over_row(overlay, w, res.data());
    }
    pack_row(res.data(), w, out.rgba.data() + stride * static_cast<size_t>(h - 1 - y));
  }
}

}  // namespace bs::render
