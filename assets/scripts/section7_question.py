"""Why does Case I capture less power, and settle less often to one-way rotation, than the
tank? (The full report's section 7: the weak-scatterer's highest capture-width ratio 0.147
against ~0.30 measured; 0 of 11 runs at 0.9 Hz settling against 2 of 4.) The Fig. 5.24 grid
(assets/sweeps/case1-power-frequency.toml: 0.7-1.1 Hz x 11 initial pendulum angles) run with a
fast model at several run lengths and variants; per variant the highest capture-width ratio,
the frequency where it is reached, and how many of the 0.9 Hz runs settle to rotation in one
direction (the last third of the run: at least 3/4 of its wave periods turn the pendulum by half
a revolution or more, all the same way - the report's rule).
    /usr/bin/python3 assets/scripts/section7_question.py BUOYSCOPE OUT_DIR
        [--variant NAME:KEY=VALUE,KEY=VALUE ...] [--durations 60,300] [-j 2]
The default variants: cummins; cummins with its pitch viscous damping doubled
(hydro.drag_rotation x 2); froude-krylov. A variant's sweep is resumed when its folder exists."""
import argparse
import csv
import math
import os
import subprocess
import sys

import numpy as np

ap = argparse.ArgumentParser()
ap.add_argument("exe")
ap.add_argument("out")
ap.add_argument("--variant", action="append", default=[])
ap.add_argument("--durations", default="60,300")
ap.add_argument("-j", default="2")
a = ap.parse_args()
src = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
spec = os.path.join(src, "assets/sweeps/case1-power-frequency.toml")
variants = a.variant or ['cummins:hydro.model="cummins"',
                         'cummins-pitch-drag-x2:hydro.model="cummins",hydro.drag_rotation=0.032',
                         'froude-krylov:hydro.model="froude-krylov"']


def sweep_file(name, sets, duration):
    text = open(spec).read()
    text = text.replace('base = "../scenarios/', f'base = "{src}/assets/scenarios/')
    extra = "".join(f'"{k}" = {v}\n' for k, v in sets)
    text = text.replace('"solver.duration" = 60.0\n', f'"solver.duration" = {duration}\n{extra}')
    path = os.path.join(a.out, f"{name}-{duration}s.toml")
    os.makedirs(a.out, exist_ok=True)
    open(path, "w").write(text)
    return path


def settles_one_way(ts_path, period):
    d = np.genfromtxt(ts_path, delimiter=",", names=True)
    t, eta = d["t"], d["eta7"]
    edges = np.arange(t[0], t[-1] + 1e-9, period)
    turns = np.diff(np.interp(edges, t, eta)) / (2 * math.pi)
    last = turns[len(turns) * 2 // 3:]
    rotating = [int(np.sign(n)) for n in last if abs(n) >= 0.5]
    return len(last) > 0 and len(rotating) >= 0.75 * len(last) and len(set(rotating)) == 1


rows = []
for v in variants:
    name, _, rest = v.partition(":")
    sets = [tuple(kv.split("=", 1)) for kv in rest.split(",") if kv]
    for duration in [float(x) for x in a.durations.split(",")]:
        path = sweep_file(name, sets, duration)
        out = os.path.join(a.out, f"{name}-{duration:g}s")
        r = subprocess.run([a.exe, "sweep", path, "--out", out, "-j", a.j, "--format", "csv"],
                           capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"sweep {path}: exit {r.returncode}\n{r.stderr[-2000:]}")
        table = list(csv.DictReader(open(os.path.join(out, "sweep.csv"))))
        cw = [float(x["capture_width_ratio"]) for x in table]
        best = int(np.argmax(cw))
        at09 = [x for x in table if abs(float(x["waves.frequency_hz"]) - 0.9) < 1e-6]
        one_way = sum(settles_one_way(os.path.join(out, "cases", x["case"], "timeseries.csv"), 1 / 0.9)
                      for x in at09)
        rows.append(dict(variant=name, duration_s=duration, max_capture_width=cw[best],
                         at_hz=float(table[best]["waves.frequency_hz"]),
                         one_way_090=f"{one_way} of {len(at09)}"))
        print(rows[-1], flush=True)
with open(os.path.join(a.out, "section7.csv"), "w", newline="") as fh:
    w = csv.DictWriter(fh, fieldnames=list(rows[0]))
    w.writeheader()
    w.writerows(rows)
print("| variant | run length (s) | highest capture-width ratio | at (Hz) | one-way at 0.9 Hz |")
print("|---|---|---|---|---|")
for r in rows:
    print(f"| {r['variant']} | {r['duration_s']:g} | {r['max_capture_width']:.3f} | {r['at_hz']:g} | {r['one_way_090']} |")
