// What a diverging run says: the state component that became non-finite, by name, and the
// parameters likely to blame (Simulation::check_finite, called after every step; see
// simulation.hpp).
#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.hpp"
#include "physics/simulation.hpp"

namespace bs {

using L = StateLayout;

std::string Simulation::component_name(int i) const {
  static const char* xyz = "xyz";
  static const char* uvw[] = {"surge velocity u", "sway velocity v", "heave velocity w"};
  static const char* pqr[] = {"roll rate p", "pitch rate q", "yaw rate r"};
  if (i < L::Q) return std::string("position ") + xyz[i - L::X];
  if (i < L::V) return std::string("orientation quaternion (") + "wxyz"[i - L::Q] + ")";
  if (i < L::W) return uvw[i - L::V];
  if (i < L::ETA) return pqr[i - L::W];
  switch (i) {
    case L::ETA:
      return "pendulum angle eta7";
    case L::ETA_DOT:
      return "pendulum rate eta7_dot";
    case L::E_PTO:
      return "PTO energy absorbed";
    case L::W_EXT:
      return "work of the external load";
    case L::W_HYDRO:
      return "hydrodynamic work";
    case L::W_DAMP:
      return "damping work";
    default:
      break;
  }
  if (i < marker_offset_)
    return "state component " + std::to_string(i - L::HYDRO) + " of the hydro model '" +
           hydro_->name() + "'";
  return "tracer marker " + std::to_string((i - marker_offset_) / 3) + " (" +
         xyz[(i - marker_offset_) % 3] + ")";
}

void Simulation::check_finite(double t, const VecX& y) const {
  int first = -1, count = 0;
  for (int i = 0; i < y.size(); ++i)
    if (!std::isfinite(y[i])) {
      if (first < 0) first = i;
      ++count;
    }
  if (first < 0) return;
  const Model& m = *model_;
  char step_end[64];
  std::snprintf(step_end, sizeof step_end, "%.6g", t);
  std::string what = "the state became non-finite in the step to t = " + std::string(step_end) +
                     " s: " + component_name(first) + " = " +
                     (std::isnan(y[first]) ? "NaN"
                      : y[first] > 0       ? "+Inf"
                                           : "-Inf");
  if (count > 1) what += " (and " + std::to_string(count - 1) + " more state components)";
  char dt[96];
  std::snprintf(dt, sizeof dt, "solver.dt (the step is %.4g s", dt_);
  std::string advice =
      std::string("likely parameter: ") + dt +
      (m.params.real("solver.dt") > 0 ? "); try a smaller solver.dt"
                                      : " = wave period / solver.steps_per_period); try a larger "
                                        "solver.steps_per_period or a smaller solver.dt");
  if (first >= L::HYDRO && first < marker_offset_)
    advice += ", or the settings of hydro.model = '" + m.hydro_model + "'";
  else if (first == L::ETA || first == L::ETA_DOT || first == L::E_PTO)
    advice += ", or pendulum.mass, pendulum.arm_length and the pto.* values";
  else if (first == L::W_EXT || m.external.active())
    advice += ", or the external.force / external.moment amplitudes";
  else if (first >= marker_offset_)
    advice += ", or markers.* and waves.amplitude";
  else
    advice +=
        ", or the hull mass and inertia (hull.mass, hull.inertia, hull.gyration_radii) "
        "and waves.amplitude";
  throw ModelError(state_.t, what, advice);
}

}  // namespace bs
