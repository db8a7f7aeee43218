// Import of Capytaine NetCDF datasets; see capytaine_nc.hpp.
#include "hydrodb/capytaine_nc.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "hydrodb/bemio_h5.hpp"
#include "hydrodb/h5_arrays.hpp"

namespace bs::hydrodb {
namespace {

// Position of each of Capytaine's DOF labels in surge ... yaw.
std::vector<int> dof_order(const H5Reader& f, const std::string& coord) {
  static const char* names[6] = {"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"};
  const std::vector<std::string> labels = f.strings(coord);
  std::vector<int> idx;
  for (const std::string& l : labels) {
    int k = -1;
    for (int j = 0; j < 6; ++j)
      if (l == names[j]) k = j;
    if (k < 0)
      throw InputError(f.path() + ": " + coord + " has the DOF '" + l +
                       "'; only one body's Surge, Sway, Heave, Roll, Pitch, Yaw are read");
    idx.push_back(k);
  }
  return idx;
}

// A variable's values with its dimensions named; InputError when a needed one is missing.
struct Var {
  H5Array a;
  std::vector<std::string> dims;
  int axis(const std::string& name, const H5Reader& f, const std::string& var) const {
    for (size_t d = 0; d < dims.size(); ++d)
      if (dims[d] == name) return static_cast<int>(d);
    throw InputError(f.path() + ": variable " + var + " has no dimension " + name);
  }
  double at(const std::vector<size_t>& i) const {
    size_t q = 0;
    for (size_t d = 0; d < i.size(); ++d) q = q * a.dims[d] + i[d];
    return a.values[q];
  }
};

Var var(const H5Reader& f, const std::string& name) {
  Var v{f.array(name), f.dimension_names(name)};
  return v;
}

// (omega, i, j) matrices from a radiation variable.
std::vector<Mat6> radiation(const H5Reader& f, const std::string& name, const std::vector<int>& inf,
                            const std::vector<int>& rad) {
  const Var v = var(f, name);
  const int aw = v.axis("omega", f, name), ai = v.axis("influenced_dof", f, name),
            aj = v.axis("radiating_dof", f, name);
  std::vector<Mat6> m(v.a.dims[aw], Mat6::Zero());
  std::vector<size_t> i(3);
  for (size_t k = 0; k < v.a.dims[aw]; ++k)
    for (size_t p = 0; p < v.a.dims[ai]; ++p)
      for (size_t q = 0; q < v.a.dims[aj]; ++q) {
        i[aw] = k, i[ai] = p, i[aj] = q;
        m[k](inf[p], rad[q]) = v.at(i);
      }
  return m;
}

// [beta][omega] complex forces, conjugated to e^{+i w t}; the complex dimension is "complex"
// with coordinates re, im.
std::vector<std::vector<Vec6c>> force(const H5Reader& f, const std::string& name,
                                      const std::vector<int>& inf) {
  const Var v = var(f, name);
  const int ac = v.axis("complex", f, name), aw = v.axis("omega", f, name),
            ab = v.axis("wave_direction", f, name), ai = v.axis("influenced_dof", f, name);
  const std::vector<std::string> parts = f.strings("complex");
  const int re = static_cast<int>(std::find(parts.begin(), parts.end(), "re") - parts.begin());
  const int im = static_cast<int>(std::find(parts.begin(), parts.end(), "im") - parts.begin());
  if (re >= static_cast<int>(parts.size()) || im >= static_cast<int>(parts.size()))
    throw InputError(f.path() + ": the complex coordinate must hold 're' and 'im'");
  std::vector<std::vector<Vec6c>> x(v.a.dims[ab], std::vector<Vec6c>(v.a.dims[aw], Vec6c::Zero()));
  std::vector<size_t> i(4);
  for (size_t b = 0; b < v.a.dims[ab]; ++b)
    for (size_t k = 0; k < v.a.dims[aw]; ++k)
      for (size_t p = 0; p < v.a.dims[ai]; ++p) {
        i[ab] = b, i[aw] = k, i[ai] = p;
        i[ac] = re;
        const double r = v.at(i);
        i[ac] = im;
        x[b][k](inf[p]) = Cplx(r, -v.at(i));  // e^{-i w t} -> e^{+i w t}
      }
  return x;
}

double scalar_or(const H5Reader& f, const std::string& name, double def) {
  if (!f.has(name) || f.is_string(name)) return def;
  const H5Array a = f.array(name);
  return a.values.empty() ? def : a.values[0];
}

Mat6 matrix_or_zero(const H5Reader& f, const std::string& name, const std::vector<int>& inf,
                    const std::vector<int>& rad) {
  if (!f.has(name)) return Mat6::Zero();
  const Var v = var(f, name);
  const int ai = v.axis("influenced_dof", f, name), aj = v.axis("radiating_dof", f, name);
  Mat6 m = Mat6::Zero();
  std::vector<size_t> i(2);
  for (size_t p = 0; p < v.a.dims[ai]; ++p)
    for (size_t q = 0; q < v.a.dims[aj]; ++q) {
      i[ai] = p, i[aj] = q;
      m(inf[p], rad[q]) = v.at(i);
    }
  return m;
}
}  // namespace

Mat6 estimate_added_mass_inf(const HydroDatabase& db) {
  Mat6 sum = Mat6::Zero();
  for (int k = 0; k < db.nw(); ++k) {
    const double w = db.omega[k];
    Mat6 s = Mat6::Zero();
    for (size_t n = 0; n + 1 < db.irf_t.size(); ++n) {
      const double h = db.irf_t[n + 1] - db.irf_t[n];
      s += 0.5 * h *
           (db.irf[n] * std::sin(w * db.irf_t[n]) + db.irf[n + 1] * std::sin(w * db.irf_t[n + 1]));
    }
    sum += db.added_mass[k] + s / w;
  }
  return sum / db.nw();
}

HydroDatabase read_capytaine(const std::string& path) {
  H5Reader f(path);
  HydroDatabase db;
  db.source = path;
  db.rho = scalar_or(f, "rho", 1000);
  db.g = scalar_or(f, "g", 9.81);
  db.depth = scalar_or(f, "water_depth", INFINITY);
  db.omega = f.array("omega").values;
  db.beta = f.array("wave_direction").values;
  const std::vector<int> inf = dof_order(f, "influenced_dof"), rad = dof_order(f, "radiating_dof");
  db.added_mass = radiation(f, "added_mass", inf, rad);
  db.damping = radiation(f, "radiation_damping", inf, rad);
  if (f.has("excitation_force")) {
    db.excitation = force(f, "excitation_force", inf);
  } else {
    db.excitation = force(f, "diffraction_force", inf);
    db.excitation_fk = force(f, "Froude_Krylov_force", inf);
    for (size_t b = 0; b < db.excitation.size(); ++b)
      for (size_t k = 0; k < db.excitation[b].size(); ++k)
        db.excitation[b][k] += db.excitation_fk[b][k];
  }
  if (f.has("Froude_Krylov_force") && db.excitation_fk.empty())
    db.excitation_fk = force(f, "Froude_Krylov_force", inf);
  db.stiffness = matrix_or_zero(f, "hydrostatic_stiffness", inf, rad);
  db.mass = matrix_or_zero(f, "inertia_matrix", inf, rad);
  // Capytaine's frequencies need not be sorted.
  std::vector<size_t> order(db.omega.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(),
            [&](size_t a, size_t b) { return db.omega[a] < db.omega[b]; });
  auto permute = [&](auto& v) {
    auto c = v;
    for (size_t k = 0; k < order.size(); ++k) v[k] = c[order[k]];
  };
  permute(db.omega);
  permute(db.added_mass);
  permute(db.damping);
  for (auto& row : db.excitation) permute(row);
  for (auto& row : db.excitation_fk) permute(row);
  db.validate(path);
  impulse_response(db, kPi / (8 * db.omega.back()), 20 * 2 * kPi / db.omega.front());
  db.added_mass_inf = estimate_added_mass_inf(db);
  return db;
}

HydroDatabase read_database(const std::string& path) {
  {
    H5Reader f(path);
    if (f.has("body1/hydro_coeffs")) return read_bemio(path);
    if (!(f.has("added_mass") && f.has("omega")))
      throw InputError(path +
                       ": neither a BEMIO .h5 file (body1/hydro_coeffs) nor a Capytaine "
                       "NetCDF dataset (added_mass, omega)");
  }
  return read_capytaine(path);
}

}  // namespace bs::hydrodb
