// The water's vertex arrays (see water_mesh.hpp).
#include "render/water_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "render/mesh_data.hpp"

namespace bs::render {

void split_at_hull(NearField& nf, const Vec3& centre, double bound) {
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
    const Vec3 p[3] = {at(nf.v, nf.idx[t], kWaterStride), at(nf.v, nf.idx[t + 1], kWaterStride),
                       at(nf.v, nf.idx[t + 2], kWaterStride)};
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

NearField near_from_free_surface(const FreeSurfaceSnapshot& fs, double R) {
  NearField nf;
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
  return nf;
}

NearField near_from_incident(const WaveDescriptor& waves, const Vec3& position, double half_width,
                             int cells, double R) {
  NearField nf;
  const double lambda = waves.k > 0 ? 2 * kPi / waves.k : 4 * R;
  const double L = half_width > 0 ? half_width : std::max(4 * R, 0.5 * lambda);
  const int nc = std::max(2, cells);
  const double h = 2 * L / nc;
  double kmax = waves.k > 0 ? waves.k : 0, lift = 0;
  for (const auto& c : waves.components) kmax = std::max(kmax, c.k);
  nf.wavelength = kmax > 0 ? 2 * kPi / kmax : lambda;
  int k = 1;
  for (int f : {4, 2})
    if (k == 1 && nc % f == 0 && f * h <= 0.1 * nf.wavelength) k = f;
  if (k > 1)  // chord of the cell diagonal: a (kappa d)^2 / 8 per component
    for (const auto& c : waves.components)
      lift += std::abs(c.amplitude) * std::pow(c.k * k * h * std::sqrt(2.0), 2) / 8;
  nf.line_lift = lift;
  nf.centre = Vec2(std::round(position.x() / h) * h, std::round(position.y() / h) * h);
  nf.grid = Vec3(nf.centre.x() - L, nf.centre.y() - L, h);  // its lines drawn by the shader
  const int n = nc + 1, nk = nc / k + 1;
  std::vector<Vec3> p(static_cast<size_t>(n) * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = nf.centre.x() - L + i * h, y = nf.centre.y() - L + j * h;
      const double eta = waves.elevation(x, y);
      const Vec3 q(x, y, eta);
      p[static_cast<size_t>(j * n + i)] = q;
      push(nf.pts, q + Vec3(0, 0, 1e-3 * R));
      if (i % k != 0 || j % k != 0) continue;
      const Vec2 g = waves.gradient(x, y);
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
  return nf;
}

FarField far_field(const std::vector<Vec2>& loop0, const Vec2& centre, double fade_end,
                   size_t max_points, double wavelength) {
  FarField ff;
  std::vector<float>& fv = ff.v;
  std::vector<unsigned>& fi = ff.idx;
  std::vector<Vec2> loop = loop0;
  double r0 = 1e300, perimeter = 0;
  for (size_t j = 0; j < loop.size(); ++j) {
    r0 = std::min(r0, (loop[j] - centre).norm());
    perimeter += (loop[(j + 1) % loop.size()] - loop[j]).norm();
  }
  r0 = std::max(r0, 1e-3);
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
  ff.flat_first = static_cast<int>(fi.size());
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
  return ff;
}

}  // namespace bs::render
