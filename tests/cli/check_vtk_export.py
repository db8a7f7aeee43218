"""ParaView export read back with VTK's own reader (python3-vtk9): `simulate --export vtk` for the
froude-krylov model (incident-sea grid) and a short weak-scatterer run (free-surface grid and
source points), and buoyscope.VtkSeries from Python. Every file of run.pvd is opened with
vtkXMLPolyDataReader (vtkPVDReader where this VTK has it, else the collection parsed); checked:
the times of the collection, point and cell counts, the arrays and their lengths, the pendulum
arm length, calm-water hydrostatic pressure on the wetted panels at t = 0, the incident elevation
of the surface grid against the module's, and non-zero source strengths.
Usage: check_vtk_export.py BUOYSCOPE_EXE SOURCE_DIR OUT_DIR (PYTHONPATH = build/python)."""
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

import buoyscope as bs

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from checklib import Checks  # noqa: E402

exe, root, out = sys.argv[1], sys.argv[2], sys.argv[3]
scen = root + "/assets/scenarios/default.toml"
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
checks = Checks("check_vtk_export", verbose=True)
check = checks.check


def read(path):
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    check(r.GetErrorCode() == 0, f"{os.path.basename(path)} reads without error")
    return r.GetOutput()


def point_array(poly, name):
    a = poly.GetPointData().GetArray(name)
    return None if a is None else vtk_to_numpy(a)


def collection(vtk_dir):
    """(time, part, name, file) of run.pvd; vtkPVDReader too when available."""
    tree = ET.parse(vtk_dir + "/run.pvd")
    check(tree.getroot().get("type") == "Collection", "run.pvd is a VTK Collection")
    sets = [(float(d.get("timestep")), int(d.get("part")), d.get("name"), d.get("file"))
            for d in tree.getroot().iter("DataSet")]
    if hasattr(vtk, "vtkPVDReader"):
        r = vtk.vtkPVDReader()
        r.SetFileName(vtk_dir + "/run.pvd")
        r.Update()
        check(r.GetNumberOfTimeSteps() == len({s[0] for s in sets}), "vtkPVDReader time steps")
    else:
        print("note: this VTK has no vtkPVDReader (ParaView's); run.pvd parsed instead")
    return sets


def check_run(run_dir, model, times):
    sets = collection(run_dir + "/vtk")
    got = sorted({s[0] for s in sets})
    check(np.allclose(got, times, atol=1e-9), f"{model}: collection times {got[:4]}... = export times")
    names = {s[2] for s in sets}
    want = {"hull", "wetted", "pendulum", "surface"} | ({"sources"} if model == "weak-scatterer"
                                                        else set())
    check(names == want, f"{model}: pieces {sorted(names)}")
    sim = bs.Simulation(run_dir + "/scenario.resolved.toml")
    sigma_max = 0.0
    for t, part, name, f in sets:
        poly = read(run_dir + "/vtk/" + f)
        n, cells = poly.GetNumberOfPoints(), poly.GetNumberOfCells()
        if name == "hull":
            check(n > 100 and poly.GetNumberOfPolys() == cells and
                  len(point_array(poly, "submerged")) == n, f"{f}: hull {n} points, {cells} triangles")
        elif name == "wetted":
            p = vtk_to_numpy(poly.GetCellData().GetArray("pressure"))
            a = vtk_to_numpy(poly.GetCellData().GetArray("area"))
            check(cells > 10 and len(p) == cells and len(a) == cells and np.all(a > 0),
                  f"{f}: {cells} wetted panels with pressure and area")
            check(np.all(np.isfinite(p)), f"{f}: finite pressures")
            # Calm water at t = 0 (the ramp): p = -rho g z at each centroid (froude-krylov; the
            # weak-scatterer's total pressure also holds the impulsive part of the start).
            if t == 0.0 and model == "froude-krylov":
                pts = vtk_to_numpy(poly.GetPoints().GetData())
                zc = []
                for c in range(cells):
                    ids = poly.GetCell(c).GetPointIds()
                    zc.append(np.mean([pts[ids.GetId(k)][2] for k in range(ids.GetNumberOfIds())]))
                zc = np.array(zc)
                err = np.max(np.abs(p + 1000 * 9.81 * zc)) / (1000 * 9.81 * 0.25)
                check(err < 0.05, f"{f}: hydrostatic pressure at t = 0 (error {err:.3g} of rho g R)")
        elif name == "pendulum":
            pts = vtk_to_numpy(poly.GetPoints().GetData())
            arm = np.linalg.norm(pts[1] - pts[0])
            check(n == 2 and poly.GetNumberOfLines() == 1 and poly.GetNumberOfVerts() == 1 and
                  abs(arm - 0.20) < 1e-9 and list(point_array(poly, "mass")) == [0.0, 1.0],
                  f"{f}: pendulum arm {arm:.6f} m")
        elif name == "surface":
            arrays = {poly.GetPointData().GetArrayName(i)
                      for i in range(poly.GetPointData().GetNumberOfArrays())}
            check(arrays == {"elevation", "incident_elevation", "disturbance_elevation",
                             "disturbance_potential", "source_strength"} and
                  all(len(point_array(poly, a)) == n for a in arrays) and
                  poly.GetNumberOfPolys() > 0, f"{f}: surface {n} points, arrays complete")
            pts = vtk_to_numpy(poly.GetPoints().GetData())
            e = point_array(poly, "elevation")
            check(np.allclose(pts[:, 2], e, atol=1e-8), f"{f}: points at the total elevation")
            inc = sim.incident_elevation(pts[:, 0], pts[:, 1], t)
            check(np.allclose(point_array(poly, "incident_elevation"), inc, atol=1e-9),
                  f"{f}: incident elevation = the model's incident sea")
            if model == "froude-krylov":
                check(np.allclose(point_array(poly, "disturbance_elevation"), 0.0),
                      f"{f}: no disturbance without a free-surface solution")
        elif name == "sources":
            s = point_array(poly, "source_strength")
            check(n > 0 and poly.GetNumberOfVerts() == n and len(s) == n,
                  f"{f}: {n} source points")
            sigma_max = max(sigma_max, float(np.max(np.abs(s))))
    if model == "weak-scatterer":
        check(sigma_max > 0, f"weak-scatterer: source strengths non-zero (max {sigma_max:.3g})")


# froude-krylov: 2 s at 5 frames/s (every 4th output sample).
fk = out + "/fk"
r = subprocess.run([exe, "simulate", scen, "--out", fk, "--duration", "2", "--export", "vtk",
                    "--export-rate", "5", "--progress", "none"], capture_output=True, text=True)
check(r.returncode == 0, f"simulate --export vtk exits 0 ({r.stderr.strip()[-200:]})")
check_run(fk, "froude-krylov", [0.2 * k for k in range(11)])

# weak-scatterer, coarse and short.
ws = out + "/ws"
r = subprocess.run([exe, "simulate", scen, "--out", ws, "--duration", "0.2", "--export", "vtk",
                    "--set", "hydro.model=weak-scatterer", "--set", "hull.radial_sections=8",
                    "--set", "hull.vertical_sections=4", "--set",
                    "hydro.bim.nodes_per_wavelength=10", "--set", "hydro.bim.inner_radius=0.5",
                    "--set", "hydro.bim.beach_width=0.5", "--set", "waves.ramp_periods=0",
                    "--progress", "none"], capture_output=True, text=True)
check(r.returncode == 0, f"weak-scatterer --export vtk exits 0 ({r.stderr.strip()[-200:]})")
check_run(ws, "weak-scatterer", [0.05 * k for k in range(5)])

# From Python: VtkSeries, frames at given times; the incident elevation on the grid is the
# module's own wave field (a run with markers samples it independently at the tracer points).
py_dir = out + "/py/vtk"
sim = bs.Simulation(scen, set=["waves.type=jonswap", "waves.components=20"])
with bs.VtkSeries(py_dir) as v:
    for k in range(4):
        v.add(sim, t=5.0 + 0.25 * k)
check(v.frames == 4, "VtkSeries wrote 4 frames")
sets = collection(py_dir)
check(sorted({s[0] for s in sets}) == [5.0, 5.25, 5.5, 5.75], "VtkSeries times")
surf = read(py_dir + "/" + [s[3] for s in sets if s[2] == "surface"][0])
pts = vtk_to_numpy(surf.GetPoints().GetData())
check(surf.GetNumberOfPoints() >= 17 * 17 and
      np.allclose(pts[:, 2], sim.incident_elevation(pts[:, 0], pts[:, 1], 5.0), atol=1e-9),
      "VtkSeries surface grid on the irregular incident sea")
try:
    v.add(sim, t=1.0)
    check(False, "VtkSeries refuses a time before the last step")
except bs.InputError as e:
    check("before the last solver step" in str(e), f"VtkSeries earlier t: {e}")

checks.finish()
