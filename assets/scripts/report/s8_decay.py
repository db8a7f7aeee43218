"""Section 8 (Secs. 5.4, 5.9): the natural frequencies of the Case III hull from free decay
(`buoyscope decay`)."""
import json
import os
import subprocess
import sys

import numpy as np

import matplotlib.pyplot as plt

import buoyscope as bs

from report.runs import FRAME_SIZE, SCENARIOS, row


def decay(rep, mode):
    csv_path = os.path.join(rep.out, "sweeps", f"s8-decay-{mode}.csv")
    r = subprocess.run([rep.exe, "decay", os.path.join(SCENARIOS, "case3-no-pendulum.toml"),
                        "--mode", mode, "--duration", str(rep.cfg["decay_duration"]), "--csv",
                        csv_path], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"report_dissertation: decay --mode {mode} failed (exit {r.returncode}): "
                 + r.stderr)
    return json.loads(r.stdout), np.genfromtxt(csv_path, delimiter=",", names=True)


def section8(rep):
    res = {m: decay(rep, m) for m in ("heave", "pitch", "roll")}
    fig, ax = plt.subplots(1, 3, figsize=(13, 3.6))
    for a, (m, (d, ts)) in zip(ax, res.items()):
        a.plot(ts["t"], ts[m], lw=1, label=f"buoyscope: {d['damped_frequency_hz']:.3f} Hz")
        a.set_xlabel("time (s)")
        a.set_ylabel(f"{m} ({'m' if m == 'heave' else 'rad'})")
        a.set_title(f"free decay, {m}")
        a.grid(alpha=0.3)
        a.legend(fontsize=8)
    plot = rep.savefig(fig, "s8_decay")
    fh, fp = res["heave"][0]["damped_frequency_hz"], res["pitch"][0]["damped_frequency_hz"]
    rows = [dict(mode=m, damped_frequency_hz=d["damped_frequency_hz"],
                 natural_frequency_hz=d["natural_frequency_hz"], damping_ratio=d["damping_ratio"])
            for m, (d, _) in res.items()]
    # The frame: the hull in the decay's calm water, with the pitch release of `decay`.
    sc = bs.Scenario(os.path.join(SCENARIOS, "case3-no-pendulum.toml"))
    sc["waves.amplitude"] = 0.0
    sim = bs.Simulation(sc)
    rel = os.path.join("frames", "s8_calm.png")
    sim.render(os.path.join(rep.out, rel), t=0.0, camera="side", width=FRAME_SIZE[0],
               height=FRAME_SIZE[1])
    return dict(model="froude-krylov (the hull's kyy is calibrated to a 0.80 Hz pitch decay, "
                      "docs/validation.md; the pitch rows are therefore no prediction)",
                compare=[row("pitch, against the experiment", "pitch_exp", fp, "Hz"),
                         row("pitch, against the dissertation's model", "pitch_model", fp, "Hz"),
                         row("heave, against the experiment", "heave_exp", fh, "Hz"),
                         row("heave, against the dissertation's model", "heave_model", fh, "Hz")],
                columns=[("mode", "mode", ""), ("damped_frequency_hz", "damped frequency", "Hz"),
                         ("natural_frequency_hz", "undamped frequency", "Hz"),
                         ("damping_ratio", "damping ratio", "-")],
                rows=rows,
                figures=[dict(src=plot, caption="Free decay in calm water from `buoyscope "
                              "decay` (3 cm heave, 0.1 rad pitch and roll releases); the "
                              "frequency is the damped one, from the zero crossings.")],
                frames=[dict(src=rel, t=0.0, caption="The Case III hull at rest in calm water.")])
