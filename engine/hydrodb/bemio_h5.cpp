// The database as a BEMIO HDF5 file; see bemio_h5.hpp.
#include "hydrodb/bemio_h5.hpp"

#include "core/error.hpp"
#include "hydrodb/h5_arrays.hpp"

namespace bs::hydrodb {
namespace {
const std::string kBody = "body1/";
const std::string kCoeffs = "body1/hydro_coeffs/";

std::vector<double> column(const std::vector<double>& v) {
  return v;
}

// (6, 6, n) from one 6x6 matrix per entry, each scaled by scale(k).
template <class F>
std::vector<double> stack(const std::vector<Mat6>& m, F scale) {
  const size_t n = m.size();
  std::vector<double> v(36 * n);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (size_t k = 0; k < n; ++k) v[(i * 6 + j) * n + k] = m[k](i, j) * scale(k);
  return v;
}

std::vector<double> flat(const Mat6& m, double scale) {
  std::vector<double> v(36);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) v[i * 6 + j] = m(i, j) * scale;
  return v;
}

// (6, nb, nw) of one part of complex vectors [beta][omega].
template <class F>
std::vector<double> per_heading(const HydroDatabase& db, const std::vector<std::vector<Vec6c>>& x,
                                F part) {
  const size_t nb = db.beta.size(), nw = db.omega.size();
  std::vector<double> v(6 * nb * nw);
  for (int i = 0; i < 6; ++i)
    for (size_t b = 0; b < nb; ++b)
      for (size_t k = 0; k < nw; ++k) v[(i * nb + b) * nw + k] = part(x[b][k](i));
  return v;
}

std::vector<std::vector<Vec6c>> as_complex(const std::vector<std::vector<Vec6>>& x) {
  std::vector<std::vector<Vec6c>> c(x.size());
  for (size_t b = 0; b < x.size(); ++b)
    for (const Vec6& v : x[b]) c[b].push_back(v.cast<Cplx>());
  return c;
}

void write_excitation(H5Writer& f, const HydroDatabase& db, double rg) {
  const std::vector<size_t> dims{6, db.beta.size(), db.omega.size()};
  const auto& X = db.excitation;
  const std::string n = " of excitation force (normalized by rho*g), per unit wave amplitude";
  f.array(kCoeffs + "excitation/re", dims,
          per_heading(db, X, [&](Cplx z) { return z.real() / rg; }), "N", "Real component" + n);
  f.array(kCoeffs + "excitation/im", dims,
          per_heading(db, X, [&](Cplx z) { return z.imag() / rg; }), "N",
          "Imaginary component" + n + "; time convention e^{+i w t}");
  f.array(kCoeffs + "excitation/mag", dims,
          per_heading(db, X, [&](Cplx z) { return std::abs(z) / rg; }), "N", "Magnitude" + n);
  f.array(kCoeffs + "excitation/phase", dims,
          per_heading(db, X, [](Cplx z) { return std::arg(z); }), "rad",
          "Phase angle of excitation force (a crest at the body origin at t = 0)");
  if (!db.excitation_fk.empty()) {
    std::vector<std::vector<Vec6c>> sc = db.excitation;
    for (size_t b = 0; b < sc.size(); ++b)
      for (size_t k = 0; k < sc[b].size(); ++k) sc[b][k] -= db.excitation_fk[b][k];
    for (const auto& [part, x] : {std::pair<std::string, const std::vector<std::vector<Vec6c>>*>{
                                      "froude-krylov", &db.excitation_fk},
                                  {"scattering", &sc}}) {
      const std::string d =
          " of the " + part + " part of the excitation force (normalized by rho*g)";
      f.array(kCoeffs + "excitation/" + part + "/re", dims,
              per_heading(db, *x, [&](Cplx z) { return z.real() / rg; }), "N",
              "Real component" + d);
      f.array(kCoeffs + "excitation/" + part + "/im", dims,
              per_heading(db, *x, [&](Cplx z) { return z.imag() / rg; }), "N",
              "Imaginary component" + d);
      f.array(kCoeffs + "excitation/" + part + "/mag", dims,
              per_heading(db, *x, [&](Cplx z) { return std::abs(z) / rg; }), "N", "Magnitude" + d);
      f.array(kCoeffs + "excitation/" + part + "/phase", dims,
              per_heading(db, *x, [](Cplx z) { return std::arg(z); }), "rad", "Phase angle" + d);
    }
  }
  auto drift = [&](const std::string& name, const std::vector<std::vector<Vec6>>& d,
                   const std::string& what) {
    if (d.empty()) return;
    f.array(name, dims, per_heading(db, as_complex(d), [&](Cplx z) { return z.real() / rg; }),
            "N/m^2",
            "Mean drift force per squared wave amplitude, " + what + " (normalized by rho*g)");
  };
  drift(kCoeffs + "mean_drift/pressure_integration/val", db.drift_free_near,
        "free body, near field (pressure integration with the quadratic terms)");
  drift(kCoeffs + "mean_drift/control_surface/val", db.drift_free_far,
        "free body, far field (momentum flux through a control circle; 0 when not computed)");
  drift(kCoeffs + "mean_drift/momentum_conservation/val", db.drift_free_maruo,
        "free body, far field (Maruo's momentum conservation from the linear wave field; NaN "
        "where the free-surface grid's inner region left no annulus beyond 2 hull radii for it)");
  drift("buoyscope/mean_drift_fixed/momentum_conservation", db.drift_fixed_maruo,
        "fixed body, far field (Maruo's momentum conservation from the linear wave field; NaN "
        "where it was not computed)");
  drift("buoyscope/mean_drift_fixed/near", db.drift_fixed_near,
        "fixed body, near field (pressure integration with the quadratic terms)");
  drift("buoyscope/mean_drift_fixed/far", db.drift_fixed_far,
        "fixed body, far field (momentum flux; 0 when not computed)");
  drift("buoyscope/mean_drift_fixed/froude_krylov", db.drift_fixed_fk,
        "fixed body, the Froude-Krylov part of the near field (incident pressure and "
        "hydrostatics on the wetted surface under the incident wave)");
  drift("buoyscope/mean_drift_free/froude_krylov", db.drift_free_fk,
        "free body, the Froude-Krylov part of the near field (incident pressure and "
        "hydrostatics on the instantaneous wetted surface under the incident wave)");
}

void write_extras(H5Writer& f, const HydroDatabase& db) {
  const size_t nb = db.beta.size(), nw = db.omega.size();
  f.array("buoyscope/mass_matrix", {6, 6}, flat(db.mass, 1.0), "kg, kg m, kg m^2",
          "Rigid-body mass matrix about the body origin (SI, not normalized)");
  f.array("buoyscope/external_stiffness", {6, 6}, flat(db.external_stiffness, 1.0), "N/m, N m",
          "Linear external stiffness of the scenario (soft mooring), in the RAO");
  f.array("buoyscope/external_damping", {6, 6}, flat(db.external_damping, 1.0), "N s/m",
          "Linear external damping of the scenario (soft mooring), in the RAO");
  std::vector<std::vector<Vec6c>> rao(nb);
  for (size_t b = 0; b < nb; ++b)
    for (size_t k = 0; k < nw; ++k)
      rao[b].push_back(db.rao(static_cast<int>(k), static_cast<int>(b)));
  f.array("buoyscope/rao/re", {6, nb, nw}, per_heading(db, rao, [](Cplx z) { return z.real(); }),
          "m/m, rad/m", "Free-body response per unit wave amplitude, real part (e^{+i w t})");
  f.array("buoyscope/rao/im", {6, nb, nw}, per_heading(db, rao, [](Cplx z) { return z.imag(); }),
          "m/m, rad/m", "Free-body response per unit wave amplitude, imaginary part");
  std::vector<double> wn(6);
  for (int j = 0; j < 6; ++j) wn[j] = natural_frequency(db, j);
  f.array("buoyscope/natural_frequency", {6, 1}, wn, "rad/s",
          "Undamped natural frequency of each mode from C_jj and M_jj + A_jj(w) (0: no stiffness)");
  if (!db.irf.empty()) {
    const IrfCheck c = check_impulse_response(db);
    f.array("buoyscope/irf_back_transform_error", {1, 1}, {c.max_relative_error}, "",
            "Largest error of int K(t) cos(w t) dt against B(w) at the table frequencies, relative "
            "to the largest B of the modes");
  }
  if (!db.source.empty()) f.text("buoyscope/source", db.source);
  f.array("buoyscope/axisymmetric", {1, 1}, {db.axisymmetric ? 1.0 : 0.0}, "",
          "1: a body of revolution about z (other wave directions by turning the table's)");
}
}  // namespace

void write_bemio(const HydroDatabase& db, const std::string& path) {
  db.validate(path);
  H5Writer f(path);
  const double rho = db.rho, rg = db.rho * db.g;
  const size_t nw = db.omega.size(), nb = db.beta.size();
  f.text("bem_data/code", "buoyscope");
  f.array("simulation_parameters/scaled", {1, 1}, {0.0}, "", "Data is not scaled by rho*g");
  f.array("simulation_parameters/g", {1, 1}, {db.g}, "m/s^2", "Gravitational acceleration");
  f.array("simulation_parameters/rho", {1, 1}, {rho}, "kg/m^3", "Water density");
  std::vector<double> T(nw), dir(nb);
  for (size_t k = 0; k < nw; ++k) T[k] = 2 * kPi / db.omega[k];
  for (size_t b = 0; b < nb; ++b) dir[b] = db.beta[b] / kDegToRad;
  f.array("simulation_parameters/T", {nw, 1}, T, "s", "Wave periods");
  f.array("simulation_parameters/w", {nw, 1}, column(db.omega), "rad/s", "Wave frequencies");
  if (std::isfinite(db.depth))
    f.array("simulation_parameters/water_depth", {1, 1}, {db.depth}, "m", "Water depth");
  else
    f.text("simulation_parameters/water_depth", "infinite");
  f.array("simulation_parameters/wave_dir", {nb, 1}, dir, "deg", "Wave direction");
  f.text(kBody + "properties/name", db.body);
  f.array(kBody + "properties/body_number", {1, 1}, {1.0}, "",
          "Number of rigid body from the BEM simulation");
  f.array(kBody + "properties/cg", {3, 1}, {db.cg.x(), db.cg.y(), db.cg.z()}, "m",
          "Center of gravity");
  f.array(kBody + "properties/cb", {3, 1}, {db.cb.x(), db.cb.y(), db.cb.z()}, "m",
          "Center of buoyancy");
  f.array(kBody + "properties/disp_vol", {1, 1}, {db.volume}, "m^3", "Displaced volume");
  f.array(kBody + "properties/dof", {1, 1}, {6.0}, "", "Degrees of freedom");
  f.array(kBody + "properties/dof_start", {1, 1}, {1.0}, "", "Index of the body's first DOF");
  f.array(kBody + "properties/dof_end", {1, 1}, {6.0}, "", "Index of the body's last DOF");
  f.array(kCoeffs + "linear_restoring_stiffness", {6, 6}, flat(db.stiffness, 1 / rg), "N/m",
          "Hydrostatic stiffness matrix (normalized by rho*g), about the body origin");
  f.array(kCoeffs + "added_mass/all", {6, 6, nw},
          stack(db.added_mass, [&](size_t) { return 1 / rho; }), "kg",
          "Added mass (normalized by rho); frequency is the third dimension");
  f.array(kCoeffs + "added_mass/inf_freq", {6, 6}, flat(db.added_mass_inf, 1 / rho), "kg",
          "Infinite frequency added mass (normalized by rho)");
  f.array(kCoeffs + "radiation_damping/all", {6, 6, nw},
          stack(db.damping, [&](size_t k) { return 1 / (rho * db.omega[k]); }), "N-s/m",
          "Radiation damping (normalized by rho*w); frequency is the third dimension");
  if (!db.irf.empty()) {
    f.array(kCoeffs + "radiation_damping/impulse_response_fun/K", {6, 6, db.irf.size()},
            stack(db.irf, [&](size_t) { return 1 / rho; }), "",
            "Impulse response function (normalized by rho); time is the third dimension");
    f.array(kCoeffs + "radiation_damping/impulse_response_fun/t", {db.irf_t.size(), 1},
            column(db.irf_t), "s", "Time vector for the impulse response function");
  }
  write_excitation(f, db, rg);
  write_extras(f, db);
  f.commit();
}

namespace {
// A dataset of n values in any shape of n entries ((n), (n, 1), (1, n)).
std::vector<double> vector_of(const H5Reader& f, const std::string& name, size_t n) {
  H5Array a = f.array(name);
  if (n > 0 && a.size() != n)
    throw InputError(f.path() + ": " + name + " has " + std::to_string(a.size()) +
                     " values, expected " + std::to_string(n));
  return a.values;
}

// A (6, m, n) dataset; InputError naming the shape otherwise.
H5Array cube(const H5Reader& f, const std::string& name, size_t m, size_t n) {
  H5Array a = f.array(name);
  if (a.dims.size() != 3 || a.dims[0] != 6 || a.dims[1] != m || a.dims[2] != n)
    throw InputError(f.path() + ": " + name + " must have the shape (6, " + std::to_string(m) +
                     ", " + std::to_string(n) + ")");
  return a;
}

Mat6 matrix6(const H5Reader& f, const std::string& name, double scale) {
  const std::vector<double> v = vector_of(f, name, 36);
  Mat6 M;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) M(i, j) = v[i * 6 + j] * scale;
  return M;
}

std::vector<Mat6> matrices(const H5Array& a, const std::vector<double>& scale) {
  const size_t n = a.dims[2];
  std::vector<Mat6> m(n);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (size_t k = 0; k < n; ++k) m[k](i, j) = a.values[(i * 6 + j) * n + k] * scale[k];
  return m;
}

Vec3 vec3(const H5Reader& f, const std::string& name) {
  const std::vector<double> v = vector_of(f, name, 3);
  return Vec3(v[0], v[1], v[2]);
}
}  // namespace

HydroDatabase read_bemio(const std::string& path) {
  H5Reader f(path);
  HydroDatabase db;
  db.source = path;
  if (f.has("buoyscope/source") && f.is_string("buoyscope/source"))
    db.made_by = f.text("buoyscope/source");
  if (f.has("simulation_parameters/rho")) db.rho = vector_of(f, "simulation_parameters/rho", 1)[0];
  if (f.has("simulation_parameters/g")) db.g = vector_of(f, "simulation_parameters/g", 1)[0];
  if (f.has("simulation_parameters/water_depth") &&
      !f.is_string("simulation_parameters/water_depth"))
    db.depth = vector_of(f, "simulation_parameters/water_depth", 1)[0];
  if (f.has(kBody + "properties/name") && f.is_string(kBody + "properties/name"))
    db.body = f.text(kBody + "properties/name");
  db.omega = vector_of(f, "simulation_parameters/w", 0);
  for (double d : vector_of(f, "simulation_parameters/wave_dir", 0))
    db.beta.push_back(d * kDegToRad);
  const size_t nw = db.omega.size(), nb = db.beta.size();
  const double rho = db.rho, rg = db.rho * db.g;
  db.stiffness = matrix6(f, kCoeffs + "linear_restoring_stiffness", rg);
  db.added_mass =
      matrices(cube(f, kCoeffs + "added_mass/all", 6, nw), std::vector<double>(nw, rho));
  db.added_mass_inf = matrix6(f, kCoeffs + "added_mass/inf_freq", rho);
  std::vector<double> bscale(nw);
  for (size_t k = 0; k < nw; ++k) bscale[k] = rho * db.omega[k];
  db.damping = matrices(cube(f, kCoeffs + "radiation_damping/all", 6, nw), bscale);
  const H5Array re = cube(f, kCoeffs + "excitation/re", nb, nw);
  const H5Array im = cube(f, kCoeffs + "excitation/im", nb, nw);
  db.excitation.assign(nb, std::vector<Vec6c>(nw, Vec6c::Zero()));
  for (int i = 0; i < 6; ++i)
    for (size_t b = 0; b < nb; ++b)
      for (size_t k = 0; k < nw; ++k) {
        const size_t q = (i * nb + b) * nw + k;
        db.excitation[b][k](i) = Cplx(re.values[q], im.values[q]) * rg;
      }
  const std::string fk = kCoeffs + "excitation/froude-krylov/";
  if (f.has(fk + "re") && f.has(fk + "im")) {
    const H5Array fr = cube(f, fk + "re", nb, nw), fi = cube(f, fk + "im", nb, nw);
    db.excitation_fk.assign(nb, std::vector<Vec6c>(nw, Vec6c::Zero()));
    for (int i = 0; i < 6; ++i)
      for (size_t b = 0; b < nb; ++b)
        for (size_t k = 0; k < nw; ++k) {
          const size_t q = (i * nb + b) * nw + k;
          db.excitation_fk[b][k](i) = Cplx(fr.values[q], fi.values[q]) * rg;
        }
  }
  auto drift = [&](const std::string& name, std::vector<std::vector<Vec6>>& out) {
    if (!f.has(name)) return;
    const H5Array a = cube(f, name, nb, nw);
    out.assign(nb, std::vector<Vec6>(nw, Vec6::Zero()));
    for (int i = 0; i < 6; ++i)
      for (size_t b = 0; b < nb; ++b)
        for (size_t k = 0; k < nw; ++k) out[b][k](i) = a.values[(i * nb + b) * nw + k] * rg;
  };
  drift(kCoeffs + "mean_drift/pressure_integration/val", db.drift_free_near);
  drift(kCoeffs + "mean_drift/control_surface/val", db.drift_free_far);
  drift(kCoeffs + "mean_drift/momentum_conservation/val", db.drift_free_maruo);
  drift("buoyscope/mean_drift_fixed/momentum_conservation", db.drift_fixed_maruo);
  drift("buoyscope/mean_drift_fixed/near", db.drift_fixed_near);
  drift("buoyscope/mean_drift_fixed/far", db.drift_fixed_far);
  drift("buoyscope/mean_drift_fixed/froude_krylov", db.drift_fixed_fk);
  drift("buoyscope/mean_drift_free/froude_krylov", db.drift_free_fk);
  const std::string irf = kCoeffs + "radiation_damping/impulse_response_fun/";
  if (f.has(irf + "K") && f.has(irf + "t")) {
    db.irf_t = vector_of(f, irf + "t", 0);
    db.irf =
        matrices(cube(f, irf + "K", 6, db.irf_t.size()), std::vector<double>(db.irf_t.size(), rho));
  }
  if (f.has(kBody + "properties/cg")) db.cg = vec3(f, kBody + "properties/cg");
  if (f.has(kBody + "properties/cb")) db.cb = vec3(f, kBody + "properties/cb");
  if (f.has(kBody + "properties/disp_vol"))
    db.volume = vector_of(f, kBody + "properties/disp_vol", 1)[0];
  if (f.has("buoyscope/mass_matrix")) db.mass = matrix6(f, "buoyscope/mass_matrix", 1.0);
  if (f.has("buoyscope/axisymmetric"))
    db.axisymmetric = vector_of(f, "buoyscope/axisymmetric", 1)[0] != 0;
  if (f.has("buoyscope/external_stiffness"))
    db.external_stiffness = matrix6(f, "buoyscope/external_stiffness", 1.0);
  if (f.has("buoyscope/external_damping"))
    db.external_damping = matrix6(f, "buoyscope/external_damping", 1.0);
  db.validate(path);
  return db;
}

}  // namespace bs::hydrodb
