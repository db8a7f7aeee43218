// Source-panel boundary-value problems on a set of wet polygons and the infinite-frequency added
// mass (the dissertation's impulsive problem, eq. 4.17) of the instantaneous wetted surface.
//   phi(x) = sum_j sigma_j [ I_j(x) - I_j'(x) ]      (I_j' : panel j mirrored in the image plane)
//   dphi/dn(x_i) = sum_j D_ij sigma_j = b_i   (x_i: centroid lifted to the smooth surface)
//   D_ii = -2 pi - (H_i / 2) int_{S_i} dS / r          (flat self panel + the leading curvature
//   term of the true curved patch, H = mean curvature; without it the error is O(h)),
//   D_ij (j != i) = flat panel + its bulge to the smooth surface (hydro/curved_panels.hpp;
//   without it the neighbours' flatness leaves another O(h) error)
// The negative image makes phi = 0 on the image plane (the free surface for the impulsive
// problem); without an image the fluid is unbounded. Unit-velocity problems b = n_k
// (n_1..3 = n, n_4..6 = (x - origin) x n, n out of the body) share one LU factorization (Eigen);
//   m_kl = -rho int_S phi_l n_k dS   (6 x 6, about `origin`, in the frame of the panels).
// The BIM reuses SourceProblem with its own right-hand sides (docs/physics.md "Added mass").
// Checked against: sphere in unbounded fluid (0.5 rho V), floating hemisphere heave
// (0.5 rho 2/3 pi a^3, Hulme's ka -> inf limit), symmetry and invariance (tests/hydro).
#pragma once

#include <Eigen/LU>
#include <vector>

#include "core/types.hpp"
#include "hydro/clip.hpp"
#include "hydro/curved_panels.hpp"

namespace bs::hydro {

// Direct (image-free) influences between uncut hull faces: a rigid motion leaves them unchanged,
// so a model that re-solves on the same hull computes them once, in the body frame
// (fill_face_cache), and every pose then uses the same values (runs stay reproducible bit for
// bit after a state restore).
struct FacePairCache {
  int faces = 0;
  std::vector<double> S, D;
  std::vector<unsigned char> known;
  void reset(int face_count) {
    faces = face_count;
    const size_t n = static_cast<size_t>(face_count) * face_count;
    S.assign(n, 0.0);
    D.assign(n, 0.0);
    known.assign(n, 0);
  }
};

// Direct influences of every face pair of `hull`, with the curved corrections (CurvedWet).
void fill_face_cache(const CurvedHull& hull, double far_factor, FacePairCache& cache);

struct InfluenceOptions {
  double far_factor = 3.0;  // monopole beyond far_factor x panel diameter
  bool image = false;       // negative image in the plane (point, normal)
  Vec3 image_point = Vec3::Zero();
  Vec3 image_normal = Vec3::UnitZ();
  // Smooth-surface data of the wet panels (lifted collocation points, self curvature, bulges);
  // null = flat panels collocated at their centroids.
  const CurvedWet* curved = nullptr;
  // Optional cache of the direct influences between uncut faces (WetSurface::cut == 0).
  FacePairCache* cache = nullptr;
};

class SourceProblem {
 public:
  // Assemble S (potential) and D (normal velocity) at the collocation points, factorize D.
  void build(const WetSurface& wet, const InfluenceOptions& opt);
  int size() const { return static_cast<int>(S_.rows()); }
  const MatX& S() const { return S_; }
  const MatX& D() const { return D_; }
  // Source strengths for prescribed normal velocities (one column per problem).
  MatX solve(const MatX& normal_velocity) const { return lu_.solve(normal_velocity); }
  // Potential at the collocation points for those strengths.
  MatX potential(const MatX& sigma) const { return S_ * sigma; }

 private:
  MatX S_, D_;
  Eigen::PartialPivLU<MatX> lu_;
};

// Generalized normals (N x 6) at the centroids of `wet`, moments about `origin`.
MatX generalized_normals(const WetSurface& wet, const Vec3& origin);

struct AddedMassResult {
  Mat6 matrix = Mat6::Zero();  // symmetrized: (M + M^T) / 2
  Mat6 raw = Mat6::Zero();     // as computed from the discrete problem
  double asymmetry = 0;        // |M - M^T| / |M| (Frobenius)
  int panels = 0;
};

// Added mass of `wet` (panels in some frame; origin and image in that frame).
AddedMassResult added_mass(const WetSurface& wet, const Vec3& origin, double rho,
                           const InfluenceOptions& opt);

// Express a 6x6 matrix given in inertial axes (about the body origin) in body axes.
Mat6 to_body_axes(const Mat6& inertial, const Mat3& R);
// A wrench (force, moment) from inertial into body axes: (R^T F, R^T M).
inline Vec6 wrench_to_body(const Vec6& f, const Mat3& R) {
  Vec6 r;
  r << R.transpose() * f.head<3>(), R.transpose() * f.tail<3>();
  return r;
}

}  // namespace bs::hydro
