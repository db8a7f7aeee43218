"""Section 4 (Sec. 5.3, Fig. 5.4): tracer drift against the Stokes drift."""
import numpy as np

import matplotlib.pyplot as plt

from report.runs import row


def section4(rep):
    c = rep.cfg
    sw, t = rep.sweep("s4-tracers", "case3-no-pendulum.toml",
                      {"waves.amplitude": 0.032, "solver.duration": c["s4_duration"],
                       "markers.count": 3, "markers.spacing": 0.37, "hydro.model": "froude-krylov"},
                      [("waves.frequency_hz", c["s4_freqs"])],
                      "tracer drift vs Stokes drift (Sec. 5.3, Fig. 5.4)")
    f = t["waves.frequency_hz"]
    ratio = t["tracer_drift_m_s"] / t["stokes_drift_m_s"]
    rows = [dict(wave_frequency_hz=float(a), tracer_drift_m_s=float(b), stokes_drift_m_s=float(s),
                 ratio=float(r)) for a, b, s, r in zip(f, t["tracer_drift_m_s"],
                                                       t["stokes_drift_m_s"], ratio)]
    worst = float(ratio[np.argmax(np.abs(ratio - 1))])
    fig, ax = plt.subplots(figsize=(5.5, 4))
    ax.plot(t["stokes_drift_m_s"] * 1000, t["tracer_drift_m_s"] * 1000, "o", label="buoyscope")
    lim = [0, 1.1 * 1000 * float(np.max(t["stokes_drift_m_s"]))]
    ax.plot(lim, lim, "r--", lw=0.8, label="dissertation: measured = w k a^2 (Fig. 5.4)")
    ax.set_xlabel("Stokes drift w k a^2 (mm/s)")
    ax.set_ylabel("tracer drift (mm/s)")
    ax.set_title("Fig. 5.4: tracer drift vs Stokes drift")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    plot = rep.savefig(fig, "s4_tracer_drift")
    case = str(t["case"][0])
    frame, tf = rep.frame(sw, case, "s4_tracers", column="wave_elevation")
    return dict(model="froude-krylov (the tracers follow the incident wave)",
                compare=[row("tracer drift / Stokes drift, farthest from 1", "tracer_ratio", worst,
                             "-")],
                columns=[("wave_frequency_hz", "wave frequency", "Hz"),
                         ("tracer_drift_m_s", "tracer drift", "m/s"),
                         ("stokes_drift_m_s", "Stokes drift w k a^2", "m/s"),
                         ("ratio", "ratio", "-")],
                rows=rows,
                figures=[dict(src=plot, caption="Each point is one run: the mean drift of three "
                              "surface tracers against w k a^2; on the dashed line they agree.")],
                frames=[dict(src=frame, t=tf, caption=f"Case {case} at t = {tf:.2f} s (peak "
                             "wave elevation at the hull in the analysis window).")])
