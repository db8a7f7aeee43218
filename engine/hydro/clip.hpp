// Clipping hull panels against a water surface: the wet part of each panel is where the level
// function s(x) = z - eta(x, y) is <= 0. Crossing points on panel edges are found on the surface
// itself (exact for planes, a few regula-falsi steps for curved surfaces such as the incident
// wave z = eta0(x, y, t)), so the wet polygons stay on their flat panels and the cut is a chord
// of the true waterline. The waterline segments are returned as well (the BIM needs the
// waterplane). Checked against: analytic wetted areas of cut boxes/spheres, volumes below planes
// and waves, and segment closure (tests/hydro/clip_test.cpp).
#pragma once

#include <array>
#include <vector>

#include "core/types.hpp"
#include "geometry/panels.hpp"
#include "physics/waves.hpp"

namespace bs::hydro {

// Level function: negative in the water, positive in the air, zero on the surface.
class Level {
 public:
  virtual ~Level() = default;
  virtual double operator()(const Vec3& p) const = 0;
  virtual bool linear() const { return false; }  // linear along straight lines (planes)
};

// Plane through `point` with unit `normal` pointing out of the water.
class PlaneLevel final : public Level {
 public:
  PlaneLevel(const Vec3& point = Vec3::Zero(), const Vec3& normal = Vec3::UnitZ())
      : p_(point), n_(normal.normalized()) {}
  double operator()(const Vec3& x) const override { return n_.dot(x - p_); }
  bool linear() const override { return true; }
  const Vec3& point() const { return p_; }
  const Vec3& normal() const { return n_; }

 private:
  Vec3 p_, n_;
};

// The incident wave surface at time t: s = z - eta0(x, y, t) (z = 0 when the waves are off).
class WaveLevel final : public Level {
 public:
  WaveLevel(const Waves& w, double t) : w_(&w), t_(t) {}
  double operator()(const Vec3& x) const override {
    return x.z() - w_->elevation(x.x(), x.y(), t_);
  }
  bool linear() const override { return !w_->enabled(); }

 private:
  const Waves* w_;
  double t_;
};

// Wet polygons of a clipped mesh, stored flat.
struct WetSurface {
  std::vector<Vec3> points;                    // vertices of all polygons, concatenated
  std::vector<int> start{0};                   // polygon k uses points[start[k], start[k+1])
  std::vector<int> face;                       // source face of polygon k
  std::vector<geom::PanelGeom> geom;           // geometry of polygon k
  std::vector<unsigned char> cut;              // 1 when polygon k was split by the surface
  std::vector<std::array<Vec3, 2>> waterline;  // cut segments along the wet boundaries

  int count() const { return static_cast<int>(face.size()); }
  const Vec3* poly(int k) const { return points.data() + start[k]; }
  int size(int k) const { return start[k + 1] - start[k]; }
  std::vector<Vec3> polygon(int k) const { return {poly(k), poly(k) + size(k)}; }
  double area() const;
  void clear();
};

// Clip polygon v[0..n) with vertex levels s[0..n) to s <= 0. Appends the wet polygon's vertices
// to `out` (returns how many; 0 when dry) and its cut segments to `cut` (may be null).
int clip_polygon(const Vec3* v, const double* s, int n, const Level& level, std::vector<Vec3>& out,
                 std::vector<std::array<Vec3, 2>>* cut);

// Clip every face of a mesh whose vertices are already in the level's frame. Slivers with area
// below 1e-12 x diameter^2 are dropped (their waterline segments are kept).
void clip_mesh(const std::vector<Vec3>& vertices, const std::vector<std::vector<int>>& faces,
               const Level& level, WetSurface& out);

// Mesh vertices moved by a pose: x_inertial = position + R x_body.
void transform_points(const std::vector<Vec3>& body, const Mat3& R, const Vec3& position,
                      std::vector<Vec3>& out);

}  // namespace bs::hydro
