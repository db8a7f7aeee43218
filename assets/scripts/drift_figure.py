"""Figs. 5.22/5.23 of the dissertation from a Case III frequency sweep (sweep.csv of
`buoyscope sweep assets/sweeps/case3-frequency.toml`): drift speed over the Stokes drift, the
encounter frequency and the pitch amplitude against the wave frequency, with what the
dissertation's text states about the experiment beside them (its tables are lost; the numbers
are the ones the text gives, from the report's table report/stated.py: the encounter frequency
at the peak drift (lockin_fe, about 0.76 Hz near the pitch resonance), the pitch of the fast
runs (fast_pitch, about 0.6 rad), the drift an order of magnitude above the Stokes drift
(fast_ratio) and about twice it at 0.65 Hz (ratio_065); no lock-in at 0.95-1.0 Hz).

usage: /usr/bin/python3 assets/scripts/drift_figure.py SWEEP_DIR [SWEEP_DIR ...] OUT.png [TITLE]
The finished cases of every SWEEP_DIR are drawn as one curve (a study made in parts); two cases
at the same wave frequency are an error. Also writes OUT.csv (frequency, drift, Stokes drift, ratio, encounter frequency, pitch).
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.dont_write_bytecode = True  # no __pycache__ in the shipped scripts folder
from report.stated import value  # noqa: E402  (report/ beside this file)


def read_sweep(sweep):
    path = os.path.join(sweep, "sweep.csv")
    try:
        with open(path) as f:
            rows = [r for r in csv.DictReader(f) if r["status"] == "done"]
    except OSError as e:
        sys.exit(f"drift_figure: {path}: {e.strerror}")
    if not rows:
        sys.exit(f"drift_figure: {path}: no finished case")
    for key in ("waves.frequency_hz", "drift_speed_m_s", "stokes_drift_m_s",
                "encounter_frequency_hz", "pitch_amplitude_rad"):
        if key not in rows[0]:
            sys.exit(f"drift_figure: {path}: no column {key}")
    return path, rows


def main():
    pngs = [i for i, a in enumerate(sys.argv) if i > 1 and a.endswith(".png")]
    if len(sys.argv) < 3 or not pngs:
        sys.exit(__doc__)
    sweeps, out = sys.argv[1:pngs[0]], sys.argv[pngs[0]]
    title = sys.argv[pngs[0] + 1] if len(sys.argv) > pngs[0] + 1 else "Case III drift"
    rows, seen = [], {}
    for sweep in sweeps:
        path, part = read_sweep(sweep)
        for r in part:
            key = round(float(r["waves.frequency_hz"]), 9)
            if key in seen:
                sys.exit(f"drift_figure: {path}: {r['waves.frequency_hz']} Hz is also in "
                         f"{seen[key]}: one case per wave frequency")
            seen[key] = path
        rows += part
    rows.sort(key=lambda r: float(r["waves.frequency_hz"]))
    f = [float(r["waves.frequency_hz"]) for r in rows]
    u = [float(r["drift_speed_m_s"]) for r in rows]
    us = [float(r["stokes_drift_m_s"]) for r in rows]
    fe = [float(r["encounter_frequency_hz"]) for r in rows]
    pitch = [float(r["pitch_amplitude_rad"]) for r in rows]
    ratio = [a / b if b > 0 else float("nan") for a, b in zip(u, us)]
    with open(os.path.splitext(out)[0] + ".csv", "w") as fh:
        fh.write("wave_frequency_hz,drift_speed_m_s,stokes_drift_m_s,drift_over_stokes,"
                 "encounter_frequency_hz,pitch_amplitude_rad\n")
        for row in zip(f, u, us, ratio, fe, pitch):
            fh.write(",".join("%.6g" % x for x in row) + "\n")

    fig, ax = plt.subplots(1, 3, figsize=(13, 4))
    ax[0].plot(f, ratio, "o-", label="buoyscope")
    ax[0].axhline(1, color="grey", lw=0.8, ls=":", label="Stokes drift")
    ax[0].axhline(value("fast_ratio"), color="tab:red", lw=0.8, ls="--",
                  label=f"experiment: ~{value('fast_ratio'):g}x near resonance")
    ax[0].plot([0.65], [value("ratio_065")], "r^",
               label=f"experiment: ~{value('ratio_065'):g}x at 0.65 Hz")
    ax[0].set_xlabel("wave frequency (Hz)")
    ax[0].set_ylabel("drift speed / Stokes drift")
    ax[0].set_title("Fig. 5.22: drift")
    ax[1].plot(f, fe, "o-", label="buoyscope")
    ax[1].plot(f, f, color="grey", lw=0.8, ls=":", label="no drift (f_e = f)")
    ax[1].axhline(value("lockin_fe"), color="tab:red", lw=0.8, ls="--",
                  label=f"experiment: lock-in ~{value('lockin_fe'):g} Hz")
    ax[1].set_xlabel("wave frequency (Hz)")
    ax[1].set_ylabel("encounter frequency (Hz)")
    ax[1].set_title("Fig. 5.23: encounter frequency")
    ax[2].plot(f, pitch, "o-", label="buoyscope")
    ax[2].axhline(value("fast_pitch"), color="tab:red", lw=0.8, ls="--",
                  label=f"experiment: ~{value('fast_pitch'):g} rad")
    ax[2].set_xlabel("wave frequency (Hz)")
    ax[2].set_ylabel("pitch amplitude (rad)")
    ax[2].set_title("pitch")
    for a in ax:
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
