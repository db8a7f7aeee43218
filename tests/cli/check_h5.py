"""h5py (python3-h5py) reads the HDF5 files of buoyscope: run.h5 of `simulate` and of every sweep
case (each /timeseries column equals the CSV's column, the summary equals summary.json, the
energy balance closes per sample, the resolved scenario is the attribute) and sweep.h5 (each
column equals sweep.csv), also for an irregular, directional sea; every dataset has units and a
description of its own.
    check_h5.py BUOYSCOPE SOURCE_DIR WORK_DIR"""
import csv
import json
import math
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from checklib import Checks  # noqa: E402

exe, src, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
checks = Checks("check_h5")
check = checks.check


def run(*args):
    r = subprocess.run([exe, *args], capture_output=True, text=True)
    if r.returncode not in (0, 2):
        sys.exit(f"{' '.join(args)} failed ({r.returncode}):\n{r.stderr}")
    return r


def check_attributes(f, name):
    """units and description on every dataset of the file."""
    n = 0

    def visit(path, obj):
        nonlocal n
        if isinstance(obj, h5py.Dataset):
            n += 1
            check("units" in obj.attrs, f"{name}:{path} has no units")
            check("description" in obj.attrs, f"{name}:{path} has no description")
            check(isinstance(obj.attrs.get("units"), str), f"{name}:{path} units not a string")
            what = obj.attrs.get("description", "")
            check(isinstance(what, str) and what and not what.startswith("summary.json: "),
                  f"{name}:{path} has no description of its own ({what!r})")

    f.visititems(visit)
    return n


def flatten(d, prefix=""):
    for k, v in d.items():
        if isinstance(v, dict):
            yield from flatten(v, prefix + k + "/")
        elif isinstance(v, list):  # an array: one dataset per element, key[i]
            for i, x in enumerate(v):
                yield f"{prefix}{k}[{i}]", x
        else:
            yield prefix + k, v


def check_run(run_dir):
    path = os.path.join(run_dir, "run.h5")
    with open(os.path.join(run_dir, "timeseries.csv")) as fh:
        rows = list(csv.reader(fh))
    header, body = rows[0], rows[1:]
    with h5py.File(path, "r") as f:
        n = check_attributes(f, path)
        check(n >= len(header) + 8, f"{path}: only {n} datasets")
        check(list(f["timeseries"].keys()) == header,
              f"{path}: /timeseries columns {list(f['timeseries'].keys())} != CSV {header}")
        for j, name in enumerate(header):
            d = f["timeseries/" + name]
            check(d.dtype == np.float64 and d.shape == (len(body),), f"{path}: {name} shape")
            check(d.compression == "gzip" and d.chunks is not None, f"{path}: {name} not deflated")
            values = d[()]
            bad = [i for i, row in enumerate(body) if "%.9g" % values[i] != row[j]]
            check(not bad, f"{path}: {name} differs from the CSV at rows {bad[:5]}")
        check(f["timeseries/t"].attrs["units"] == "s", f"{path}: t units")
        check(f["timeseries/pitch"].attrs["units"] == "rad", f"{path}: pitch units")
        check(f["timeseries/pto_power"].attrs["units"] == "W", f"{path}: pto_power units")
        check(f["timeseries/qw"].attrs["units"] == "", f"{path}: qw units")
        with open(os.path.join(run_dir, "scenario.resolved.toml")) as fh:
            check(f.attrs["scenario"] == fh.read(), f"{path}: scenario attribute")
        with open(os.path.join(run_dir, "summary.json")) as fh:
            summary = json.load(fh)
        # Provenance: the same program, version, commit and build type in both files.
        prov = summary.get("provenance", {})
        check(prov.get("program") == "buoyscope" and prov.get("version") and prov.get("commit")
              and prov.get("build_type"), f"{path}: summary.json provenance {prov}")
        for k in ("program", "version", "commit", "build_type"):
            a = f.attrs.get(k)
            a = a.decode() if isinstance(a, bytes) else a
            check(a == prov.get(k), f"{path}: attribute {k} = {a!r}, summary.json {prov.get(k)!r}")
        with open(os.path.join(run_dir, "scenario.resolved.toml")) as fh:
            check(f"Written by buoyscope {prov.get('version')} (commit {prov.get('commit')}" in
                  fh.read(), f"{path}: the resolved scenario names its program")
        with open(os.path.join(run_dir, "run.manifest")) as fh:
            check(f'program = "buoyscope {prov.get("version")} (commit' in fh.read(),
                  f"{path}: run.manifest names its program")
        for key, v in flatten(summary):
            d = f["summary/" + key][()]
            if isinstance(v, str):
                check(d.decode() == v, f"{path}: summary {key}")
            elif v is None:
                check(math.isnan(d), f"{path}: summary {key} should be NaN")
            else:
                check(d == float(v), f"{path}: summary {key} {d} != {v}")
        check(f["summary/mean_power_w"].attrs["units"] == "W", f"{path}: mean_power_w units")
        e = f["energy_balance"]
        err = e["balance_error"][()]
        closes = e["mechanical_energy_change"][()] - (
            e["pressure_work"][()] - e["damping_dissipated"][()] + e["external_work"][()]
            - e["pto_absorbed"][()])
        scale = max(1.0, float(np.max(np.abs(e["pressure_work"][()]))))
        check(np.allclose(err, closes, rtol=0, atol=1e-12 * scale), f"{path}: energy balance")
        check(np.array_equal(e["t"][()], f["timeseries/t"][()]), f"{path}: energy t")
        eb = summary["energy_balance"]
        check(abs(err[-1] - eb["balance_error_j"]) <= 1e-9 * scale + 1e-9 * abs(err[-1]),
              f"{path}: last balance error {err[-1]} != summary {eb['balance_error_j']}")
        check(math.isclose(e["pto_absorbed"][-1], eb["pto_absorbed_j"], rel_tol=1e-9,
                           abs_tol=1e-12), f"{path}: pto_absorbed")


def check_table(out):
    path = os.path.join(out, "sweep.h5")
    with open(os.path.join(out, "sweep.csv")) as fh:
        rows = list(csv.reader(fh))
    header, body = rows[0], rows[1:]
    with h5py.File(path, "r") as f:
        check_attributes(f, path)
        check(list(f.attrs["columns"]) == header, f"{path}: columns attribute")
        commit = f.attrs.get("commit")
        check(commit is not None and len(commit) > 0, f"{path}: commit attribute")
        check(sorted(f["table"].keys()) == sorted(header), f"{path}: datasets")
        for j, name in enumerate(header):
            d = f["table/" + name]
            values = d[()]
            check(len(values) == len(body), f"{path}: {name} length")
            for i, row in enumerate(body):
                if d.dtype.kind == "f":
                    ok = math.isnan(values[i]) if row[j] == "" else values[i] == float(row[j])
                else:
                    ok = values[i].decode() == row[j]
                check(ok, f"{path}: {name} row {i}: {values[i]!r} != {row[j]!r}")
        check(f["table/waves.frequency_hz"].attrs["units"] == "Hz", f"{path}: axis units")
        check(f["table/mean_power_w"].attrs["units"] == "W", f"{path}: summary units")
        check(f["table/status"][1].decode() == "failed", f"{path}: failed row")
        check(math.isnan(f["table/mean_power_w"][1]), f"{path}: failed row's number")
        check("is out of range" in f["table/error"][1].decode(), f"{path}: error text")


# simulate
sim = os.path.join(work, "sim")
r = run("simulate", os.path.join(src, "assets/scenarios/default.toml"), "--duration", "3",
        "--out", sim)
check(r.returncode == 0, "simulate: " + r.stderr)
check_run(sim)
r = run("simulate", os.path.join(src, "assets/scenarios/default.toml"), "--duration", "1",
        "--out", os.path.join(work, "only-h5"), "--format", "hdf5")
check(not os.path.exists(os.path.join(work, "only-h5", "timeseries.csv")), "--format hdf5")
check(os.path.exists(os.path.join(work, "only-h5", "run.h5")), "--format hdf5: run.h5")

# an irregular, directional sea: its sea_state summary with units (the cos-2s exponent has none)
irr = os.path.join(work, "irregular")
r = run("simulate", os.path.join(src, "assets/scenarios/default.toml"), "--duration", "2",
        "--out", irr, "--progress", "none", "--set", "waves.type=jonswap", "--set",
        "waves.components=12", "--set", "waves.spreading=cos2s")
check(r.returncode == 0, "irregular simulate: " + r.stderr)
check_run(irr)
with h5py.File(os.path.join(irr, "run.h5"), "r") as f:
    units = {k: f["summary/sea_state/" + k].attrs["units"] for k in f["summary/sea_state"]}
    check(units.get("hs_m") == "m" and units.get("tp_s") == "s" and units.get("te_s") == "s" and
          units.get("wave_power_per_metre_w_m") == "W/m" and units.get("spreading_s") == "" and
          units.get("gamma") == "", f"{irr}: sea_state units {units}")
    check(f["summary/capture_width_m"].attrs["units"] == "m", f"{irr}: capture_width_m units")

# a sweep with a failed case
spec = os.path.join(work, "s.toml")
with open(spec, "w") as fh:
    fh.write(f'base = "{src}/assets/scenarios/default.toml"\n[set]\n"solver.duration" = 1.5\n'
             '[[axis]]\nkey = "waves.frequency_hz"\nvalues = [0.8, -1.0, 0.9]\n')
out = os.path.join(work, "sweep")
r = run("sweep", spec, "--out", out, "-j", "2")
check(r.returncode == 2, f"sweep exit status {r.returncode}")
for case in ("c0000", "c0002"):
    check_run(os.path.join(out, "cases", case))
check_table(out)

checks.finish()
