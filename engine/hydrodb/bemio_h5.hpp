// The hydrodynamic database as a WEC-Sim BEMIO HDF5 file (the layout of WEC-Sim's
// writeBEMIOH5 / readBEMIOH5, as h5py sees it): simulation_parameters/{scaled, g, rho, T, w,
// water_depth, wave_dir (deg)}, body1/properties/{name, body_number, cg, cb, disp_vol, dof,
// dof_start, dof_end}, body1/hydro_coeffs/{linear_restoring_stiffness, added_mass/{all,
// inf_freq}, radiation_damping/{all, impulse_response_fun/{K, t}}, excitation/{re, im, mag,
// phase}, mean_drift/{pressure_integration, control_surface}/val}, arrays (dof, dof|heading,
// frequency|time) and vectors (n, 1), every numeric dataset with `units` and `description`
// attributes. Normalised as BEMIO (and WAMIT): C / (rho g), A / rho, B / (rho w), X / (rho g),
// K / rho, mean drift / (rho g); e^{+i w t}. What BEMIO has no place for is under /buoyscope
// (SI, not normalised): the mass matrix, the free-body RAO, the natural frequencies, the
// impulse response's check. The file is written atomically (nothing is left on failure).
#pragma once

#include <string>

#include "hydrodb/database.hpp"

namespace bs::hydrodb {

void write_bemio(const HydroDatabase& db, const std::string& path);
// Reads a BEMIO file (this program's or WEC-Sim's: vectors (n, 1) or (n), water_depth a number
// or "infinite"); InputError naming the file and the dataset on anything missing or malformed.
HydroDatabase read_bemio(const std::string& path);

}  // namespace bs::hydrodb
