"""The hydrodynamic database files: `buoyscope bem` on a coarse hemisphere writes a BEMIO .h5
that h5py reads with WEC-Sim's names, shapes, units attributes and normalisation; the same
coefficients written by this test as a WEC-Sim/Python-BEMIO style .h5 (1-D vectors) and as a
Capytaine NetCDF dataset (xarray, Capytaine 3's dimension order, complex split into re/im,
e^{-i w t}) import through `buoyscope database` with the same A, B and X.
    check_database_import.py BUOYSCOPE SOURCE_DIR WORK_DIR"""
import json
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np
import xarray as xr

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import checklib  # noqa: E402

exe, src, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
checks = checklib.Checks()
check = checks.check


def run(*args):
    return checklib.run(exe, *args).stdout


scenario = os.path.join(src, "tests/data/bem-hemisphere-coarse.toml")
db_path = os.path.join(work, "hemisphere.h5")
run("bem", scenario, "--out", db_path, "--omega", "2.6,3.4", "--modes", "surge,heave,pitch",
    "--periods", "6", "--steps-per-period", "60")

# 1. WEC-Sim's names, shapes, units and normalisation.
f = h5py.File(db_path, "r")
rho = f["simulation_parameters/rho"][0, 0]
g = f["simulation_parameters/g"][0, 0]
w = f["simulation_parameters/w"][:, 0]
check(f["simulation_parameters/w"].shape == (2, 1), "w is (Nf, 1)")
check(f["simulation_parameters/wave_dir"].attrs["units"] in ("deg", b"deg"), "wave_dir in deg")
check(f["simulation_parameters/water_depth"][()] in (b"infinite", "infinite"), "water_depth 'infinite'")
for name in ["body1/properties/cg", "body1/properties/cb", "body1/properties/disp_vol",
             "body1/hydro_coeffs/linear_restoring_stiffness",
             "body1/hydro_coeffs/added_mass/all", "body1/hydro_coeffs/added_mass/inf_freq",
             "body1/hydro_coeffs/radiation_damping/all",
             "body1/hydro_coeffs/radiation_damping/impulse_response_fun/K",
             "body1/hydro_coeffs/radiation_damping/impulse_response_fun/t",
             "body1/hydro_coeffs/excitation/re", "body1/hydro_coeffs/excitation/im",
             "body1/hydro_coeffs/excitation/mag", "body1/hydro_coeffs/excitation/phase",
             "body1/hydro_coeffs/excitation/froude-krylov/re",
             "body1/hydro_coeffs/excitation/scattering/re"]:
    check(name in f, f"{name} present")
    if name in f:
        check("units" in f[name].attrs and "description" in f[name].attrs, f"{name} has units and description")
# The mean drift coefficients: near field, and the far field from the linear wave field
# (Maruo's momentum conservation), free and fixed body; along the waves they are >= 0 in the far
# field (the body takes the momentum its scattering removes from the incident wave).
for name in ["body1/hydro_coeffs/mean_drift/pressure_integration/val",
             "body1/hydro_coeffs/mean_drift/momentum_conservation/val",
             "buoyscope/mean_drift_fixed/momentum_conservation"]:
    check(name in f and "units" in f[name].attrs, f"{name} present with units")
    if name in f:
        far = f[name][:]  # (6, Nb, Nf), / (rho g)
        check(far.shape == (6, 1, 2), f"{name} shape {far.shape}")
        if "momentum" in name:
            check(bool(np.all(far[0, 0, :] > 0)), f"{name}: surge part > 0 ({far[0, 0, :]})")
A = f["body1/hydro_coeffs/added_mass/all"][:] * rho                # (6, 6, Nf)
B = f["body1/hydro_coeffs/radiation_damping/all"][:] * rho * w     # B / (rho w)
X = (f["body1/hydro_coeffs/excitation/re"][:] + 1j * f["body1/hydro_coeffs/excitation/im"][:]) * rho * g
C = f["body1/hydro_coeffs/linear_restoring_stiffness"][:] * rho * g
check(A.shape == (6, 6, 2), f"added_mass/all shape {A.shape}")
check(X.shape == (6, 1, 2), f"excitation/re shape {X.shape}")
# Dimensional sanity: heave of a R = 1 m hemisphere, normalized as Hulme: A33 / (rho 2/3 pi) ~ 0.4-0.9.
norm = rho * 2 / 3 * np.pi
check(0.3 < A[2, 2, 0] / norm < 1.0, f"A33 normalized {A[2, 2, 0] / norm:.3f}")
check(abs(C[2, 2] / (rho * g * np.pi) - 1) < 0.02, f"C33 / (rho g pi R^2) = {C[2, 2] / (rho * g * np.pi):.4f}")
ref = json.loads(run("database", db_path))
check(ref["irf_back_transform_error"] < 0.02,
      f"K(t) back to B(w) within 2 %: {100 * ref['irf_back_transform_error']:.2f} %")

# 2. A Python-BEMIO style copy: 1-D vectors, scalars 0-d, the same normalisation.
bemio = os.path.join(work, "python-bemio.h5")
with h5py.File(bemio, "w") as o:
    o["simulation_parameters/rho"] = rho
    o["simulation_parameters/g"] = g
    o["simulation_parameters/w"] = w
    o["simulation_parameters/wave_dir"] = np.array([0.0])
    o["simulation_parameters/water_depth"] = "infinite"
    o["body1/properties/name"] = "hemisphere"
    hc = "body1/hydro_coeffs/"
    for k in ["linear_restoring_stiffness", "added_mass/all", "added_mass/inf_freq",
              "radiation_damping/all", "excitation/re", "excitation/im"]:
        o[hc + k] = f[hc + k][:]

# 3. The same coefficients as a Capytaine 3 NetCDF dataset (dimensional, e^{-i w t}).
dofs = ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]
order = [2, 0, 1, 5, 3, 4]  # DOF labels in another order than the program's, to be undone
lab = [dofs[i] for i in order]
Ac = np.transpose(A, (2, 0, 1))[:, order][:, :, order]             # (omega, influenced, radiating)
Bc = np.transpose(B, (2, 0, 1))[:, order][:, :, order]
Xc = np.conj(np.transpose(X, (2, 1, 0)))[:, :, order]              # (omega, direction, influenced)
ds = xr.Dataset(
    {"added_mass": (("omega", "influenced_dof", "radiating_dof"), Ac),
     "radiation_damping": (("omega", "influenced_dof", "radiating_dof"), Bc),
     "excitation_force": (("complex", "omega", "wave_direction", "influenced_dof"),
                          np.stack([Xc.real, Xc.imag])),
     "hydrostatic_stiffness": (("influenced_dof", "radiating_dof"), C[order][:, order])},
    coords={"omega": w, "wave_direction": [0.0], "influenced_dof": lab,
            "radiating_dof": lab, "complex": ["re", "im"], "rho": rho, "g": g})
nc = os.path.join(work, "capytaine.nc")
ds.to_netcdf(nc, engine="netcdf4")

for path in [bemio, nc]:
    got = json.loads(run("database", path))
    for key in ["added_mass", "damping", "excitation_re", "excitation_im", "stiffness"]:
        a, b = np.array(got[key]), np.array(ref[key])
        err = np.max(np.abs(a - b)) / max(np.max(np.abs(b)), 1e-30)
        check(err < 1e-9, f"{os.path.basename(path)} {key}: relative difference {err:.2e}")
    print(f"{os.path.basename(path)}: A, B, X, C equal to the bem file's")

# 4. A file of neither layout is refused naming it.
bad = os.path.join(work, "bad.h5")
with h5py.File(bad, "w") as o:
    o["x"] = 1.0
r = subprocess.run([exe, "database", bad], capture_output=True, text=True)
check(r.returncode == 2 and "neither a BEMIO" in r.stderr, f"bad file: exit {r.returncode}, {r.stderr.strip()}")

checks.finish()
