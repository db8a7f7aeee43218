// The weak-scatterer desingularized boundary integral method of Ch. 4 (docs/physics.md
// "Weak-scatterer BIM"). Unknowns: simple Rankine sources L_d above the free-surface nodes
// (which sit on the incident surface z = eta0) and constant-strength Hess-Smith source panels on
// the instantaneous wetted hull (clipped at z = eta0). Each evaluation:
//   1. geometry: wet panels, active nodes, node/source positions at time t;
//   2. one influence matrix (potential rows on the free surface, normal-velocity rows on the
//      body) and 14 right-hand sides solved together: memory (diffraction + radiation memory:
//      phi_M = Phi on the free surface, dphi_M/dn = -dphi0/dn on the hull), impulsive
//      (psi = 0 on the free surface, dpsi/dn = V.n), 6 unit impulsive problems (eq. 4.17) and 6
//      rotational-coupling problems (body condition (W x n, W x (r x n) + V x n), eq. 4.18);
//   3. free-surface rates from the weak-scatterer kinematic and dynamic conditions (eq. 4.10 /
//      4.13) on the moving grid (node velocity (U, eta0_t + U . grad eta0)) with beach damping;
//   4. a 15th right-hand side for d phi_M / dt (free surface: from step 3; hull: the time
//      derivative of the body condition, incident-field terms) and the loads (eq. 4.16, 4.19).
// The state is (eta1, Phi) at every grid node; inactive nodes (inside the waterline) are frozen.
// What else it remembers between steps (the added-mass history of the last two accepted steps,
// and for the reuse solver its factorization and warm starts) is a BimMemo value; the waterplane
// mask is rebuilt from the pose. Stages of evaluate(), one method each (weak_scatterer.cpp,
// bim_assembly.cpp, bim_loads.cpp): geometry -> assembly -> right-hand sides and solve ->
// free-surface rates -> memory-rate solve -> loads.
// Checked against: Cauchy-Poisson spreading of a Gaussian hump, beach reflection, Hulme's heave
// added mass and damping, Haskind's relation, Nemoh values (tests/bim).
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "bim/grid.hpp"
#include "bim/linalg.hpp"
#include "core/types.hpp"
#include "geometry/panels.hpp"
#include "hydro/clip.hpp"
#include "hydro/curved_panels.hpp"
#include "hydro/drag.hpp"
#include "physics/waves.hpp"

namespace bs::bim {

struct BimOptions {
  double rho = 1000, g = 9.81;
  GridSpec grid;
  double far_factor = 4.0;         // body panels: monopole beyond this many diameters
  double waterplane_margin = 0.1;  // of the local node spacing (hydro.bim.waterplane_margin)
  bool reuse = true;
  bool mixed = false;  // single-precision LU + double refinement (linalg.hpp)
  double tol = 1e-9;
  int max_iterations = 8;
  bool incident_terms = true;
  bool added_mass_rate = true;
  // dA/dt from the added mass of the evaluation itself and of the last two accepted steps
  // (second-order backward difference at the evaluation time); false: the first-order
  // difference of the last two accepted steps (lagging by half a step to a step and a half).
  bool added_mass_rate_current = true;
  // phi_M,t in the memory pressure: true - the rate of phi_M following each collocation point
  // (second-order backward difference over the accepted steps) minus the point's velocity .
  // grad phi_M, which keeps the moving hull's second-order terms; false - the 15th (memory-rate)
  // boundary problem, whose hull condition drops (W x n) . grad phi_M + n . H_M V_p.
  bool memory_rate_following = false;
  // phi_M,t's dropped hull terms kept as a force (hydro.bim.memory_rate = "reciprocal"): the
  // harmonic correction chi of phi_M,t (chi = 0 on the free surface, dchi/dn = D on the hull,
  // D = -(W x n) . grad phi_M - n . H_M V_p) exerts rho int chi N_k dS = rho int psi_k D dS
  // (Green's reciprocity with the unit impulsive potentials psi_k), and the Hessian of phi_M in
  // D is moved onto first derivatives by the hull condition and one integration by parts
  // (psi_k = 0 on the waterline). docs/physics.md "Weak-scatterer BIM".
  bool memory_rate_reciprocal = false;
  // The velocity part of the impulsive pressure -rho psi_t (hydro.bim.impulsive_velocity):
  // false - the rotational-coupling problems' Kirchhoff term -(W x P, W x H + V x P) (eq. 4.18,
  // exact with the -rho/2 |grad psi|^2 pressure for a body in unbounded fluid); true - the
  // convective term -rho int (V_p . grad psi) N dS, which with -d(m nu)/dt is the whole
  // -rho psi_t force of the wetted hull (psi = 0 on the waterline), free surface or not.
  bool impulsive_convective = false;
  // Apply the disturbance's own quadratic pressure terms: -rho/2 |grad phi1|^2 on the wetted
  // surface and the waterline band of the disturbance elevation (docs/physics.md).
  bool disturbance_quadratic = false;
  // Loads that the forced-motion tools may switch off.
  bool drag = true;
  double drag_cd = 0.5, drag_rot = 0.016;
  hydro::DragModel drag_model = hydro::DragModel::Centroid;
  bool fk_quadratic = true;
  int quadrature_degree = 2;
  // Far-field momentum-flux probe: radius of the control circle (m; the nearest polar ring is
  // used; 0 = off) and the wave number that sets its depth quadrature.
  double far_field_radius = 0;
  Vec2 far_field_centre = Vec2::Zero();  // inertial; where the control circle starts
  double far_field_lag = 2;              // wave periods of the circle's velocity low-pass
  double k_ref = 1;
  // The radial moving-grid term of Phi at the lee-side innermost nodes from the source field
  // (true, the model) or zero as before 2026-12-21 (false: kept for the test that shows the
  // difference; not a scenario parameter).
  bool lee_inflow = true;
};

// Body pose and velocities, inertial axes.
struct BodyState {
  double t = 0;
  Vec3 x = Vec3::Zero();  // body origin
  Mat3 R = Mat3::Identity();
  Vec3 V = Vec3::Zero();  // velocity of the origin
  Vec3 W = Vec3::Zero();  // angular velocity
};

// Loads about the body origin, inertial axes. The impulsive acceleration term is NOT in any of
// the vectors: it is -added_mass * nudot (inertial axes), for the left-hand side.
struct BimLoads {
  Vec6 hydrostatic = Vec6::Zero();
  Vec6 froude_krylov = Vec6::Zero();
  Vec6 memory = Vec6::Zero();    // -int (p_MEM) n, p_MEM = -rho (phi_M,t + grad phi0.grad phi_M)
  Vec6 coupling = Vec6::Zero();  // b nu (eq. 4.18) from the rotational-coupling problems
  Vec6 impulsive_incident = Vec6::Zero();  // -int (-rho grad phi0 . grad psi) n
  Vec6 added_mass_rate = Vec6::Zero();     // -(dA/dt)_body nu (wetted-surface change)
  Vec6 drag = Vec6::Zero();
  Mat6 added_mass = Mat6::Zero();  // inertial axes about the origin (eq. 4.17, symmetrized)
  Mat6 added_mass_raw = Mat6::Zero();
  // -rho int (V_p . grad psi) N dS: with -d(m nu)/dt, the whole -rho psi_t force (psi = 0 on the
  // waterline); in `coupling` with BimOptions::impulsive_convective, else a diagnostic.
  Vec6 impulsive_convective = Vec6::Zero();
  Vec6 coupling_reciprocal = Vec6::Zero();  // rho int psi c dS: same as `coupling` by Green
  // Diagnostics, not in total() (docs/physics.md "Weak-scatterer BIM: drift force budget"):
  //   waterline_disturbance  -1/2 rho g sum over the waterline of eta1^2 n dl / |n_h|: the
  //                          pressure of the band between the incident surface (where the wet
  //                          surface is clipped) and the disturbed surface;
  //   velocity_squared       +1/2 rho int |grad phi1|^2 n dS: the disturbance-squared pressure
  //                          term the weak-scatterer pressure drops (phi1 = phi_M + psi);
  //   far_field              minus the momentum flux of the total wave through a fixed control
  //                          circle around the body's initial position
  //                          (hydro.bim.far_field_radius > 0), the independent (Maruo) estimate
  //                          of the mean horizontal force; 0 when off.
  Vec6 waterline_disturbance = Vec6::Zero(), velocity_squared = Vec6::Zero();
  // The moving hull's terms of the memory rate as a force, in `memory` (computed only with
  // BimOptions::memory_rate_reciprocal).
  Vec6 memory_hull = Vec6::Zero();
  Vec3 far_field = Vec3::Zero();
  double wetted_area = 0, volume = 0;
  // Applied with BimOptions::disturbance_quadratic (hydro.bim.disturbance_quadratic): the two
  // quadratic terms of the disturbance as loads about the origin (force and moment).
  Vec6 quadratic = Vec6::Zero();
  Vec6 total() const {
    return hydrostatic + froude_krylov + memory + coupling + impulsive_incident + added_mass_rate +
           drag + quadratic;
  }
};

struct BimTimings {
  double geometry = 0, assembly = 0, solve = 0, free_surface = 0, loads = 0;
  long evaluations = 0;
};

// Everything a WeakScatterer carries from one accepted step to the next besides (eta1, Phi).
struct BimMemo {
  // Added mass in body axes at the last three accepted steps (for -(dA/dt) nu).
  Mat6 A_prev2 = Mat6::Zero(), A_prev = Mat6::Zero(), A_last = Mat6::Zero();
  double t_prev2 = 0, t_prev = 0, t_last = 0;  // times of the evaluations recorded
  double t_accepted = 0;                       // the last accepted step
  int accepted = 0;
  // The memory potential phi_M at each hull face's collocation point and that point (inertial)
  // at the last three accepted steps (for phi_M's rate following the point; NaN: the face was
  // dry), with the steps' times (docs/physics.md "Weak-scatterer BIM", memory pressure).
  std::vector<double> phiM_prev2, phiM_prev, phiM_last;
  std::vector<Vec3> xc_prev2, xc_prev, xc_last;
  // Reuse solver only: its factorization, the warm starts and the pose of the last assembly.
  SolverMemory solver;
  MatX X, Xt;
  int last_n = -1;
  bool assembled = false;
  BodyState assembled_at;
  std::vector<char> assembled_mask;
  // The far-field control circle: its centre and velocity (the body's horizontal velocity
  // low-passed over far_field_lag wave periods, so the circle follows the drift, not the
  // oscillation).
  Vec2 circle_centre = Vec2::Zero(), circle_velocity = Vec2::Zero();
};

class WeakScatterer {
 public:
  // hull: body-frame panels (null: free surface only). waves: incident field (may be off).
  WeakScatterer(const BimOptions& opt, const Waves& waves, const geom::PanelMesh* hull);

  int state_size() const { return 2 * grid_.size(); }
  const FreeSurfaceGrid& grid() const { return grid_; }
  const BimOptions& options() const { return opt_; }
  const Waves& waves() const { return waves_; }

  // Largest stable AB4 time step for this grid: kStabilityFactor / omega_max, omega_max =
  // sqrt(g pi / h_min) (the shortest free-surface wave the grid carries; AB4 is stable on the
  // imaginary axis up to about 0.43). Measured on the default grid: ratio 0.39 stable and 0.50
  // unstable at ka 1, but at ka 0.2 (long period, wide stretched grid) 0.45 diverged, 0.32 and
  // 0.23 agreed to 1e-5 - hence 0.32.
  static constexpr double kStabilityFactor = 0.32;
  double max_time_step() const;
  // Set the active mask for a pose (call once before the first evaluate and after every
  // accepted step through accept()).
  void update_mask(const BodyState& b);
  // Rates of the state y (eta1 at nodes, then Phi) and the loads at the body state b.
  void evaluate(const BodyState& b, const double* y, double* ydot, BimLoads* loads);
  // After an accepted step: record the added mass for its rate, move the mask, seed nodes that
  // became active from their active neighbours.
  void accept(const BodyState& b, double* y);
  // The memory after the last accepted step, and back (b: the pose of that step).
  BimMemo memo() const;
  BimMemo fresh_memo() const;  // the memory before the first step
  void restore(const BodyState& b, const BimMemo* memo);

  const ReusedSolver& solver() const { return solver_; }
  const BimTimings& timings() const { return timings_; }
  void reset_timings() { timings_ = {}; }

  // Last evaluation, for snapshots and diagnostics.
  const std::vector<char>& active() const { return active_; }
  const std::vector<Vec3>& nodes() const { return node_; }      // all grid nodes, inertial
  const std::vector<Vec3>& sources() const { return source_; }  // all source points
  const hydro::WetSurface& wet() const { return wet_; }
  const std::vector<double>& panel_pressure() const { return pressure_; }  // total, Pa
  int unknowns() const { return nf_ + nb_; }
  const MatX& influence() const { return A_; }  // matrix of the last evaluation
  int active_nodes() const { return nf_; }
  // Source strength (memory + impulsive parts) of active free-surface node j in the last
  // evaluation (0 before the first).
  double source_strength(int j) const {
    return X_.rows() == nf_ + nb_ && X_.cols() >= 2 && j < nf_ ? X_(j, 0) + X_(j, 1) : 0.0;
  }
  bool active(int node) const { return active_[node] != 0; }

 private:
  // Workspace of one evaluation, shared by its stages.
  struct Eval {
    MatX B;                     // the 14 right-hand sides
    std::vector<Vec6> gen;      // generalized normals (n, r x n) of the wet panels
    std::vector<WavePoint> wp;  // incident field at the panel centroids
    VecX rhs_t;                 // memory-rate problem
  };
  void geometry(const BodyState& b);
  // Assemble unless calm water and an unmoved body leave the last matrix exact; returns whether
  // the matrix is unchanged.
  bool assemble_if_moved(const BodyState& b);
  void assemble();
  void assemble_source_column(int j);  // free-surface source j (column j)
  void assemble_panel_column(int q);   // body panel q (column nf_ + q)
  void lee_inflow(const BodyState& b, const VecX& sigM, const VecX& phiMz);
  void right_hand_sides(const BodyState& b, const double* Phi, Eval& e) const;
  void solve(const BodyState& b, const MatX& B, MatX& X, bool unchanged);
  void free_surface_rates(const BodyState& b, const double* eta, const double* Phi, double* ydot,
                          Eval& e);
  void memory_rate(const BodyState& b, Eval& e);
  BimLoads body_loads(const BodyState& b, const double* eta, const Eval& e);
  // dA/dt (body axes) at time t of the evaluation whose added mass is Ab_now_.
  Mat6 added_mass_rate(double t) const;
  // phi_M,t at wet panel p from phi_M following its collocation point; false when the point has
  // no history of two earlier wet accepted steps.
  bool memory_rate_following(int p, double t, double phi, const Vec3& x, const Vec3& grad,
                             double& rate) const;
  Vec6 waterline_force(const BodyState& b, const double* eta) const;
  // The force of the memory rate's moving-hull terms (BimOptions::memory_rate_reciprocal).
  // gM: grad phi_M, psiU: the unit impulsive potentials, at the wet panels' collocation points.
  Vec6 memory_hull_force(const BodyState& b, const Eval& e, const MatX& gM, const MatX& psiU) const;
  double eta1_at(const Vec2& p, const double* eta) const;
  Vec3 far_field_force(const BodyState& b, const double* eta) const;
  // Gradient of the disturbance potential (memory + impulsive velocity parts) at x.
  Vec3 disturbance_velocity(const Vec3& x) const;
  void check_disturbance(const BodyState& b, const double* y) const;
  void seed_new_nodes(const std::vector<char>& old, double* y) const;

  BimOptions opt_;
  Waves waves_;
  FreeSurfaceGrid grid_;
  std::unique_ptr<geom::PanelMesh> hull_;
  hydro::CurvedHull curved_;     // smooth hull: self curvature term, neighbour bulges
  hydro::CurvedWet curved_wet_;  // of the current wet panels
  std::vector<char> active_;
  std::vector<int> fs_index_;  // active node -> grid node
  int nf_ = 0, nb_ = 0;
  // Geometry of the current evaluation.
  std::vector<Vec3> node_, source_, hull_pts_;
  hydro::WetSurface wet_, raw_wet_;
  // Matrices: A (N x N), Gz (nf x N) vertical velocity at nodes, Pb (nb x N) potential at
  // centroids, Gb[3] (nb x N) gradient at centroids.
  MatX A_, Gz_, Pb_, Gb_[3];
  // The active nodes' coordinates in three contiguous arrays (built by assemble()), so that a
  // source column's loop over the nodes runs on SIMD lanes.
  VecX node_x_, node_y_, node_z_;
  ReusedSolver solver_;
  MatX X_, Xt_;  // solutions of the last evaluation (the reuse solver's warm starts)
  int last_n_ = -1;
  // Geometry of the last assembly (assembly is skipped when nothing moved).
  bool assembled_ = false;
  BodyState asm_body_;
  std::vector<char> asm_active_;
  std::vector<double> pressure_;
  // Added mass (body axes) of the current evaluation, and the history of accepted steps.
  Mat6 Ab_now_ = Mat6::Zero();
  double t_now_ = 0;              // time of the current evaluation (recorded by accept())
  std::vector<Mat3> face_shape_;  // the smooth hull's shape operator per face (body frame)
  std::vector<double> phiM_now_;  // phi_M per hull face at the current evaluation (NaN: dry)
  std::vector<Vec3> xc_now_;
  BimMemo hist_;           // added-mass history and far-field circle (the solver fields: memo())
  double hull_reach_ = 0;  // largest horizontal distance of a hull vertex from the body axis
  std::vector<double> adv_eta_, adv_phi_;  // upwind U . grad of eta1 and Phi
  // The innermost active node of each radial line of the polar grid (no active node inside it):
  // on the lee side, where the relative flow leaves the hull, the grid has nothing upwind for
  // the radial part of U . grad Phi, which is taken from the source field there instead
  // (docs/physics.md "Moving-grid term"). Gx1_, Gy1_: horizontal gradient of each source's
  // potential at those nodes, one row per entry of inner_rows_ (free-surface rows).
  std::vector<int> inner_rows_, inner_of_row_;  // inner_of_row_: row -> entry, or -1
  MatX Gx1_, Gy1_;
  BimTimings timings_;
};

}  // namespace bs::bim
