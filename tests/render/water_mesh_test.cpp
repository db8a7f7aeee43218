// The water's vertex arrays (render/water_mesh.cpp), no GL: the incident near field's counts,
// index range, the square it covers (its triangles tile it exactly, nodes at the waves), unit
// normals and its boundary loop; the free-surface mesh's triangles, edges and loop; the split at
// the hull keeps every triangle and segment once and puts exactly those near the hull first; the
// far field tiles the ring between the loop and the horizon without gaps or overlaps.
#include "render/water_mesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

using namespace bs;
using namespace bs::render;

namespace {

Vec3 at(const std::vector<float>& v, size_t i, size_t stride) {
  return Vec3(v[i * stride], v[i * stride + 1], v[i * stride + 2]);
}

// Signed area (seen from above) of triangle t of indices idx into v.
double signed_area(const std::vector<float>& v, const std::vector<unsigned>& idx, size_t t) {
  const Vec3 a = at(v, idx[t], kWaterStride), b = at(v, idx[t + 1], kWaterStride),
             c = at(v, idx[t + 2], kWaterStride);
  return 0.5 * ((b - a).head<2>().x() * (c - a).head<2>().y() -
                (b - a).head<2>().y() * (c - a).head<2>().x());
}

double polygon_area(const std::vector<Vec2>& p) {
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec2& q = p[i];
    const Vec2& r = p[(i + 1) % p.size()];
    a += q.x() * r.y() - q.y() * r.x();
  }
  return 0.5 * a;
}

void expect_indices_in_range(const std::vector<unsigned>& idx, size_t vertices) {
  ASSERT_EQ(idx.size() % 3, 0u);
  for (unsigned i : idx) ASSERT_LT(i, vertices);
}

void expect_unit_normals(const std::vector<float>& v) {
  for (size_t i = 0; i < v.size() / kWaterStride; ++i) {
    const Vec3 n(v[i * kWaterStride + 3], v[i * kWaterStride + 4], v[i * kWaterStride + 5]);
    ASSERT_NEAR(n.norm(), 1.0, 1e-6) << "vertex " << i;
    ASSERT_GT(n.z(), 0) << "vertex " << i;
  }
}

WaveDescriptor regular_wave(double amplitude, double k) {
  WaveDescriptor w;
  WaveDescriptor::Component c;
  c.amplitude = amplitude;
  c.k = k;
  c.omega = std::sqrt(9.81 * k);
  c.direction = Vec2(std::cos(0.3), std::sin(0.3));
  w.components = {c};
  w.amplitude = amplitude;
  w.k = k;
  w.omega = c.omega;
  w.t = 1.7;
  return w;
}

// Triangles as sorted index triples, with their counts.
std::map<std::array<unsigned, 3>, int> triangle_set(const std::vector<unsigned>& idx) {
  std::map<std::array<unsigned, 3>, int> s;
  for (size_t t = 0; t + 2 < idx.size(); t += 3) {
    std::array<unsigned, 3> k{idx[t], idx[t + 1], idx[t + 2]};
    std::sort(k.begin(), k.end());
    ++s[k];
  }
  return s;
}

}  // namespace

TEST(WaterMesh, IncidentGridCoversTheSquareAroundTheHull) {
  // A long wave (10 m) over a 4 m square of 48 cells: the surface on every 4th node.
  const WaveDescriptor w = regular_wave(0.05, 2 * kPi / 10.0);
  const Vec3 pos(0.37, -0.21, 0.1);
  const double L = 2.0, h = 2 * L / 48;
  const NearField nf = near_from_incident(w, pos, L, 48, 0.25);
  const size_t nk = 48 / 4 + 1;
  ASSERT_EQ(nf.v.size(), nk * nk * kWaterStride);
  ASSERT_EQ(nf.idx.size(), (nk - 1) * (nk - 1) * 6);
  expect_indices_in_range(nf.idx, nk * nk);
  expect_unit_normals(nf.v);
  EXPECT_EQ(nf.pts.size(), 49u * 49u * 3u);  // every node of the grid, as a point
  // Centred on the hull, snapped to the cell size; the square [centre - L, centre + L]^2.
  EXPECT_LE(std::abs(nf.centre.x() - pos.x()), 0.5 * h + 1e-12);
  EXPECT_LE(std::abs(nf.centre.y() - pos.y()), 0.5 * h + 1e-12);
  EXPECT_NEAR(std::remainder(nf.centre.x(), h), 0, 1e-12);
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (size_t i = 0; i < nk * nk; ++i) {
    const Vec3 p = at(nf.v, i, kWaterStride);
    x0 = std::min(x0, p.x());
    x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y());
    y1 = std::max(y1, p.y());
    // On the incident wave, the elevation attribute its height.
    EXPECT_NEAR(p.z(), w.elevation(p.x(), p.y()), 1e-6);
    EXPECT_EQ(nf.v[i * kWaterStride + 6], static_cast<float>(p.z()));
  }
  EXPECT_NEAR(x0, nf.centre.x() - L, 1e-6);
  EXPECT_NEAR(x1, nf.centre.x() + L, 1e-6);
  EXPECT_NEAR(y0, nf.centre.y() - L, 1e-6);
  EXPECT_NEAR(y1, nf.centre.y() + L, 1e-6);
  // The triangles tile the square: no fold (one orientation), no gap (their areas add up).
  double sum = 0, sum_abs = 0;
  for (size_t t = 0; t < nf.idx.size(); t += 3) {
    const double a = signed_area(nf.v, nf.idx, t);
    EXPECT_GT(a, 0) << "triangle " << t / 3;
    sum += a;
    sum_abs += std::abs(a);
  }
  EXPECT_NEAR(sum, 4 * L * L, 1e-4);
  EXPECT_NEAR(sum_abs, sum, 1e-9);
  // The boundary loop: counter-clockwise around the same square, each point on its edge.
  ASSERT_EQ(nf.loop.size(), 4u * 12u);
  EXPECT_EQ(nf.loop_points, 4 * 48);
  EXPECT_NEAR(polygon_area(nf.loop), 4 * L * L, 1e-4);
  for (const Vec2& q : nf.loop) {
    const double dx = std::abs(q.x() - nf.centre.x()), dy = std::abs(q.y() - nf.centre.y());
    EXPECT_NEAR(std::max(dx, dy), L, 1e-6);
  }
  // Coarser surface than the wireframe: lifted by the chord bound, the grid drawn by the shader.
  EXPECT_GT(nf.line_lift, 0);
  EXPECT_NEAR(nf.grid.z(), h, 1e-12);
  EXPECT_NEAR(nf.grid.x(), nf.centre.x() - L, 1e-12);
  EXPECT_NEAR(nf.wavelength, 10.0, 1e-9);
}

TEST(WaterMesh, IncidentGridOfShortWavesUsesEveryNode) {
  // Waves of 0.5 m on cells of 1/12 m: no coarsening, no lift; the half width by default is
  // max(4 R, wavelength / 2).
  const WaveDescriptor w = regular_wave(0.01, 2 * kPi / 0.5);
  const NearField nf = near_from_incident(w, Vec3::Zero(), 0, 12, 0.25);
  EXPECT_EQ(nf.v.size(), 13u * 13u * kWaterStride);
  EXPECT_EQ(nf.idx.size(), 12u * 12u * 6u);
  expect_indices_in_range(nf.idx, 13 * 13);
  expect_unit_normals(nf.v);
  EXPECT_EQ(nf.line_lift, 0);
  EXPECT_EQ(nf.loop.size(), 4u * 12u);
  EXPECT_NEAR(polygon_area(nf.loop), 4.0 * 1.0 * 1.0, 1e-9);  // L = 4 R = 1 m
}

TEST(WaterMesh, FreeSurfaceGridTrianglesEdgesAndLoop) {
  FreeSurfaceSnapshot fs;
  fs.nx = 5;
  fs.ny = 4;
  for (int j = 0; j < fs.ny; ++j)
    for (int i = 0; i < fs.nx; ++i) {
      fs.nodes.push_back(Vec3(-1.0 + 0.5 * i, -0.75 + 0.5 * j, 0));
      fs.disturbance_eta.push_back(0.01 * i - 0.02 * j);
      fs.sources.push_back(fs.nodes.back() + Vec3(0, 0, 0.3));
    }
  const NearField nf = near_from_free_surface(fs, 0.25);
  const size_t n = 20;
  ASSERT_EQ(nf.v.size(), n * kWaterStride);
  ASSERT_EQ(nf.idx.size(), 2u * 4u * 3u * 3u);  // two triangles per cell
  expect_indices_in_range(nf.idx, n);
  expect_unit_normals(nf.v);
  for (size_t i = 0; i < n; ++i)  // lifted by the disturbance
    EXPECT_NEAR(at(nf.v, i, kWaterStride).z(), fs.disturbance_eta[i], 1e-7);
  // Each edge once: 4 x 4 along x, 5 x 3 along y, 4 x 3 diagonals.
  EXPECT_EQ(nf.lines.size(), (16u + 15u + 12u) * 2u * 3u);
  EXPECT_EQ(nf.pts.size(), n * 3);
  EXPECT_EQ(nf.src.size(), n * 3);
  // The loop around the nodes' rectangle, counter-clockwise.
  EXPECT_NEAR(nf.centre.x(), 0, 1e-12);
  EXPECT_NEAR(nf.centre.y(), 0, 1e-12);
  EXPECT_EQ(nf.loop.size(), 256u);
  EXPECT_NEAR(polygon_area(nf.loop), 2.0 * 1.5, 1e-9);
}

TEST(WaterMesh, SplitAtHullKeepsEveryTriangleOnceNearOnesFirst) {
  const WaveDescriptor w = regular_wave(0.05, 2 * kPi / 0.5);
  NearField nf = near_from_incident(w, Vec3(0.1, 0, 0), 2.0, 24, 0.25);
  const NearField before = nf;
  const Vec3 centre(0.1, 0, 0);
  const double bound = 0.3;
  split_at_hull(nf, centre, bound);
  // The same triangles (each once) and the same segments, reordered.
  ASSERT_EQ(nf.idx.size(), before.idx.size());
  EXPECT_EQ(triangle_set(nf.idx), triangle_set(before.idx));
  ASSERT_EQ(nf.lines.size(), before.lines.size());
  std::multiset<std::array<float, 6>> a, b;
  for (size_t i = 0; i + 5 < nf.lines.size(); i += 6) {
    std::array<float, 6> s, t;
    std::copy_n(&nf.lines[i], 6, s.begin());
    std::copy_n(&before.lines[i], 6, t.begin());
    a.insert(s);
    b.insert(t);
  }
  EXPECT_EQ(a, b);
  // The leading part holds exactly the triangles within reach of the hull.
  ASSERT_EQ(nf.idx_clip % 3, 0);
  ASSERT_GT(nf.idx_clip, 0);
  ASSERT_LT(nf.idx_clip, static_cast<int>(nf.idx.size()));
  for (size_t t = 0; t < nf.idx.size(); t += 3) {
    double edge = 0, d = 1e300;
    for (int k = 0; k < 3; ++k) {
      const Vec3 p = at(nf.v, nf.idx[t + k], kWaterStride);
      const Vec3 q = at(nf.v, nf.idx[t + (k + 1) % 3], kWaterStride);
      edge = std::max(edge, (p - q).norm());
      d = std::min(d, (p - centre).norm());
    }
    EXPECT_EQ(static_cast<int>(t) < nf.idx_clip, d <= bound + edge) << "triangle " << t / 3;
  }
  ASSERT_EQ(nf.line_clip % 2, 0);
  for (size_t i = 0; i + 1 < nf.lines.size() / 3; i += 2) {
    const Vec3 p = at(nf.lines, i, 3), q = at(nf.lines, i + 1, 3);
    const double d = std::min((p - centre).norm(), (q - centre).norm());
    EXPECT_EQ(static_cast<int>(i) < nf.line_clip, d <= bound + (p - q).norm()) << "segment " << i;
  }
}

TEST(WaterMesh, FarFieldTilesTheRingToTheHorizon) {
  const WaveDescriptor w = regular_wave(0.05, 2 * kPi / 10.0);
  const double L = 2.0;
  const NearField nf = near_from_incident(w, Vec3::Zero(), L, 48, 0.25);
  const double fade_end = 40.0;
  const FarField ff = far_field(nf.loop, nf.centre, fade_end,
                                std::max(nf.loop.size(), size_t(nf.loop_points)), fade_end / 4);
  const size_t nv = ff.v.size() / kWaterStride;
  ASSERT_EQ(ff.v.size() % kWaterStride, 0u);
  expect_indices_in_range(ff.idx, nv);
  ASSERT_EQ(ff.flat_first % 3, 0);
  ASSERT_GT(ff.flat_first, 0);
  ASSERT_LT(ff.flat_first, static_cast<int>(ff.idx.size()));
  // Flat (z and elevation 0), facing up, its first ring the near field's loop (no gap between).
  for (size_t i = 0; i < nv; ++i) {
    const float* q = &ff.v[i * kWaterStride];
    EXPECT_EQ(q[2], 0.0f);
    EXPECT_EQ(Vec3(q[3], q[4], q[5]), Vec3::UnitZ());
    EXPECT_EQ(q[6], 0.0f);
  }
  for (size_t i = 0; i < nf.loop.size(); ++i) {
    EXPECT_NEAR(ff.v[i * kWaterStride], nf.loop[i].x(), 1e-5);
    EXPECT_NEAR(ff.v[i * kWaterStride + 1], nf.loop[i].y(), 1e-5);
  }
  // The outer ring reaches 3 km; everything from flat_first on lies beyond the fade.
  double rmax = 0;
  for (size_t i = 0; i < nv; ++i) rmax = std::max(rmax, at(ff.v, i, kWaterStride).norm());
  EXPECT_GE(rmax, 3000.0);
  for (size_t j = static_cast<size_t>(ff.flat_first); j < ff.idx.size(); ++j)
    EXPECT_GE(at(ff.v, ff.idx[j], kWaterStride).head<2>().norm(), fade_end);
  // No gap and no overlap: the triangles (none degenerate) add up to the ring's area. Every ring
  // is the square loop scaled (its corners kept), so the outer one is a square of half-diagonal
  // rmax. (The refining fans are wound the other way round from the strips: the water is drawn
  // without face culling.)
  double sum_abs = 0;
  for (size_t t = 0; t < ff.idx.size(); t += 3) {
    const double a = std::abs(signed_area(ff.v, ff.idx, t));
    EXPECT_GT(a, 0) << "triangle " << t / 3;
    sum_abs += a;
  }
  EXPECT_NEAR(sum_abs, 2 * rmax * rmax - 4 * L * L, 1e-5 * sum_abs);
}
