// Source-panel problems and infinite-frequency added mass; see added_mass.hpp.
#include "hydro/added_mass.hpp"

#include "hydro/hess_smith.hpp"

namespace bs::hydro {

void SourceProblem::build(const WetSurface& wet, const InfluenceOptions& opt) {
  const int N = wet.count();
  S_.resize(N, N);
  D_.resize(N, N);
  // Mirrored panels (vertex order kept: the influence does not depend on orientation).
  std::vector<Vec3> mirror;
  std::vector<PanelGeom> mgeom;
  const Vec3 pn = opt.image_normal.normalized();
  auto reflect = [&](const Vec3& p) { return Vec3(p - 2 * (p - opt.image_point).dot(pn) * pn); };
  if (opt.image) {
    mirror.resize(wet.points.size());
    for (size_t i = 0; i < wet.points.size(); ++i) mirror[i] = reflect(wet.points[i]);
    mgeom.resize(N);
    for (int j = 0; j < N; ++j)
      mgeom[j] = polygon_geometry(mirror.data() + wet.start[j], wet.size(j));
  }
  for (int j = 0; j < N; ++j) {
    const Vec3* pj = wet.poly(j);
    const int nj = wet.size(j);
    const PanelGeom& gj = wet.geom[j];
    for (int i = 0; i < N; ++i) {
      const PanelGeom& gi = wet.geom[i];
      Influence f = i == j ? source_panel_exact(pj, nj, gj, gi.centroid)
                           : source_panel(pj, nj, gj, gi.centroid, opt.far_factor);
      double s = f.phi, d = f.grad.dot(gi.normal);
      if (i == j) {
        d = -2 * kPi;  // limit on the fluid (+n) side; in-plane part vanishes
        if (opt.face_curvature) d -= 0.5 * (*opt.face_curvature)[wet.face[i]] * f.phi;
      }
      if (opt.image) {
        Influence fm =
            source_panel(mirror.data() + wet.start[j], nj, mgeom[j], gi.centroid, opt.far_factor);
        s -= fm.phi;
        d -= fm.grad.dot(gi.normal);
      }
      S_(i, j) = s;
      D_(i, j) = d;
    }
  }
  lu_.compute(D_);
}

MatX generalized_normals(const WetSurface& wet, const Vec3& origin) {
  const int N = wet.count();
  MatX B(N, 6);
  for (int i = 0; i < N; ++i) {
    const Vec3& n = wet.geom[i].normal;
    Vec3 rn = (wet.geom[i].centroid - origin).cross(n);
    B.row(i) << n.x(), n.y(), n.z(), rn.x(), rn.y(), rn.z();
  }
  return B;
}

AddedMassResult added_mass(const WetSurface& wet, const Vec3& origin, double rho,
                           const InfluenceOptions& opt) {
  AddedMassResult r;
  r.panels = wet.count();
  if (wet.count() == 0) return r;
  SourceProblem p;
  p.build(wet, opt);
  MatX B = generalized_normals(wet, origin);
  MatX phi = p.potential(p.solve(B));
  VecX area(wet.count());
  for (int i = 0; i < wet.count(); ++i) area(i) = wet.geom[i].area;
  r.raw = -rho * B.transpose() * area.asDiagonal() * phi;
  r.matrix = 0.5 * (r.raw + r.raw.transpose());
  double nrm = r.raw.norm();
  r.asymmetry = nrm > 0 ? (r.raw - r.raw.transpose()).norm() / nrm : 0.0;
  return r;
}

Mat6 to_body_axes(const Mat6& A, const Mat3& R) {
  Mat6 T = Mat6::Zero();
  T.topLeftCorner<3, 3>() = R;
  T.bottomRightCorner<3, 3>() = R;
  return T.transpose() * A * T;
}

}  // namespace bs::hydro
