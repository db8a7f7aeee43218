"""The fidelity ladder at small amplitude: Case III (no pendulum, free) in regular waves of
amplitude A at each frequency, run with each hydro model; the surge, heave and pitch amplitudes
at the wave frequency (least-squares fit over the last half of the run, surge after removing
its linear drift) and the mean drift speed, as a CSV table and a Markdown table on stdout.
    /usr/bin/python3 assets/scripts/ladder.py BUOYSCOPE OUT_DIR --models cummins,froude-krylov
        [--freqs 0.6,0.7,...] [--amplitude 0.005] [--duration 40] [--set KEY=VALUE ...]
Each run goes to OUT_DIR/MODEL-fF/; a run already there (summary.json present) is reused."""
import argparse
import csv
import json
import math
import os
import subprocess
import sys

import numpy as np

ap = argparse.ArgumentParser()
ap.add_argument("exe")
ap.add_argument("out")
ap.add_argument("--models", default="cummins,froude-krylov")
ap.add_argument("--freqs", default="0.6,0.7,0.75,0.8,0.85,0.9,1.0,1.1")
ap.add_argument("--amplitude", type=float, default=0.005)
ap.add_argument("--duration", type=float, default=40.0)
ap.add_argument("--scenario", default=None)
ap.add_argument("--set", action="append", default=[])
a = ap.parse_args()
src = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
scenario = a.scenario or os.path.join(src, "assets/scenarios/case3-no-pendulum.toml")


def fit(t, y, w):
    M = np.column_stack([np.ones_like(t), t, np.cos(w * t), np.sin(w * t)])
    c, *_ = np.linalg.lstsq(M, y, rcond=None)
    return math.hypot(c[2], c[3]), c[1]


rows = []
for model in a.models.split(","):
    for f in [float(x) for x in a.freqs.split(",")]:
        d = os.path.join(a.out, f"{model}-f{f:g}")
        if not os.path.exists(os.path.join(d, "summary.json")):
            cmd = [a.exe, "simulate", scenario, "--out", d, "--duration", str(a.duration),
                   "--set", f"hydro.model={model}", "--set", f"waves.frequency_hz={f}",
                   "--set", f"waves.amplitude={a.amplitude}", "--progress", "none"]
            for s in a.set:
                cmd += ["--set", s]
            r = subprocess.run(cmd, capture_output=True, text=True)
            if r.returncode != 0:
                sys.exit(f"{' '.join(cmd)}: exit {r.returncode}\n{r.stderr}")
        data = np.genfromtxt(os.path.join(d, "timeseries.csv"), delimiter=",", names=True)
        s = json.load(open(os.path.join(d, "summary.json")))
        t = data["t"]
        keep = t >= t[-1] / 2
        w = 2 * math.pi * f
        surge, drift = fit(t[keep], data["x"][keep], w)
        heave, _ = fit(t[keep], data["z"][keep], w)
        pitch, _ = fit(t[keep], data["pitch"][keep], w)
        rows.append({"model": model, "frequency_hz": f, "surge_m": surge, "heave_m": heave,
                     "pitch_rad": pitch, "drift_m_s": drift,
                     "stokes_m_s": s.get("stokes_drift_m_s", float("nan"))})
os.makedirs(a.out, exist_ok=True)
with open(os.path.join(a.out, "ladder.csv"), "w", newline="") as fh:
    wr = csv.DictWriter(fh, fieldnames=list(rows[0]))
    wr.writeheader()
    wr.writerows(rows)
models = a.models.split(",")
print("| f (Hz) | " + " | ".join(f"{m} surge / heave (mm), pitch (deg)" for m in models) + " |")
print("|---" * (len(models) + 1) + "|")
for f in sorted({r["frequency_hz"] for r in rows}):
    cells = []
    for m in models:
        r = next(x for x in rows if x["model"] == m and x["frequency_hz"] == f)
        cells.append(f"{1000 * r['surge_m']:.2f} / {1000 * r['heave_m']:.2f}, {math.degrees(r['pitch_rad']):.2f}")
    print(f"| {f:g} | " + " | ".join(cells) + " |")
