"""The rough edges of the Python module, each checked: state()['state_vector'] is the solver's
packed vector while state()['y'] and sample()['y'] are the lateral position; the time-series
columns of Python are the CSV's (and columns() gives their units as timeseries.columns.csv);
run(progress=...) reports the run's progress and warns about a too-short analysis window;
render() without a size takes the open VideoWriter's, and a frame of another size names both;
every public function, class and method has a docstring beyond its signature (help() reads like
a reference), can_render and embedded are documented; incident_elevation is the incident sea;
an irregular sea through the module equals simulate's.
Usage: check_usability.py BUOYSCOPE_EXE SOURCE_DIR OUT_DIR (PYTHONPATH = build/python)."""
import csv
import inspect
import json
import os
import shutil
import subprocess
import sys
import warnings

import numpy as np

import buoyscope as bs

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from checklib import Checks  # noqa: E402

exe, root, out = sys.argv[1], sys.argv[2], sys.argv[3]
scen = root + "/assets/scenarios/default.toml"
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
checks = Checks("check_usability", verbose=True)
check = checks.check


# state()["state_vector"] vs the lateral position y.
sim = bs.Simulation(scen, set=["initial.position=[0.0, 0.3, 0.0]"])
sim.advance_to(0.5)
st, sm = sim.state(), sim.sample()
check("state_vector" in st and len(st["state_vector"]) > 13, "state() has state_vector")
check(st["y"] == sm["y"] and abs(st["y"] - sm["position"][1]) == 0 and abs(st["y"] - 0.3) < 0.05,
      f"state()['y'] is the lateral position ({st['y']:.4f} m), as in sample()")

# One column list: Python, the CSV header and timeseries.columns.csv.
run_dir = out + "/run"
r = subprocess.run([exe, "simulate", scen, "--out", run_dir, "--duration", "1", "--progress",
                    "none"], capture_output=True, text=True)
check(r.returncode == 0, "simulate runs")
header = open(run_dir + "/timeseries.csv").readline().strip().split(",")
ts = sim.timeseries()
check(header == list(bs.Simulation.columns) and set(ts.keys()) == set(header),
      f"Python columns = CSV header ({len(header)} columns)")
with open(run_dir + "/timeseries.columns.csv", newline="") as f:
    desc = list(csv.DictReader(f))
mod = bs.columns()
check([d["name"] for d in desc] == header and
      [(d["name"], d["unit"], d["description"]) for d in desc] ==
      [(c["name"], c["unit"], c["description"]) for c in mod],
      "timeseries.columns.csv = buoyscope.columns() (name, unit, description)")
units = {d["name"]: d["unit"] for d in desc}
check(units["t"] == "s" and units["z"] == "m" and units["pto_power"] == "W" and
      units["wave_elevation"] == "m", "units in the column description")
we = [d for d in desc if d["name"] == "wave_elevation"][0]["description"]
check("hull" in we and "x, y" in we, f"wave_elevation documented: {we}")

# run(progress=...) and the short-window warning.
calls = []
s2 = bs.Simulation(scen)
with warnings.catch_warnings(record=True) as w:
    warnings.simplefilter("always")
    summ = s2.run(2.0, progress=lambda t, T: calls.append((t, T)))
check(len(calls) == 41 and calls[-1][0] == 2.0 and all(T == 2.0 for _, T in calls) and
      all(b[0] > a[0] for a, b in zip(calls, calls[1:])),
      f"progress callback at every 1 % (each of the 41 samples): {len(calls)} calls, last t = "
      f"{calls[-1][0] if calls else None}")
check("window_warning" in summ and any("analysis window" in str(x.message) for x in w),
      "a too-short run warns (summary and UserWarning)")
with warnings.catch_warnings(record=True) as w:
    warnings.simplefilter("always")
    long_summ = bs.Simulation(scen).run(16.0)
check("window_warning" not in long_summ and not w, "a long enough run does not warn")
try:
    bs.Simulation(scen).run(1.0, progress=3)
    check(False, "progress must be callable")
except bs.InputError as e:
    check("progress" in str(e), f"progress=3 rejected: {e}")

# render() size from the open VideoWriter; a wrong size names both.
if bs.can_render:
    s3 = bs.Simulation(scen)
    with bs.VideoWriter(out + "/v.mp4", 320, 180) as v:
        img = s3.render(t=0.5)
        check(img.shape == (180, 320, 3), f"render() inside VideoWriter(320x180): {img.shape}")
        v.add(img)
        big = s3.render(t=0.6, width=640, height=360)
        try:
            v.add(big)
            check(False, "a 640x360 frame into a 320x180 video is refused")
        except bs.InputError as e:
            check("640x360" in str(e) and "320x180" in str(e), f"size error names both: {e}")
    check(s3.render(t=0.7).shape == (720, 1280, 3), "without a VideoWriter: render.width x height")

# Docstrings: every public name and every method.
missing = []


def doc_text(obj):
    d = inspect.getdoc(obj) or ""
    lines = [l for l in d.splitlines() if l.strip()]
    # pybind11 puts the signature first; the rest must say something.
    return [l for l in lines if not l.startswith(getattr(obj, "__name__", "?") + "(")]


for name in dir(bs):
    if name.startswith("_"):
        continue
    obj = getattr(bs, name)
    if inspect.isclass(obj):
        if not doc_text(obj):
            missing.append(name)
        for m, f in vars(obj).items():
            if m.startswith("_") and m not in ("__init__", "__getitem__", "__setitem__",
                                               "__enter__", "__exit__", "__contains__", "__len__"):
                continue
            if callable(f) or isinstance(f, property):
                target = f.fget if isinstance(f, property) else f
                if not (inspect.getdoc(target) or "").strip() or (
                        callable(f) and not isinstance(f, property) and not doc_text(f)):
                    missing.append(f"{name}.{m}")
    elif callable(obj) and not doc_text(obj):
        missing.append(name)
check(not missing, f"docstrings everywhere (missing: {missing})")
check("can_render" in bs.__doc__ and "embedded" in bs.__doc__, "module doc names can_render, embedded")
check(bs.embedded is False and isinstance(bs.can_render, bool), "embedded False here")
check("run(" in inspect.getdoc(bs.Simulation.run) and "summary" in inspect.getdoc(bs.Simulation.run),
      "help(Simulation.run) explains it")

# The incident sea and an irregular run: module = simulate.
s4 = bs.Simulation(scen, set=["waves.type=jonswap", "waves.components=30", "waves.seed=4"])
summ = s4.run(3.0)
x = np.array([0.0, 1.0, -2.5]); y = np.array([0.0, 0.5, 3.0])
e = s4.incident_elevation(x, y, 3.0)
check(e.shape == (3,) and np.all(np.abs(e) < 0.2) and np.any(e != 0), "incident_elevation")
ts4 = s4.timeseries()
k = int(np.argmin(np.abs(ts4["t"] - 3.0)))
check(abs(s4.incident_elevation(np.array([ts4["x"][k]]), np.array([ts4["y"][k]]), ts4["t"][k])[0]
          - ts4["wave_elevation"][k]) < 1e-12, "wave_elevation column = incident sea at the hull")
irr = out + "/irr"
subprocess.run([exe, "simulate", scen, "--out", irr, "--duration", "3", "--progress", "none",
                "--set", "waves.type=jonswap", "--set", "waves.components=30", "--set",
                "waves.seed=4"], check=True, capture_output=True)
cli = json.load(open(irr + "/summary.json"))
check(cli["sea_state"] == summ["sea_state"] and cli["mean_power_w"] == summ["mean_power_w"],
      "irregular sea: module summary = simulate's")

checks.finish()
