"""The drift question's amplitude study: the mean surge force of each load part over A^2 in
runs at several wave amplitudes (soft-moored, so the force is measured, not a drift), against
the database's linear mean drift coefficients (free and fixed body, near field) at the run's
wave frequency. A part whose force/A^2 changes with A is where linear theory stops.
    /usr/bin/python3 assets/scripts/drift_amplitude.py DATABASE.h5 RUN_DIR [RUN_DIR ...]
        [--csv OUT.csv] [--figure OUT.png]
Each RUN_DIR is a `simulate` output (summary.json, scenario.resolved.toml)."""
import argparse
import csv
import json
import math
import os
import sys

import numpy as np

ap = argparse.ArgumentParser()
ap.add_argument("database")
ap.add_argument("runs", nargs="+")
ap.add_argument("--csv")
ap.add_argument("--figure")
a = ap.parse_args()

try:
    import h5py
    f = h5py.File(a.database, "r")
    w_db = f["simulation_parameters/w"][()].ravel()
    rho, g = float(np.ravel(f["simulation_parameters/rho"][()])[0]), float(np.ravel(f["simulation_parameters/g"][()])[0])
    free = f["body1/hydro_coeffs/mean_drift/pressure_integration/val"][()][0, 0, :] * rho * g
    fixed = f["buoyscope/mean_drift_fixed/near"][()][0, 0, :] * rho * g
except (OSError, KeyError) as e:
    sys.exit(f"drift_amplitude: {a.database}: {e}")


def toml_value(text, section, key):
    sec = None
    for line in text.splitlines():
        s = line.strip()
        if s.startswith("["):
            sec = s.strip("[]").strip()
        elif sec == section and s.split("=")[0].strip() == key:
            return float(s.split("=", 1)[1].split("#")[0])
    raise KeyError(f"{section}.{key}")


rows = []
for d in a.runs:
    try:
        s = json.load(open(os.path.join(d, "summary.json")))
        text = open(os.path.join(d, "scenario.resolved.toml")).read()
        A = toml_value(text, "waves", "amplitude")
    except (OSError, KeyError, ValueError) as e:
        sys.exit(f"drift_amplitude: {d}: {e}")
    parts = s["load_means"]["parts"]
    fz = s["wave_frequency_hz"]
    hydro = {k: v["x_n"] for k, v in parts.items() if v["applied"] and k not in ("external", "gravity")}
    wave = sum(hydro.values())
    w = 2 * math.pi * fz
    rows.append(dict(f=fz, A=A, pitch=s["pitch_amplitude_rad"], wave=wave, parts=hydro,
                     free=float(np.interp(w, w_db, free)), fixed=float(np.interp(w, w_db, fixed)),
                     momentum=s["load_means"]["momentum_rate_along_waves_n"]))
rows.sort(key=lambda r: (r["f"], r["A"]))
names = sorted({k for r in rows for k in r["parts"]})
print("| f (Hz) | A (m) | pitch (rad) | mean wave force (N) | / A^2 (N/m^2) | database free / fixed (N/m^2) | "
      + " | ".join(names) + " (each / A^2) |")
print("|" + "---|" * (6 + len(names)))
for r in rows:
    A2 = r["A"] ** 2
    print(f"| {r['f']:.2f} | {r['A']:.3f} | {r['pitch']:.3f} | {r['wave']:.4f} | {r['wave'] / A2:.0f} | "
          f"{r['free']:.0f} / {r['fixed']:.0f} | " + " | ".join(f"{r['parts'].get(k, 0) / A2:.0f}" for k in names) + " |")
if a.csv:
    with open(a.csv, "w", newline="") as fo:
        wr = csv.writer(fo)
        wr.writerow(["wave_frequency_hz", "amplitude_m", "pitch_rad", "mean_wave_force_n", "over_a2", "db_free", "db_fixed"]
                    + [f"{k}_over_a2" for k in names])
        for r in rows:
            A2 = r["A"] ** 2
            wr.writerow([r["f"], r["A"], r["pitch"], r["wave"], r["wave"] / A2, r["free"], r["fixed"]]
                        + [r["parts"].get(k, 0) / A2 for k in names])
if a.figure:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    freqs = sorted({r["f"] for r in rows})
    fig, axes = plt.subplots(1, len(freqs), figsize=(4.5 * len(freqs), 3.6), squeeze=False)
    colour = {k: f"C{i % 10}" for i, k in enumerate(names)}  # one colour per part in every panel
    for ax, fz in zip(axes[0], freqs):
        rr = [r for r in rows if r["f"] == fz]
        A = [r["A"] * 100 for r in rr]
        ax.plot(A, [r["wave"] / r["A"] ** 2 for r in rr], "ko-", label="total")
        for k in names:
            v = [r["parts"].get(k, 0) / r["A"] ** 2 for r in rr]
            if max(abs(x) for x in v) > 0.1 * max(abs(r["wave"]) / r["A"] ** 2 for r in rr):
                ax.plot(A, v, ".-", label=k, lw=0.8, color=colour[k])
        ax.axhline(rr[0]["free"], color="r", ls="--", lw=0.8, label="database free body")
        ax.axhline(rr[0]["fixed"], color="b", ls=":", lw=0.8, label="database fixed body")
        ax.set_title(f"{fz:.2f} Hz")
        ax.set_xlabel("wave amplitude A (cm)")
        ax.set_ylabel("mean surge force / A^2 (N/m^2)")
        ax.grid(alpha=0.3)
    for ax in axes[0]:
        ax.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(a.figure, dpi=110)
