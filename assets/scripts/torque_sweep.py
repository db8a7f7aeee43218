"""Clutch-torque sweep: mean absorbed power and capture-width ratio for a few clutch torques.
   buoyscope script assets/scripts/torque_sweep.py [SCENARIO] [--torques 0.05,0.1,...]
        [--duration 40] [--out captures/torque_sweep]
Each torque is one run of `duration` seconds (the summary is the CLI's: mean power over the
last whole wave periods in the second half of the run, after the ramp). Writes OUT/sweep.csv
(one row per torque) and OUT/sweep.png (matplotlib)."""
import argparse
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import buoyscope as bs  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
ap.add_argument("scenario", nargs="?", default=os.path.join(here, "../scenarios/default.toml"))
ap.add_argument("--torques", default="0.05,0.1,0.15,0.2,0.25,0.3", help="N m, comma-separated")
ap.add_argument("--duration", type=float, default=40.0)
ap.add_argument("--out", default="captures/torque_sweep")
ap.add_argument("--set", action="append", default=[], help="parameter override, as --set")
a = ap.parse_args()
torques = [float(x) for x in a.torques.split(",")]
os.makedirs(a.out, exist_ok=True)

fields = ["torque_n_m", "mean_power_w", "capture_width_ratio", "pitch_amplitude_rad",
          "heave_amplitude_m", "drift_speed_m_s", "energy_absorbed_j", "wave_periods"]
rows = []
csv_path = os.path.join(a.out, "sweep.csv")
with open(csv_path, "w", newline="") as f:
    out = csv.writer(f)
    out.writerow(fields)
    for T in torques:
        sim = bs.Simulation(a.scenario, set=a.set)
        sim.set("pto.torque", T)
        s = sim.run(a.duration)
        row = [T, s["mean_power_w"], s["capture_width_ratio"], s["pitch_amplitude_rad"],
               s["heave_amplitude_m"], s["drift_speed_m_s"], s["energy_absorbed_j"],
               s["window"]["wave_periods"]]
        rows.append(row)
        out.writerow([f"{x:.9g}" for x in row])
        f.flush()  # rows already computed survive a later failure
        print(f"torque {T:6.3f} N m: mean power {s['mean_power_w']:.5f} W, "
              f"capture-width ratio {s['capture_width_ratio']:.4f}")
print("wrote", csv_path)

fig, ax = plt.subplots(figsize=(6, 4), dpi=120)
ax.plot([r[0] for r in rows], [r[1] for r in rows], "o-")
best = max(rows, key=lambda r: r[1])
ax.annotate(f"{best[1]:.4g} W at {best[0]:g} N m", (best[0], best[1]), textcoords="offset points",
            xytext=(8, -4), fontsize=8)
ax.set_xlabel("clutch torque [N m]")
ax.set_ylabel("mean absorbed power [W]")
# Capture-width ratio = P / (J D) is proportional to P: a second scale on the same curve.
JD = s["wave_power_per_metre_w_m"] * s["hull_diameter_m"]
if JD > 0:
    ax2 = ax.twinx()
    lo, hi = ax.get_ylim()
    ax2.set_ylim(lo / JD, hi / JD)
    ax2.set_ylabel("capture-width ratio P / (J D) [-]")
ax.set_title(f"{os.path.basename(a.scenario)}, {sim.get('waves.frequency_hz'):g} Hz, "
             f"{a.duration:g} s runs")
ax.grid(True, alpha=0.3)
fig.tight_layout()
png = os.path.join(a.out, "sweep.png")
fig.savefig(png, metadata={"Software": None})
print("wrote", png)
