// The "weak-scatterer" hydro model: the Ch. 4 BIM (weak_scatterer.hpp) coupled to the 7-DOF
// dynamics through bs::HydroModel. Its continuous state is the free-surface unknowns (eta1 and
// Phi at every grid node), integrated by bs::Simulation with the body (AB4, RK4 start); the grid
// follows the body's horizontal position; on_step_accepted moves the waterplane mask. Loads
// (eq. 4.19): hydrostatic + Froude-Krylov + memory + velocity-dependent impulsive terms + drag
// in the wrench, the instantaneous added mass (eq. 4.17) on the left-hand side.
// Registered by bim/register.cpp. Checked against: the simulate/decay runs in tests/bim
// (stability, energy balance).
#pragma once

#include <memory>

#include "physics/hydro_model.hpp"

namespace bs::bim {

std::unique_ptr<HydroModel> make_weak_scatterer_model(const Model& model);

}  // namespace bs::bim
