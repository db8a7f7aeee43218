"""buoyscope.Sweep (plain /usr/bin/python3 with PYTHONPATH=build/python): reads the sweep file,
lists the cases as the CLI does, gives a case's Scenario, runs one case exactly as a worker of
`buoyscope sweep` (same files), loads the table (numpy structured array; pandas when present).
    check_sweep.py BUOYSCOPE SOURCE_DIR WORK_DIR"""
import math
import os
import shutil
import subprocess
import sys

import buoyscope as bs

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from checklib import Checks  # noqa: E402

exe, src, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
checks = Checks("check_sweep")
check = checks.check


def slurp(p):
    with open(p, "rb") as f:
        return f.read()


spec = os.path.join(work, "s.toml")
with open(spec, "w") as f:
    f.write(f'base = "{src}/assets/scenarios/default.toml"\ndescription = "py check"\n'
            '[set]\n"solver.duration" = 1.0\n'
            '[[axis]]\nkey = "waves.frequency_hz"\nvalues = [0.8, -1.0]\n'
            '[[perturb]]\nkey = "pendulum.initial_angle"\nuniform = 0.01\nreplicas = 2\nseed = 3\n')
out = os.path.join(work, "py")
sw = bs.Sweep(spec, out=out)
check(len(sw) == 4, f"len {len(sw)}")
check(sw.keys == ["waves.frequency_hz", "pendulum.initial_angle"], f"keys {sw.keys}")
check(sw.description == "py check", "description")
check(sw.out == out, "out")
cases = sw.cases()
check([c["case"] for c in cases] == ["c0000", "c0001", "c0002", "c0003"], "ids")
check([c["status"] for c in cases] == ["pending", "pending", "invalid", "invalid"],
      f"statuses {[c['status'] for c in cases]}")
check("is out of range" in cases[2]["error"], "invalid case's error")
check([c["replica"] for c in cases] == [0, 1, 0, 1], "replicas")
# The values are the CLI's (--dry-run prints the shortest exact text, as Python's repr does).
dry = subprocess.run([exe, "sweep", spec, "--out", out, "--dry-run"], capture_output=True,
                     text=True).stdout
for c in cases[:2]:
    check(f"{c['case']}  pending  0.8                 {c['pendulum.initial_angle']!r}" in dry,
          f"dry-run line of {c['case']}:\n{dry}")
sc = sw.scenario("c0001")
check(sc["pendulum.initial_angle"] == cases[1]["pendulum.initial_angle"], "scenario value")
check(sc["output.dir"] == out + "/cases/c0001", "scenario output.dir")
try:
    sw.scenario("c0002")
    check(False, "scenario of an invalid case")
except bs.InputError as e:
    check("waves.frequency_hz = -1" in str(e), str(e))

summary = sw.run_case("c0000")
case_dir = sw.case_dir("c0000")
check(os.path.exists(os.path.join(case_dir, "done.json")), "done.json")
check(os.path.exists(os.path.join(case_dir, "run.h5")), "run.h5")
import json  # noqa: E402

check(summary == json.loads(slurp(os.path.join(case_dir, "summary.json"))), "summary dict")
# The CLI worker gives the same files.
cli_out = os.path.join(work, "cli")
r = subprocess.run([exe, "sweep", spec, "--out", cli_out, "--case", "c0000"], capture_output=True,
                   text=True)
check(r.returncode == 0, r.stderr)
for name in ("timeseries.csv", "summary.json"):
    check(slurp(os.path.join(cli_out, "cases/c0000", name)) == slurp(os.path.join(case_dir, name)),
          f"{name}: Python run_case differs from the CLI worker")
try:
    sw.run_case("c0002")
    check(False, "run_case of an invalid case")
except bs.InputError as e:
    check("is out of range" in str(e), str(e))
check(os.path.exists(os.path.join(sw.case_dir("c0002"), "failed.json")), "failed.json")

t = sw.table()
check(list(t.dtype.names)[:5] == ["case", "status", "waves.frequency_hz",
                                  "pendulum.initial_angle", "replica"], f"fields {t.dtype.names}")
check(list(t["status"]) == ["done", "pending", "failed", "pending"], f"{list(t['status'])}")
check(t["mean_power_w"][0] == summary["mean_power_w"], "mean power")
check(math.isnan(t["mean_power_w"][1]), "NaN for a pending case")
check(t.dtype["mean_power_w"].kind == "f" and t.dtype["case"].kind == "U", "dtypes")
check("is out of range" in t["error"][2], "error column")
try:
    import pandas  # noqa: F401
    df = sw.dataframe()
    check(list(df.columns) == list(t.dtype.names), "DataFrame columns")
    check(df["mean_power_w"][0] == summary["mean_power_w"], "DataFrame value")
except ImportError:
    try:
        sw.dataframe()
        check(False, "dataframe() without pandas")
    except ImportError as e:
        check("python3-pandas" in str(e), str(e))
# write_table() = `sweep --gather`.
csv_path = sw.write_table()
py_csv = slurp(csv_path)
subprocess.run([exe, "sweep", spec, "--out", out, "--gather"], capture_output=True)
check(slurp(csv_path) == py_csv, "write_table differs from --gather")
try:
    bs.Sweep(os.path.join(work, "missing.toml"))
    check(False, "missing file")
except bs.InputError as e:
    check("cannot open sweep file" in str(e), str(e))

checks.finish()
