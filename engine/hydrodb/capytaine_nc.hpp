// Import of a Capytaine dataset saved as NetCDF-4 (`cpt.export_dataset(ds, path, format=
// "netcdf")` or xarray's to_netcdf after capytaine.io.xarray.separate_complex_values), read
// through HDF5: the variables added_mass, radiation_damping (omega x influenced_dof x
// radiating_dof in Capytaine 3, radiating x influenced before: the order is read from the
// dimension names), excitation_force or diffraction_force + Froude_Krylov_force (complex x
// omega x wave_direction x influenced_dof, the complex dimension's re/im anywhere), and when
// present hydrostatic_stiffness, inertia_matrix, rho, g, water_depth. Dimensional (SI); the time
// convention e^{-i w t} is turned into this program's e^{+i w t} (complex conjugate). One body
// of six rigid modes (DOF labels Surge ... Yaw); A(inf) estimated from K(t) as BEMIO does
// (A(inf) = mean over w of A(w) + (1/w) int K sin(w t) dt).
#pragma once

#include <string>

#include "hydrodb/database.hpp"

namespace bs::hydrodb {

HydroDatabase read_capytaine(const std::string& path);

// Either format, by what the file holds (InputError naming the file otherwise).
HydroDatabase read_database(const std::string& path);

// A(inf) from the table and its impulse response (db.irf must be filled).
Mat6 estimate_added_mass_inf(const HydroDatabase& db);

}  // namespace bs::hydrodb
