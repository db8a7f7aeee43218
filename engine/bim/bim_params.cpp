// Declarations of the [hydro.bim] parameters of the weak-scatterer boundary integral method
// (docs/physics.md "Weak-scatterer BIM"), the weak-scatterer model's parameter group
// (bim/register.cpp); studies.cpp reads them into a StudyConfig.
#include "bim/studies.hpp"
#include "core/param_decl.hpp"

namespace bs::bim {

void declare_bim_params(ParamTable& t) {
  using namespace decl;
  integer(t, "hydro.bim.nodes_per_wavelength", 30, 4, 400,
          "free-surface nodes per incident wavelength in the inner region (Sec. 4.5: 30)");
  choice(t, "hydro.bim.grid", "polar", {"polar", "cartesian"},
         "free-surface grid layout: polar (rings around the body axis from just outside the "
         "hull, finest along the waterline) or cartesian (tensor product)");
  real(t, "hydro.bim.inner_radius", "wavelengths", 0.6, 0.1, 50.0,
       "half-width of the uniform inner free-surface region, in wavelengths");
  real(t, "hydro.bim.near_spacing", "hull radii", 0.25, 0.0, 10.0,
       "radial node spacing next to the hull (cartesian: at the centre), in hull radii, "
       "growing geometrically to the inner spacing (0 = uniform inner spacing, as in Sec. 4.5)");
  real(t, "hydro.bim.first_ring", "first spacings", 0.25, 0.05, 2.0,
       "polar grid: the first ring of nodes sits this many first radial spacings outside the "
       "hull's widest underwater radius (keep it above waterplane_margin)");
  real(t, "hydro.bim.near_stretch", "", 1.15, 1.0, 2.0,
       "growth ratio of successive radial spacings from near_spacing to the inner spacing");
  real(t, "hydro.bim.beach_width", "wavelengths", 1.5, 0.0, 50.0,
       "width of the numerical beach outside the inner region, in wavelengths");
  real(t, "hydro.bim.beach_stretch", "", 1.08, 1.0, 2.0,
       "growth ratio of successive node spacings in the beach");
  real(t, "hydro.bim.beach_damping", "", 1.0, 0.0, 100.0,
       "peak Newtonian damping in the beach, as a multiple of the wave frequency "
       "(nu rises quadratically from 0 at the inner radius)");
  real(t, "hydro.bim.desing_ld", "", 2.0, 0.01, 100.0,
       "desingularization factor l_d in L_d = l_d h_ref (D_m / h_ref)^alpha (at 1 the "
       "radiation damping is 3-6 % low, at 0.5 the hump test fails; at 3 the ka = 0.5 "
       "radiation breaks down: docs/validation.md)");
  real(t, "hydro.bim.desing_alpha", "", 1.0, 0.0, 1.0,
       "desingularization exponent alpha (D_m = sqrt of the local node area)");
  real(t, "hydro.bim.desing_ref", "m", 1.0, 1e-6, 1e6,
       "reference length h_ref that makes D_m dimensionless in the desingularization law");
  real(t, "hydro.bim.waterplane_margin", "", 0.1, 0.0, 5.0,
       "free-surface nodes closer than this many local spacings to the waterline are left out");
  real(t, "hydro.bim.far_field_factor", "", 4.0, 0.0, 1000.0,
       "body source panels act as point sources beyond this many panel diameters");
  choice(t, "hydro.bim.solver", "dense-lu", {"dense-lu", "reuse", "mixed"},
         "linear solve each evaluation: reuse (the last LU preconditions lockstep GMRES "
         "warm-started from the last solution; refactor when it does not converge), dense-lu "
         "(factorize every evaluation) or mixed (single-precision LU every evaluation, "
         "double-precision iterative refinement of every column to solver_tolerance, a "
         "double-precision LU when it does not converge)");
  real(t, "hydro.bim.solver_tolerance", "", 1e-9, 1e-15, 1e-2,
       "reuse and mixed solvers: relative residual |B - A X| / |B| (mixed: of every column) at "
       "which the iteration stops");
  integer(t, "hydro.bim.solver_max_iterations", 8, 1, 200,
          "reuse solver: GMRES iterations before the matrix is factorized afresh; mixed: "
          "refinement sweeps before the double-precision LU");
  flag(t, "hydro.bim.incident_terms", true,
       "keep the incident-wave coupling terms of the weak-scatterer free-surface conditions "
       "(eq. 4.10/4.13); off gives the classical linear conditions on z = eta0");
  real(t, "hydro.bim.far_field_radius", "hull radii", 0.0, 0.0, 100.0,
       "radius of the control circle of the far-field (momentum-flux) drift-force probe, a "
       "diagnostic reported in summary.json's load_means (0 = off; the nearest ring is used)");
  choice(t, "hydro.bim.added_mass_rate_scheme", "current", {"current", "lagged"},
         "dA/dt for -(dA/dt) nu: current (second-order backward difference at the evaluation "
         "time, from its own added mass and the last two accepted steps) or lagged (first-order "
         "difference of the last two accepted steps)");
  choice(t, "hydro.bim.memory_rate", "boundary-problem",
         {"boundary-problem", "reciprocal", "following"},
         "phi_M,t in the memory pressure: boundary-problem (the memory-rate problem, whose hull "
         "condition drops the moving hull's (W x n) . grad phi_M + n . H_M V_p), reciprocal (that "
         "problem and the dropped terms' force from the unit impulsive potentials by Green's "
         "reciprocity) or following (the rate of phi_M following each collocation point over "
         "the accepted steps, minus the point's velocity . grad phi_M; docs/physics.md)");
  choice(t, "hydro.bim.impulsive_velocity", "kirchhoff", {"kirchhoff", "convective"},
         "the velocity part of the impulsive pressure: kirchhoff (the rotational-coupling "
         "problems' -(W x P, W x H + V x P), eq. 4.18) or convective (-rho int (V_p . grad psi) "
         "N dS, with -d(m nu)/dt the whole -rho psi_t force with a free surface; "
         "docs/physics.md)");
  flag(t, "hydro.bim.disturbance_quadratic", true,
       "apply the disturbance's own quadratic pressure: -rho/2 |grad phi1|^2 on the wetted "
       "surface and the pressure band between the incident and the disturbed waterline "
       "(the weak-scatterer ordering drops both; docs/physics.md)");
  flag(t, "hydro.bim.added_mass_rate", true,
       "include -(dA/dt) nu from the change of the wetted surface (backward difference over "
       "accepted steps)");
}

}  // namespace bs::bim
