// The [hydro] parameters of the panel models and their option structs; see options.hpp.
#include "hydro/options.hpp"

#include <vector>

#include "core/param_decl.hpp"

namespace bs::hydro {

void declare_hydro_params(ParamTable& t) {
  using namespace decl;
  real(t, "hydro.drag_cd", "", 0.5, 0.0, 100.0,
       "translational drag coefficient on the projected wetted area (Sec. 5.9: 0.5)");
  real(t, "hydro.drag_rotation", "", 0.016, 0.0, 100.0,
       "rotational drag coefficient C in M = -1/2 rho C R_w^5 |w| w (Sec. 5.9: 0.016)");
  choice(t, "hydro.drag_model", "normal", {"panel", "centroid", "normal"},
         "translational drag: panel (each wet panel facing its relative flow, -1/2 rho Cd A "
         "(n.u_r)+ u_r), centroid (projected area at the wetted-area centroid) or normal (every "
         "wet panel, -1/2 rho Cd A |u_n| u_n n: no mean force from a zero-mean oscillation)");
  std::vector<double> B(36, 0.0);
  B[2 * 6 + 2] = 50.9;  // Hulme: B33 / (rho 2/3 pi a^3 w) = 0.2484 at ka = 1, a = 0.25 m
  vec(t, "hydro.damping", "SI", B, -1e12, 1e12,
      "linear radiation damping matrix B (6x6 row-major, inertial axes, about the body origin): "
      "F = -B (nu - mean nu), nu the inertial velocity of the origin and angular velocity; "
      "replaced by the database's B(w) at the wave frequency when hydro.database is given");
  text(t, "hydro.database", "",
       "frequency-domain database of the hull (a BEMIO .h5 file, e.g. from `buoyscope bem`; "
       "a relative path is looked for beside the scenario file, then in the working folder, then "
       "by its file name among the shipped databases): the cummins model's coefficients, and the "
       "froude-krylov "
       "model's radiation damping B(w) at the wave frequency when given");
  choice(t, "hydro.fk_drift", "database", {"none", "database"},
         "froude-krylov with hydro.database: the mean drift force of the disturbance (radiation "
         "and scattering) from the database's free-body coefficient less its Froude-Krylov part, "
         "which the model's body-exact pressure has itself; or none");
  real(t, "hydro.damping_mean_time", "s", 4.0, 0.0, 1e4,
       "the slow mean of the motion: froude-krylov's damping acts on the inertial velocity minus "
       "it, so a steady drift takes no wave-frequency radiation damping; cummins meets the waves "
       "at the low-passed position (a second-order low-pass of this time constant; 0: none)");
  integer(t, "hydro.added_mass_interval", 10, 0, 1000000,
          "recompute the added mass every N steps (0 = once, at the start)");
  flag(t, "hydro.added_mass_rate", true,
       "froude-krylov: include -(dA/dt) nu, the momentum change of the added mass as the wetted "
       "surface changes (dA/dt from the last three added-mass samples)");
  choice(t, "hydro.added_mass_plane", "local-tangent", {"local-tangent", "mean-surface"},
         "phi = 0 plane of the impulsive problem: tangent plane of the incident surface at the "
         "body origin, or z = 0");
  real(t, "hydro.far_field_factor", "", 3.0, 0.0, 1000.0,
       "source panels act as point sources beyond this many panel diameters (0 = always exact)");
  integer(t, "hydro.quadrature_degree", 2, 1, 5,
          "pressure quadrature on each triangle: 1 centroid, 2 three-point, >= 3 seven-point "
          "(degree 5)");
  flag(t, "hydro.fk_quadratic", true,
       "include -rho/2 |grad phi0|^2 in the Froude-Krylov pressure (eq. 4.16)");
}

IncidentPressureOptions pressure_options(const Model& m) {
  IncidentPressureOptions o;
  o.rho = m.rho;
  o.g = m.gravity;
  o.quadratic = m.params.flag("hydro.fk_quadratic");
  o.degree = static_cast<int>(m.params.integer("hydro.quadrature_degree"));
  return o;
}

DragOptions drag_options(const Model& m) {
  DragOptions o;
  o.rho = m.rho;
  o.cd = m.params.real("hydro.drag_cd");
  o.c_rot = m.params.real("hydro.drag_rotation");
  const std::string form = m.params.text("hydro.drag_model");
  o.model = form == "panel"    ? DragModel::Panel
            : form == "normal" ? DragModel::Normal
                               : DragModel::Centroid;
  return o;
}

}  // namespace bs::hydro
