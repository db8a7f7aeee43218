"""`buoyscope plot` on real sweep folders: every shipped sweep (assets/sweeps/*.toml, each axis cut
to its two end values, perturbation replicas to two, 2 s runs), a 2-D grid with failed cases, and
the bad inputs (a missing folder, an unwritable --out, a table with no finished case) as input
errors (exit 2) with a message naming the path.
    check_plot_sweeps.py BUOYSCOPE SOURCE_DIR WORK_DIR"""
import os
import shutil
import subprocess
import sys
import tomllib

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from checklib import Checks  # noqa: E402

exe, src, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
checks = Checks()
check = checks.check


def toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    return repr(v)


def short_copy(path, out):
    """The sweep file with an absolute base, 2 s runs, each axis at its two end values."""
    spec = tomllib.load(open(path, "rb"))
    base = os.path.normpath(os.path.join(os.path.dirname(path), spec["base"]))
    lines = [f"base = {toml_value(base)}", "[set]"]
    sets = dict(spec.get("set", {}))
    sets["solver.duration"] = 2.0
    lines += [f"{toml_value(k)} = {toml_value(v)}" for k, v in sets.items()]
    cases = 1
    for a in spec.get("axis", []):
        lines.append("[[axis]]")
        lines.append(f"key = {toml_value(a['key'])}")
        if "values" in a:
            vals = [a["values"][0], a["values"][-1]]
        else:
            lo, hi, _ = a.get("linspace") or a.get("logspace")
            vals = [lo, hi] if "linspace" in a else [10.0 ** lo, 10.0 ** hi]
        lines.append(f"values = {toml_value(vals)}")
        cases *= 2
    for p in spec.get("perturb", []):
        lines.append("[[perturb]]")
        for k, v in p.items():
            lines.append(f"{k} = {toml_value(2 if k == 'replicas' else v)}")
        cases *= 2
    open(out, "w").write("\n".join(lines) + "\n")
    return cases


def run(args):
    return subprocess.run([exe] + args, capture_output=True, text=True)


def plot_ok(sweep_dir, drawn, failed, name):
    r = run(["plot", sweep_dir, "--out", os.path.join(sweep_dir, "plots")])
    check(r.returncode == 0, f"{name}: plot exit {r.returncode}: {r.stderr[-500:]}")
    line = f"sweep: {drawn} cases drawn, {failed} failed, 0 pending"
    check(line in r.stdout, f"{name}: expected '{line}' in: {r.stdout[-600:]}")
    png = os.path.join(sweep_dir, "plots", "sweep.png")
    check(os.path.exists(png) and os.path.getsize(png) > 20000, f"{name}: {png} missing or empty")
    check("Warning" not in r.stderr and "warn" not in r.stderr.lower(),
          f"{name}: plot warned: {r.stderr[-500:]}")
    # Every drawn panel has a unit on both axes, none is a run description column.
    axes = r.stdout.split("axes: ", 1)[-1].split("\n", 1)[0]
    labels = [x.strip() for x in axes.split("|") if x.strip()]
    check(labels and all(x.endswith("]") and "[" in x for x in labels),
          f"{name}: axis labels without units: {labels}")
    check(not any(x.startswith(("window.", "load_means.", "initial_position")) for x in labels),
          f"{name}: a run-description column drawn: {labels}")
    return r


for f in sorted(os.listdir(os.path.join(src, "assets", "sweeps"))):
    if not f.endswith(".toml"):
        continue
    name = f[:-5]
    spec = os.path.join(work, f)
    n = short_copy(os.path.join(src, "assets", "sweeps", f), spec)
    out = os.path.join(work, name)
    r = run(["sweep", spec, "--out", out, "-j", "2"])
    check(r.returncode == 0, f"{name}: sweep exit {r.returncode}: {r.stdout[-300:]}{r.stderr[-300:]}")
    plot_ok(out, n, 0, name)

# A 2-D grid with two failed cases (a frequency outside the shipped database's range).
grid = os.path.join(work, "grid.toml")
open(grid, "w").write(
    f'base = "{src}/assets/scenarios/case3-no-pendulum.toml"\n[set]\n"solver.duration" = 2.0\n'
    '[[axis]]\nkey = "waves.frequency_hz"\nvalues = [0.8, 0.9, 2.5]\n'
    '[[axis]]\nkey = "waves.amplitude"\nvalues = [0.01, 0.02]\n')
r = run(["sweep", grid, "--out", os.path.join(work, "grid"), "-j", "2"])
check(r.returncode == 2, f"grid: sweep exit {r.returncode} (two cases fail as bad input)")
r = plot_ok(os.path.join(work, "grid"), 4, 2, "grid")
check("waves.amplitude = 0.01" not in r.stdout, "grid")  # legend text is in the figure only

# The table alone (sweep.h5 removed): the axes from the parameter columns.
alone = os.path.join(work, "grid-csv")
shutil.copytree(os.path.join(work, "grid"), alone)
os.remove(os.path.join(alone, "sweep.h5"))
shutil.rmtree(os.path.join(alone, "plots"))
plot_ok(alone, 4, 2, "grid without sweep.h5")

# Bad inputs: exit 2 and a message naming the path.
r = run(["plot", os.path.join(work, "nope")])
check(r.returncode == 2 and "nope" in r.stderr, f"missing folder: exit {r.returncode} {r.stderr}")
r = run(["plot", os.path.join(work, "grid"), "--out", "/proc/buoyscope-plot"])
check(r.returncode == 2 and "/proc/buoyscope-plot" in r.stderr and "Traceback" not in r.stderr,
      f"unwritable --out: exit {r.returncode} {r.stderr[-400:]}")
failed_only = os.path.join(work, "failed-only")
os.makedirs(failed_only)
open(os.path.join(failed_only, "sweep.csv"), "w").write(
    "case,status,waves.frequency_hz,error\nc0000,failed,0.8,why\n")
r = run(["plot", failed_only])
check(r.returncode == 2 and "no finished case" in r.stderr,
      f"no finished case: exit {r.returncode} {r.stderr[-400:]}")
r = run(["plot", os.path.join(work, "grid"), "--columns", "nonsense_w"])
check(r.returncode == 2 and "nonsense_w" in r.stderr, f"--columns: exit {r.returncode}")

checks.finish()
