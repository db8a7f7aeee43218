"""run.h5 and sweep.h5 open as xarray datasets (Debian's python3-xarray with python3-h5netcdf and
python3-netcdf4): the time series indexed by the dimension `time` with their units and
long_name, equal to timeseries.csv; the sweep table's columns indexed by `case`, equal to
sweep.csv; the same through the netCDF-4 library. (Failed before 2026-12-25: no dimension
scales, xarray raised on every variable.)
    check_xarray.py BUOYSCOPE SOURCE_DIR WORK_DIR"""
import csv
import os
import shutil
import subprocess
import sys

import numpy as np
import xarray as xr

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from checklib import Checks  # noqa: E402

exe, src, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
checks = Checks()
check = checks.check


def run(*args):
    r = subprocess.run([exe, *args], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"{' '.join(args)}: exit {r.returncode}\n{r.stderr}")


scen = os.path.join(src, "assets/scenarios/default.toml")
run_dir = os.path.join(work, "run")
run("simulate", scen, "--out", run_dir, "--duration", "4", "--progress", "none")
with open(os.path.join(run_dir, "timeseries.csv"), newline="") as f:
    rows = list(csv.reader(f))
header, text = rows[0], rows[1:]
body = np.array(text, dtype=float)


def same_as_csv(values, j):
    """The CSV holds each value as "%.9g" (check_h5.py compares the same way)."""
    return len(values) == len(text) and all("%.9g" % v == row[j] for v, row in zip(values, text))
path = os.path.join(run_dir, "run.h5")
for engine in ("h5netcdf", "netcdf4"):
    ds = xr.open_dataset(path, engine=engine)
    check(list(ds.dims) == ["time"] and ds.sizes["time"] == len(body),
          f"{engine}: dims {dict(ds.sizes)}, {len(body)} samples")
    check("time" in ds.coords and same_as_csv(ds["time"].values, 0),
          f"{engine}: the time coordinate is the CSV's t")
    for j, name in enumerate(header):
        check(name in ds and ds[name].dims == ("time",), f"{engine}: {name} indexed by time")
        if name in ds:
            check(same_as_csv(ds[name].values, j), f"{engine}: {name} equals the CSV")
    check(ds["pitch"].attrs.get("units") == "rad" and ds["pitch"].attrs.get("long_name"),
          f"{engine}: pitch units and long_name {ds['pitch'].attrs}")
    check(ds.attrs.get("program") == "buoyscope" and ds.attrs.get("commit"),
          f"{engine}: provenance attributes {list(ds.attrs)}")
    ds.close()
    g = xr.open_dataset(path, engine=engine, group="timeseries")
    check(g["x"].dims == ("time",) and g["x"].attrs.get("units") == "m",
          f"{engine}: /timeseries/x by time")
    g.close()
    e = xr.open_dataset(path, engine=engine, group="energy_balance")
    check(e["balance_error"].dims == ("time",) and e["balance_error"].attrs.get("units") == "J",
          f"{engine}: /energy_balance by time")
    e.close()
    s = xr.open_dataset(path, engine=engine, group="summary")
    check(s["mean_power_w"].attrs.get("units") == "W" and s["mean_power_w"].ndim == 0,
          f"{engine}: summary scalars")
    s.close()

spec = os.path.join(work, "sw.toml")
with open(spec, "w") as f:
    f.write(f'base = "{scen}"\n[set]\n"solver.duration" = 2.0\n'
            '[[axis]]\nkey = "waves.frequency_hz"\nvalues = [0.8, 0.9, 1.0]\n')
sweep_dir = os.path.join(work, "sweep")
run("sweep", spec, "--out", sweep_dir, "-j", "2")
with open(os.path.join(sweep_dir, "sweep.csv"), newline="") as f:
    table = list(csv.DictReader(f))
for engine in ("h5netcdf", "netcdf4"):
    ds = xr.open_dataset(os.path.join(sweep_dir, "sweep.h5"), engine=engine)
    check(list(ds.dims) == ["case"] and list(ds["case"].values) == [r["case"] for r in table],
          f"{engine}: sweep dims {dict(ds.sizes)}")
    check(np.allclose(ds["waves.frequency_hz"].values, [0.8, 0.9, 1.0]),
          f"{engine}: the axis by case")
    check(["%.10g" % v for v in ds["mean_power_w"].values] ==
          ["%.10g" % float(r["mean_power_w"]) for r in table],
          f"{engine}: mean_power_w equals sweep.csv")
    check(ds["mean_power_w"].attrs.get("units") == "W", f"{engine}: sweep units")
    ds.close()

checks.finish()
