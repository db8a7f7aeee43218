// Source-panel problems and infinite-frequency added mass; see added_mass.hpp.
#include "hydro/added_mass.hpp"

#include "hydro/hess_smith.hpp"

namespace bs::hydro {

namespace {
// Influence of panel j (unit density) at panel i's collocation point: potential s and normal
// velocity d, without the image.
void direct_influence(const WetSurface& wet, const CurvedWet* cw, int i, int j, double far_factor,
                      double& s, double& d) {
  const geom::PanelGeom& gi = wet.geom[i];
  const geom::PanelGeom& gj = wet.geom[j];
  if (i == j) {
    // Limit on the fluid (+n) side at the centroid; the in-plane part vanishes.
    s = source_panel_exact(wet.poly(j), wet.size(j), gj, gi.centroid).phi;
    d = -2 * kPi;
    if (cw) d -= 0.5 * cw->curvature[i] * s;
    return;
  }
  const Vec3& xi = cw ? cw->collocation[i] : gi.centroid;
  Influence f = source_panel(wet.poly(j), wet.size(j), gj, xi, far_factor);
  if (cw) {
    const Influence b = cw->bulge(j, wet, xi, far_factor);
    f.phi += b.phi;
    f.grad += b.grad;
  }
  s = f.phi;
  d = f.grad.dot(gi.normal);
}
}  // namespace

void fill_face_cache(const CurvedHull& hull, double far_factor, FacePairCache& cache) {
  const geom::PanelMesh& m = hull.mesh;
  cache.reset(m.face_count());
  WetSurface all;  // every face, uncut, in the body frame
  for (int f = 0; f < m.face_count(); ++f) {
    for (int id : m.faces[f]) all.points.push_back(m.vertices[id]);
    all.start.push_back(static_cast<int>(all.points.size()));
    all.face.push_back(f);
    all.geom.push_back(hull.face_geom[f]);
    all.cut.push_back(0);
  }
  CurvedWet cw;
  cw.build(all, hull, Mat3::Identity(), Vec3::Zero());
  for (int i = 0; i < all.count(); ++i)
    for (int j = 0; j < all.count(); ++j) {
      if (!(all.geom[i].area > 0) || !(all.geom[j].area > 0)) continue;
      const size_t key = static_cast<size_t>(i) * cache.faces + j;
      direct_influence(all, &cw, i, j, far_factor, cache.S[key], cache.D[key]);
      cache.known[key] = 1;
    }
}

void SourceProblem::build(const WetSurface& wet, const InfluenceOptions& opt) {
  const int N = wet.count();
  S_.resize(N, N);
  D_.resize(N, N);
  // Mirrored panels (vertex order kept: the influence does not depend on orientation).
  std::vector<Vec3> mirror;
  std::vector<geom::PanelGeom> mgeom;
  const Vec3 pn = opt.image_normal.normalized();
  auto reflect = [&](const Vec3& p) { return Vec3(p - 2 * (p - opt.image_point).dot(pn) * pn); };
  if (opt.image) {
    mirror.resize(wet.points.size());
    for (size_t i = 0; i < wet.points.size(); ++i) mirror[i] = reflect(wet.points[i]);
    mgeom.resize(N);
    for (int j = 0; j < N; ++j)
      mgeom[j] = geom::polygon_geometry(mirror.data() + wet.start[j], wet.size(j));
  }
  const CurvedWet* cw = opt.curved;
  auto colloc = [&](int i) -> const Vec3& {
    return cw ? cw->collocation[i] : wet.geom[i].centroid;
  };
  for (int j = 0; j < N; ++j) {
    const int nj = wet.size(j);
    for (int i = 0; i < N; ++i) {
      const geom::PanelGeom& gi = wet.geom[i];
      const Vec3& xi = colloc(i);
      double s, d;
      const bool cached =
          opt.cache && !wet.cut[i] && !wet.cut[j] &&
          opt.cache->known[static_cast<size_t>(wet.face[i]) * opt.cache->faces + wet.face[j]];
      if (cached) {
        const size_t key = static_cast<size_t>(wet.face[i]) * opt.cache->faces + wet.face[j];
        s = opt.cache->S[key];
        d = opt.cache->D[key];
      } else {
        direct_influence(wet, cw, i, j, opt.far_factor, s, d);
      }
      if (opt.image) {
        Influence fm = source_panel(mirror.data() + wet.start[j], nj, mgeom[j], xi, opt.far_factor);
        if (cw) {  // the mirrored bulge seen from x = the bulge seen from the mirrored x
          const Influence b = cw->bulge(j, wet, reflect(xi), opt.far_factor);
          fm.phi += b.phi;
          fm.grad += b.grad - 2 * b.grad.dot(pn) * pn;
        }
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
