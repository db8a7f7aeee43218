"""The dissertation, regenerated: reruns the dissertation's studies with this code and writes a
self-contained HTML report (README "Report").

    buoyscope script assets/scripts/report_dissertation.py --out DIR [--tier smoke|quick|full]
                     [-j N]

Writes DIR/index.html (plain HTML, relative links, no network), DIR/report.json (every number
of the HTML), DIR/plots/*.png (matplotlib), DIR/frames/*.png (rendered frames), DIR/videos/*.mp4
(H.264, sections 5-7) and DIR/sweeps/ (the sweep files of the tier and their case folders).
The studies run through the sweep engine (`buoyscope sweep`, -j N workers): a rerun skips the
cases that are done and reruns only the changed ones; frames and videos are reused while their
case and times are unchanged. Tiers: smoke (seconds; one short case per section, for the
test), quick (minutes on 2 cores; the froude-krylov model), full (hours; the sweep grids of
assets/sweeps/, the weak-scatterer model for the free-motion studies). The sections the report does not have yet
are listed as "not yet" in its table of contents.
"""
import argparse
import html
import json
import os
import subprocess
import sys
import time

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import buoyscope as bs  # noqa: E402

ASSETS = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENARIOS = os.path.join(ASSETS, "scenarios")
FRAME_SIZE = (640, 360)
FRAME_CAMERA = "follow"  # the drifting hull stays in view

# The dissertation's stated values (J. G. Bretl, 2009), each with where it says so. Nothing else
# in the report is typed in: every other number comes from the runs.
STATED = {
    "tracer_ratio": dict(value=1.0, unit="-", ref="Sec. 5.3, Fig. 5.4",
                         text="measured marker drift agrees well with the second-order Stokes "
                              "drift w k a^2 (eq. 5.1)"),
    "lockin_fe": dict(value=0.76, unit="Hz", ref="Sec. 5.7, Fig. 5.7; Sec. 6, Fig. 5.23",
                      text="the peak drift occurs at an encounter frequency of about 0.76 Hz, "
                           "just below the pitch resonance"),
    "fast_pitch": dict(value=0.6, unit="rad", ref="Sec. 5.7",
                       text="the runs with fast drift have pitch amplitudes of about 0.6 rad"),
    "fast_ratio": dict(value=10.0, unit="-", ref="Sec. 5.7; Fig. 5.22",
                       text="near the pitch resonance the drift is an order of magnitude above "
                            "the Stokes drift"),
    "ratio_065": dict(value=2.0, unit="-", ref="Sec. 5.7, Fig. 5.8",
                      text="at 0.65 Hz the drift is double the Stokes drift"),
    "power_r2": dict(value=0.54, unit="-", ref="Fig. 5.19",
                     text="the experiment's power against the pitch/roll response: a linear "
                          "regression with R^2 = 0.54"),
    "pitch_exp": dict(value=0.79, unit="Hz", ref="Sec. 5.4 (0.79 +- 0.01 Hz)",
                      text="measured pitch/roll natural frequency, Case III"),
    "heave_exp": dict(value=0.99, unit="Hz", ref="Sec. 5.4 (0.99 +- 0.02 Hz)",
                      text="measured heave natural frequency, Case III"),
    "pitch_model": dict(value=0.81, unit="Hz", ref="Sec. 5.9",
                        text="pitch natural frequency of the dissertation's numerical model"),
    "heave_model": dict(value=0.95, unit="Hz", ref="Sec. 5.9",
                        text="heave natural frequency of the dissertation's numerical model"),
}

# The dissertation's results, in the order. A section this script does not compute is
# listed as "not yet" in the report's table of contents and has no other trace in the report.
SECTIONS = [
    ("s1", "Prescribed-motion power map and bifurcation diagram", "Sec. 2, Figs. 2.2-2.3"),
    ("s2", "The 7-DOF check under F5 = cos(5.2 t)", "Sec. 3.5"),
    ("s3", "Hulme coefficients, convergence, Cauchy-Poisson, the beach", "Sec. 4, App. C.1"),
    ("s4", "Tracer drift vs Stokes drift", "Sec. 5.3, Fig. 5.4"),
    ("s5", "Case III free motions 0.65-1.0 Hz", "Table 5.2, Figs. 5.7-5.14"),
    ("s6", "Case III drift and encounter frequency vs wave frequency", "Figs. 5.20-5.23"),
    ("s7", "Case I power vs wave frequency and initial pendulum angle", "Figs. 5.15-5.19, 5.24"),
    ("s8", "Natural frequencies of the Case III hull", "Secs. 5.4, 5.9"),
]

# What each tier runs: the grid of every sweep, the simulated time and the hydro model.
TIERS = {
    "smoke": dict(model="froude-krylov", s4_freqs=[0.8], s4_duration=12.0,
                  s6_freqs=[0.8], s6_duration=12.0, decay_duration=8.0,
                  s7_freqs=[0.9], s7_angles=[1.5], s7_duration=12.0),
    "quick": dict(model="froude-krylov", s4_freqs=list(np.linspace(0.65, 1.0, 8)),
                  s4_duration=40.0, s6_freqs=list(np.linspace(0.65, 1.0, 8)), s6_duration=60.0,
                  decay_duration=15.0, s7_freqs=list(np.linspace(0.7, 1.1, 9)),
                  s7_angles=list(np.linspace(1.0, 2.0, 11)), s7_duration=60.0),
    # Weak-scatterer s6: 110 steps per period keeps the 0.65 Hz step (T / 110 = 0.0140 s) under
    # the free-surface grid's stability limit at the default discretization (0.0144 s; the
    # model refuses T / 100 = 0.0154 s), the same steps per period at every frequency.
    "full": dict(model="weak-scatterer", s4_freqs=list(np.linspace(0.65, 1.0, 8)),
                 s4_duration=60.0, s6_freqs=list(np.linspace(0.65, 1.0, 8)),
                 s6_duration=60.0, s6_set={"solver.steps_per_period": 110}, decay_duration=15.0,
                 s7_freqs=list(np.linspace(0.7, 1.1, 9)), s7_angles=list(np.linspace(1.0, 2.0, 11)),
                 s7_duration=60.0),
}


def toml_value(v):
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    return repr(float(v))


class Report:
    def __init__(self, out, tier, jobs):
        self.out, self.tier, self.jobs = out, tier, jobs
        self.cfg = TIERS[tier]
        self.exe = os.readlink("/proc/self/exe")
        for d in ("plots", "frames", "videos", "sweeps"):
            os.makedirs(os.path.join(out, d), exist_ok=True)

    def sweep(self, name, base, sets, axes, description):
        """Writes DIR/sweeps/NAME.toml (when its text changed), runs it with the sweep engine
        (done cases are skipped) and returns the Sweep and its finished cases' table."""
        lines = [f"# {description} (report_dissertation.py, tier {self.tier})",
                 f"description = {json.dumps(description)}",
                 f"base = {json.dumps(os.path.join(SCENARIOS, base))}", "", "[set]"]
        lines += [f"{json.dumps(k)} = {toml_value(v)}" for k, v in sets.items()]
        for key, values in axes:
            lines += ["", "[[axis]]", f"key = {json.dumps(key)}",
                      "values = [" + ", ".join(toml_value(v) for v in values) + "]"]
        text = "\n".join(lines) + "\n"
        path = os.path.join(self.out, "sweeps", name + ".toml")
        if not os.path.exists(path) or open(path).read() != text:
            with open(path + ".tmp", "w") as f:
                f.write(text)
            os.replace(path + ".tmp", path)
        out = os.path.join(self.out, "sweeps", name)
        r = subprocess.run([self.exe, "sweep", path, "--out", out, "-j", str(self.jobs),
                            "--format", "csv"], stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, text=True)
        if r.returncode != 0:
            sys.exit(f"report_dissertation: sweep {path} failed (exit {r.returncode}):\n"
                     + r.stdout[-3000:])
        sw = bs.Sweep(path, out=out)
        table = sw.table()
        return sw, table[table["status"] == "done"]

    def frame(self, sw, case, name, column="pitch"):
        """Renders case's state at the peak of |column| in its analysis window (the buoy, the
        pendulum and the free-surface mesh) to frames/NAME.png; returns (path, time)."""
        case_dir = sw.case_dir(case)
        ts = np.genfromtxt(os.path.join(case_dir, "timeseries.csv"), delimiter=",", names=True)
        summary = json.load(open(os.path.join(case_dir, "summary.json")))
        t0 = summary["window"]["t0_s"]
        inside = ts["t"] >= t0
        k = int(np.argmax(np.abs(ts[column][inside])))
        t = float(ts["t"][inside][k])
        rel = os.path.join("frames", name + ".png")
        stamp_path = os.path.join(self.out, rel + ".json")
        stamp = dict(done=open(os.path.join(case_dir, "done.json")).read(), t=t,
                     size=list(FRAME_SIZE), camera=FRAME_CAMERA)
        if not (os.path.exists(stamp_path) and os.path.exists(os.path.join(self.out, rel))
                and json.load(open(stamp_path)) == stamp):
            sim = bs.Simulation(sw.scenario(case))
            sim.render(os.path.join(self.out, rel), t=t, camera=FRAME_CAMERA,
                       width=FRAME_SIZE[0], height=FRAME_SIZE[1])
            with open(stamp_path, "w") as f:
                json.dump(stamp, f)
        return rel, t

    def video(self, sw, case, name, column="pitch"):
        """An MP4 (H.264, FRAME_SIZE, the follow camera: the buoy, the pendulum and the
        free-surface mesh) of the tier's video_seconds of case around the peak of |column| in its
        analysis window, to videos/NAME.mp4, its first frame to videos/NAME.png (the poster the
        page shows before it plays); returns dict(src, poster, t0, t1, frames). Reused while its
        stamp (the case's done.json, the times, size, rate and camera) is unchanged."""
        case_dir = sw.case_dir(case)
        ts = np.genfromtxt(os.path.join(case_dir, "timeseries.csv"), delimiter=",", names=True)
        win = json.load(open(os.path.join(case_dir, "summary.json")))["window"]
        w0, w1 = win["t0_s"], min(win["t1_s"], float(ts["t"][-1]))
        inside = (ts["t"] >= w0) & (ts["t"] <= w1)
        peak = float(ts["t"][inside][int(np.argmax(np.abs(ts[column][inside])))])
        fps = self.cfg["video_fps"]
        n = max(2, int(round(min(self.cfg["video_seconds"], w1 - w0) * fps)))
        t0 = min(max(w0, peak - 0.5 * n / fps), w1 - (n - 1) / fps)
        t0 = max(0.0, round(t0 * fps) / fps)
        times = [t0 + i / fps for i in range(n)]
        rel = os.path.join("videos", name + ".mp4")
        poster = os.path.join("videos", name + ".png")
        path = os.path.join(self.out, rel)
        stamp_path = path + ".json"
        stamp = dict(done=open(os.path.join(case_dir, "done.json")).read(), t0=t0, frames=n,
                     fps=fps, size=list(FRAME_SIZE), camera=FRAME_CAMERA)
        if not (os.path.exists(stamp_path) and os.path.exists(path)
                and os.path.exists(os.path.join(self.out, poster))
                and json.load(open(stamp_path)) == stamp):
            os.makedirs(os.path.dirname(path), exist_ok=True)
            sim = bs.Simulation(sw.scenario(case))
            part = os.path.join(self.out, "videos", name + ".part.mp4")
            with bs.VideoWriter(part, FRAME_SIZE[0], FRAME_SIZE[1], fps=float(fps)) as v:
                for i, t in enumerate(times):
                    img = sim.render(t=t, camera=FRAME_CAMERA)
                    v.add(img)
                    if i == 0:
                        bs.write_png(os.path.join(self.out, poster), img)
            os.replace(part, path)
            with open(stamp_path, "w") as f:
                json.dump(stamp, f)
        return dict(src=rel, poster=poster, t0=times[0], t1=times[-1], frames=n)

    def savefig(self, fig, name):
        rel = os.path.join("plots", name + ".png")
        fig.tight_layout()
        fig.savefig(os.path.join(self.out, rel), dpi=100)
        plt.close(fig)
        return rel


def row(quantity, stated, ours, unit, relative=True):
    """One comparison row: the dissertation's stated value (STATED key), this code's value and
    the difference (absolute, and relative to the stated value)."""
    s = STATED[stated]
    diff = None if ours is None else ours - s["value"]
    rel = None if diff is None or not relative else diff / s["value"]
    return dict(quantity=quantity, unit=unit, dissertation=s["value"], ref=s["ref"],
                statement=s["text"], buoyscope=ours, difference=diff, relative_difference=rel)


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


# Section 5's statements (Sec. 5.7, the text around Table 5.2 and Figs. 5.7-5.14; the table's own
# numbers were an image and are lost, FACTS.md): only what the text says in numbers.
STATED.update({
    "fe_080": dict(value=0.76, unit="Hz", ref="Sec. 5.7, Fig. 5.10 (Run 43)",
                   text="in 0.80 Hz waves the drift shifted the encounter frequency to 0.76 Hz"),
    "fe_085": dict(value=0.76, unit="Hz", ref="Sec. 5.7, Fig. 5.11 (Run 41)",
                   text="in 0.85 Hz waves the drift shifts the encounter frequency to resonance "
                        "and past it, to a steady 0.76 Hz"),
    "fe_065": dict(value=0.65, unit="Hz", ref="Sec. 5.7, Fig. 5.8",
                   text="at 0.65 Hz the drift (double the Stokes drift) does not significantly "
                        "change the encounter frequency"),
})

# The dissertation's time-series figure of each wave frequency (Figs. 5.8-5.14).
S5_FIGURES = {0.65: "5.8", 0.75: "5.9", 0.80: "5.10", 0.85: "5.11", 0.90: "5.12", 0.95: "5.13",
              1.0: "5.14"}

# Section 5 and the videos, per tier: the frequencies of section 5 (cases of the s6 sweep, which
# runs them once for both sections) and the length and rate of every section's video.
for _tier, _extra in {
        "smoke": dict(s5_freqs=[0.8], video_seconds=1.0, video_fps=10),
        "quick": dict(s5_freqs=list(np.linspace(0.65, 1.0, 8)), video_seconds=8.0, video_fps=25),
        "full": dict(s5_freqs=list(np.linspace(0.65, 1.0, 8)), video_seconds=8.0, video_fps=25),
}.items():
    TIERS[_tier].update(_extra)


def case3_sweep(rep):
    """Case III in 3.2 cm regular waves over the s6 frequencies (the numerical runs of Sec. 5.9):
    the sweep of sections 5 and 6 (the second to ask finds its cases done)."""
    c = rep.cfg
    return rep.sweep("s6-case3-frequency", "case3-no-pendulum.toml",
                     dict({"waves.amplitude": 0.032, "solver.duration": c["s6_duration"],
                           "hydro.model": c["model"]}, **c.get("s6_set", {})),
                     [("waves.frequency_hz", c["s6_freqs"])],
                     "Case III drift vs wave frequency (Figs. 5.22, 5.23)")


def s5_timeseries(rep, sw, case, freq):
    """Figs. 5.8-5.14 from one run: heave, roll and pitch (top), surge (bottom), the analysis
    window of summary.json dashed."""
    d = sw.case_dir(case)
    ts = np.genfromtxt(os.path.join(d, "timeseries.csv"), delimiter=",", names=True)
    win = json.load(open(os.path.join(d, "summary.json")))["window"]
    fig_no = next((n for fr, n in S5_FIGURES.items() if abs(fr - freq) < 1e-6), None)
    fig, ax = plt.subplots(2, 1, figsize=(9, 5.2), sharex=True)
    ax[0].plot(ts["t"], ts["pitch"], lw=0.9, label="pitch")
    ax[0].plot(ts["t"], ts["roll"], lw=0.9, label="roll")
    ax[0].set_ylabel("angle (rad)")
    hv = ax[0].twinx()
    hv.plot(ts["t"], ts["z"], color="tab:green", lw=0.9, label="heave")
    hv.set_ylabel("heave z (m)")
    ax[1].plot(ts["t"], ts["x"], lw=0.9, color="tab:purple", label="surge x")
    ax[1].set_ylabel("surge x (m)")
    ax[1].set_xlabel("time (s)")
    for a in ax:
        for tw in (win["t0_s"], win["t1_s"]):
            a.axvline(tw, color="k", ls="--", lw=0.8)
        a.grid(alpha=0.3)
    ax[1].plot([], [], "k--", lw=0.8, label="analysis window (summary.json)")
    h0, l0 = ax[0].get_legend_handles_labels()
    h1, l1 = hv.get_legend_handles_labels()
    ax[0].legend(h0 + h1, l0 + l1, fontsize=7, loc="upper right")
    ax[1].legend(fontsize=7, loc="upper left")
    ax[0].set_title(f"{freq:.3g} Hz" + (f" (the dissertation's Fig. {fig_no})" if fig_no else ""))
    name = "s5_timeseries_%03d" % round(freq * 100)
    caption = (f"{freq:.3g} Hz ({case}): heave, roll and pitch above, surge below; the dashed "
               "lines bracket the analysis window of the numbers in the table"
               + (f", as in the dissertation's Fig. {fig_no}." if fig_no else "."))
    return dict(src=rep.savefig(fig, name), caption=caption)


def section5(rep):
    c = rep.cfg
    sw, t = case3_sweep(rep)
    f_all = t["waves.frequency_hz"]
    want = np.array(c["s5_freqs"])
    keep = [i for i in np.argsort(f_all) if np.min(np.abs(want - f_all[i])) < 1e-6]
    if not keep:
        sys.exit("report_dissertation: s5: none of the s5 frequencies is a done case of the "
                 "s6 sweep")
    t = t[keep]
    f, u, us = t["waves.frequency_hz"], t["drift_speed_m_s"], t["stokes_drift_m_s"]
    fe, pitch = t["encounter_frequency_hz"], t["pitch_amplitude_rad"]
    rao = t["pitch_rao_rad_per_rad"]
    ratio = u / us
    k = int(np.argmax(ratio))

    def at(freq, values):
        near = np.nonzero(np.abs(f - freq) < 1e-6)[0]
        return float(values[near[0]]) if len(near) else None

    rows = [dict(wave_frequency_hz=float(t["waves.frequency_hz"][i]),
                 wave_amplitude_m=float(sw.scenario(str(t["case"][i]))["waves.amplitude"]),
                 pitch_amplitude_rad=float(pitch[i]), pitch_rao=float(rao[i]),
                 heave_amplitude_m=float(t["heave_amplitude_m"][i]),
                 drift_speed_m_s=float(u[i]), encounter_frequency_hz=float(fe[i]),
                 stokes_drift_m_s=float(us[i]), drift_over_stokes=float(ratio[i]))
            for i in range(len(f))]
    fig, ax = plt.subplots(1, 4, figsize=(16, 4))
    ax[0].plot(f, rao, "o-", label="buoyscope")
    ax[0].axvline(STATED["pitch_exp"]["value"], color="grey", lw=0.8, ls=":",
                  label="measured pitch natural frequency 0.79 Hz (Sec. 5.4)")
    ax[0].set_xlabel("wave frequency (Hz)")
    ax[0].set_ylabel("pitch RAO: pitch amplitude / (k a) (-)")
    ax[0].set_title("Table 5.2: pitch RAO")
    ax[1].plot(f, u * 1000, "o-", label="buoyscope drift")
    ax[1].plot(f, us * 1000, "s:", color="grey", label="Stokes drift w k a^2 (eq. 5.1)")
    ax[1].set_xlabel("wave frequency (Hz)")
    ax[1].set_ylabel("drift speed (mm/s)")
    ax[1].set_title("Table 5.2: drift speed")
    ax[2].plot(f, fe, "o-", label="buoyscope")
    ax[2].plot(f, f, color="grey", lw=0.8, ls=":", label="no drift (f_e = f)")
    for key, fr in (("fe_065", 0.65), ("fe_080", 0.80), ("fe_085", 0.85)):
        ax[2].plot([fr], [STATED[key]["value"]], "r^", label=None if key != "fe_065" else
                   "dissertation (Sec. 5.7, Figs. 5.8, 5.10, 5.11)")
    ax[2].set_xlabel("wave frequency (Hz)")
    ax[2].set_ylabel("encounter frequency (Hz)")
    ax[2].set_title("Table 5.2: encounter frequency")
    ax[3].plot(fe, ratio, "o", label="buoyscope")
    ax[3].axvline(STATED["lockin_fe"]["value"], color="tab:red", lw=0.8, ls="--",
                  label="dissertation: peak at f_e ~0.76 Hz (Sec. 5.7)")
    ax[3].axhline(STATED["fast_ratio"]["value"], color="tab:red", lw=0.8, ls=":",
                  label="dissertation: ~10x Stokes near resonance")
    ax[3].plot([STATED["fe_065"]["value"]], [STATED["ratio_065"]["value"]], "r^",
               label="dissertation: ~2x at 0.65 Hz, f_e ~0.65 Hz (Fig. 5.8)")
    ax[3].set_xlabel("encounter frequency (Hz)")
    ax[3].set_ylabel("drift speed / Stokes drift (-)")
    ax[3].set_title("Fig. 5.7: nondimensional drift")
    for a in ax:
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    plot = rep.savefig(fig, "s5_table52")
    series = [s5_timeseries(rep, sw, str(t["case"][i]), float(f[i])) for i in range(len(f))]
    j = int(np.argmax(rao))
    case = str(t["case"][j])
    frame, tf = rep.frame(sw, case, "s5_peak_rao")
    video = rep.video(sw, case, "s5_peak_rao")
    return dict(model=c["model"] + " (3.2 cm waves as the dissertation's numerical runs, Sec. "
                "5.9; the experiment of Table 5.2 had 3.1 cm in the steady part of its wave "
                "groups; the cases are those of section 6)",
                compare=[row("encounter frequency in 0.80 Hz waves", "fe_080", at(0.80, fe), "Hz"),
                         row("encounter frequency in 0.85 Hz waves", "fe_085", at(0.85, fe), "Hz"),
                         row("encounter frequency in 0.65 Hz waves", "fe_065", at(0.65, fe), "Hz"),
                         row("drift / Stokes drift at 0.65 Hz", "ratio_065", at(0.65, ratio), "-"),
                         row("encounter frequency at the largest drift / Stokes", "lockin_fe",
                             float(fe[k]), "Hz"),
                         row("pitch amplitude at the largest drift / Stokes", "fast_pitch",
                             float(pitch[k]), "rad"),
                         row("largest drift / Stokes drift", "fast_ratio", float(ratio[k]), "-")],
                columns=[("wave_frequency_hz", "wave frequency", "Hz"),
                         ("wave_amplitude_m", "wave amplitude", "m"),
                         ("pitch_amplitude_rad", "pitch amplitude", "rad"),
                         ("pitch_rao", "pitch RAO", "-"),
                         ("heave_amplitude_m", "heave amplitude", "m"),
                         ("drift_speed_m_s", "drift speed", "m/s"),
                         ("encounter_frequency_hz", "encounter frequency", "Hz"),
                         ("stokes_drift_m_s", "Stokes drift", "m/s"),
                         ("drift_over_stokes", "drift / Stokes", "-")],
                rows=rows,
                figures=[dict(src=plot, caption="Table 5.2 as plots: the pitch RAO (pitch "
                              "amplitude over the wave slope k a), the drift beside the Stokes "
                              "drift, the encounter frequency (red: the dissertation's stated "
                              "values) and, right, Fig. 5.7: the drift over the Stokes drift "
                              "against the encounter frequency, whose experimental peak lies "
                              "just below the 0.79 Hz pitch resonance.")] + series,
                frames=[dict(src=frame, t=tf, caption=f"The case with the largest pitch RAO "
                             f"({float(f[j]):.3g} Hz, {case}) at its peak pitch, t = {tf:.2f} s.")],
                videos=[dict(video, caption=f"The case with the largest pitch RAO "
                             f"({float(f[j]):.3g} Hz, {case}), t = {video['t0']:.2f}-"
                             f"{video['t1']:.2f} s around its peak pitch, follow camera.")])


def section6(rep):
    c = rep.cfg
    sw, t = case3_sweep(rep)
    order = np.argsort(t["waves.frequency_hz"])
    t = t[order]
    f, u, us = t["waves.frequency_hz"], t["drift_speed_m_s"], t["stokes_drift_m_s"]
    fe, pitch = t["encounter_frequency_hz"], t["pitch_amplitude_rad"]
    ratio = u / us
    k = int(np.argmax(ratio))
    near = np.nonzero(np.abs(f - 0.65) < 0.005)[0]
    at065 = float(ratio[near[0]]) if len(near) else None
    rows = [dict(wave_frequency_hz=float(a), drift_speed_m_s=float(b), stokes_drift_m_s=float(s),
                 drift_over_stokes=float(r), encounter_frequency_hz=float(e),
                 pitch_amplitude_rad=float(p))
            for a, b, s, r, e, p in zip(f, u, us, ratio, fe, pitch)]
    fig, ax = plt.subplots(1, 4, figsize=(16, 4))
    ax[0].plot(f, ratio, "o-", label="buoyscope")
    ax[0].axhline(1, color="grey", lw=0.8, ls=":", label="Stokes drift")
    ax[0].axhline(STATED["fast_ratio"]["value"], color="tab:red", lw=0.8, ls="--",
                  label="dissertation: ~10x near resonance (Sec. 5.7)")
    ax[0].plot([0.65], [STATED["ratio_065"]["value"]], "r^",
               label="dissertation: ~2x at 0.65 Hz (Fig. 5.8)")
    ax[0].set_xlabel("wave frequency (Hz)")
    ax[0].set_ylabel("drift speed / Stokes drift (-)")
    ax[0].set_title("Fig. 5.22: drift")
    ax[1].plot(f, fe, "o-", label="buoyscope")
    ax[1].plot(f, f, color="grey", lw=0.8, ls=":", label="no drift (f_e = f)")
    ax[1].axhline(STATED["lockin_fe"]["value"], color="tab:red", lw=0.8, ls="--",
                  label="dissertation: peak drift at f_e ~0.76 Hz (Sec. 5.7)")
    ax[1].set_xlabel("wave frequency (Hz)")
    ax[1].set_ylabel("encounter frequency (Hz)")
    ax[1].set_title("Fig. 5.23: encounter frequency")
    ax[3].plot(fe, ratio, "o", label="buoyscope")
    ax[3].axvline(STATED["lockin_fe"]["value"], color="tab:red", lw=0.8, ls="--",
                  label="dissertation: peak drift at f_e ~0.76 Hz (Sec. 5.7)")
    ax[3].set_xlabel("encounter frequency (Hz)")
    ax[3].set_ylabel("drift speed / Stokes drift (-)")
    ax[3].set_title("Figs. 5.7, 5.23: drift vs encounter frequency")
    ax[2].plot(f, pitch, "o-", label="buoyscope")
    ax[2].axhline(STATED["fast_pitch"]["value"], color="tab:red", lw=0.8, ls="--",
                  label="dissertation: ~0.6 rad with fast drift (Sec. 5.7)")
    ax[2].set_xlabel("wave frequency (Hz)")
    ax[2].set_ylabel("pitch amplitude (rad)")
    ax[2].set_title("pitch amplitude")
    for a in ax:
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    plot = rep.savefig(fig, "s6_drift")
    case = str(t["case"][k])
    frame, tf = rep.frame(sw, case, "s6_peak_drift")
    video = rep.video(sw, case, "s6_peak_drift")
    return dict(model=c["model"],
                compare=[row("largest drift / Stokes drift", "fast_ratio", float(ratio[k]), "-"),
                         row("encounter frequency at the largest drift", "lockin_fe",
                             float(fe[k]), "Hz"),
                         row("pitch amplitude at the largest drift", "fast_pitch",
                             float(pitch[k]), "rad"),
                         row("drift / Stokes drift at 0.65 Hz", "ratio_065", at065, "-")],
                columns=[("wave_frequency_hz", "wave frequency", "Hz"),
                         ("drift_speed_m_s", "drift speed", "m/s"),
                         ("stokes_drift_m_s", "Stokes drift", "m/s"),
                         ("drift_over_stokes", "drift / Stokes", "-"),
                         ("encounter_frequency_hz", "encounter frequency", "Hz"),
                         ("pitch_amplitude_rad", "pitch amplitude", "rad")],
                rows=rows,
                figures=[dict(src=plot, caption="Left: drift over the Stokes drift, where the "
                              "dissertation's experiment is an order of magnitude above it near "
                              "resonance. Middle: a lock-in shows as a flat encounter frequency "
                              "below the no-drift diagonal. Third: pitch amplitude. Right: the drift "
                              "against the encounter frequency, where the dissertation's peak "
                              "lies just below the pitch resonance.")],
                frames=[dict(src=frame, t=tf, caption=f"The case with the largest drift "
                             f"({float(f[k]):.3g} Hz, {case}) at its peak pitch, t = {tf:.2f} s.")],
                videos=[dict(video, caption=f"The case with the largest drift ({float(f[k]):.3g} "
                             f"Hz, {case}), t = {video['t0']:.2f}-{video['t1']:.2f} s around its "
                             "peak pitch, follow camera: the hull moving down-wave with the "
                             "waves.")])


def section7(rep):
    c = rep.cfg
    sw, t = rep.sweep("s7-case1-power", "case1-pendulum-1kg.toml",
                      {"solver.duration": c["s7_duration"], "pendulum.initial_rate": 0.0,
                       "hydro.model": c["model"]},
                      [("waves.frequency_hz", c["s7_freqs"]),
                       ("pendulum.initial_angle", c["s7_angles"])],
                      "Case I power vs frequency and initial angle (Fig. 5.24)")
    f, ang, power = t["waves.frequency_hz"], t["pendulum.initial_angle"], t["mean_power_w"]
    # The experiment regressed on the pitch/roll response; the waves run along x, so this code's
    # pitch amplitude (summary.json) is that response here.
    response = t["pitch_amplitude_rad"]
    rows = []
    for fr in sorted(set(float(x) for x in f)):
        pw = power[f == fr]
        rows.append(dict(wave_frequency_hz=fr, runs=int(len(pw)), min_power_w=float(pw.min()),
                         mean_power_w=float(pw.mean()), max_power_w=float(pw.max())))
    r2 = None
    if len(power) >= 3 and np.ptp(response) > 0:
        fit = np.polyfit(response, power, 1)
        resid = power - np.polyval(fit, response)
        r2 = float(1 - np.sum(resid ** 2) / np.sum((power - power.mean()) ** 2))
    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    sc = ax[0].scatter(f, power, c=ang, cmap="viridis", label="buoyscope, one run per angle")
    fig.colorbar(sc, ax=ax[0], label="initial pendulum angle (rad)")
    ax[0].set_xlabel("wave frequency (Hz)")
    ax[0].set_ylabel("mean power (W)")
    ax[0].set_title("Fig. 5.24: power vs frequency")
    ax[1].plot(response, power, "o", label="buoyscope" + ("" if r2 is None else
                                                           f" (R^2 = {r2:.2f})"))
    if r2 is not None:
        xs = np.linspace(response.min(), response.max(), 2)
        ax[1].plot(xs, np.polyval(fit, xs), "k-", lw=0.8, label="linear regression")
    ax[1].plot([], [], " ", label="dissertation: experiment R^2 = 0.54 (Fig. 5.19)")
    ax[1].set_xlabel("pitch amplitude (rad)")
    ax[1].set_ylabel("mean power (W)")
    ax[1].set_title("Fig. 5.19: power vs pitch/roll response")
    for a in ax:
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    plot = rep.savefig(fig, "s7_power")
    k = int(np.argmax(power))
    case = str(t["case"][k])
    frame, tf = rep.frame(sw, case, "s7_peak_power")
    video = rep.video(sw, case, "s7_peak_power", column="pto_power")
    return dict(model=c["model"],
                compare=[row("R^2 of mean power on the pitch amplitude", "power_r2", r2,
                             "-")],
                columns=[("wave_frequency_hz", "wave frequency", "Hz"), ("runs", "runs", ""),
                         ("min_power_w", "lowest mean power", "W"),
                         ("mean_power_w", "mean over the angles", "W"),
                         ("max_power_w", "highest mean power", "W")],
                rows=rows,
                figures=[dict(src=plot, caption="Left: one point per run; the dissertation "
                              "finds power consistently low at low frequency and extremely "
                              "variable with the initial angle at the same frequency elsewhere "
                              "(Sec. 5.9). Right: power against the pitch amplitude with "
                              "its least-squares line.")],
                frames=[dict(src=frame, t=tf, caption=f"The run with the most power "
                             f"({float(f[k]):.3g} Hz, initial angle {float(ang[k]):.3g} rad, "
                             f"{case}) at its peak pitch, t = {tf:.2f} s.")],
                videos=[dict(video, caption=f"The run with the most power ({float(f[k]):.3g} Hz, "
                             f"initial angle {float(ang[k]):.3g} rad, {case}), t = "
                             f"{video['t0']:.2f}-{video['t1']:.2f} s around its peak PTO power, "
                             "follow camera: the pendulum against the clutch.")])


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


BUILDERS = {"s4": section4, "s5": section5, "s6": section6, "s7": section7, "s8": section8}


def fmt(v):
    """How a number of report.json is printed in the HTML (the test reads it back)."""
    if v is None:
        return "n/a"
    if isinstance(v, str):
        return v
    return "%.4g" % v


def cell(report, path):
    """A table cell showing the value at path (dotted, into report.json) with the path named."""
    v = report
    for p in path.split("."):
        v = v[int(p)] if isinstance(v, list) else v[p]
    return f'<td data-json="{html.escape(path)}">{html.escape(fmt(v))}</td>'


def section_html(report, sid, title, ref):
    s = report["sections"][sid]
    p = f"sections.{sid}"
    out = [f'<h2 id="{sid}">{html.escape(title)} ({html.escape(ref)})</h2>',
           f"<p>Model: {html.escape(s['model'])}. Run time of this section: "
           f'<span data-json="{p}.seconds">{fmt(s["seconds"])}</span> s.</p>',
           "<table><tr><th>quantity</th><th>the dissertation states</th><th>where</th>"
           "<th>buoyscope</th><th>difference</th><th>relative</th><th>unit</th></tr>"]
    for i, r in enumerate(s["compare"]):
        q = f"{p}.compare.{i}"
        out.append(f"<tr><td>{html.escape(r['quantity'])}<br><small>{html.escape(r['statement'])}"
                   f"</small></td>{cell(report, q + '.dissertation')}{cell(report, q + '.ref')}"
                   f"{cell(report, q + '.buoyscope')}{cell(report, q + '.difference')}"
                   f"{cell(report, q + '.relative_difference')}<td>{html.escape(r['unit'])}"
                   "</td></tr>")
    out.append("</table>")
    for fig in s["figures"] + s["frames"]:
        out.append(f'<figure><img src="{html.escape(fig["src"])}" alt="{html.escape(fig["src"])}">'
                   f"<figcaption>{html.escape(fig['caption'])}</figcaption></figure>")
    for vid in s.get("videos", []):
        out.append(f'<figure><video controls preload="metadata" width="{FRAME_SIZE[0]}" '
                   f'height="{FRAME_SIZE[1]}" src="{html.escape(vid["src"])}" '
                   f'poster="{html.escape(vid["poster"])}"></video>'
                   f"<figcaption>{html.escape(vid['caption'])}</figcaption></figure>")
    out.append("<details><summary>every run of this section</summary><table><tr>"
               + "".join(f"<th>{html.escape(lab)}{' (' + u + ')' if u else ''}</th>"
                         for _, lab, u in s["columns"]) + "</tr>")
    for i in range(len(s["rows"])):
        out.append("<tr>" + "".join(cell(report, f"{p}.rows.{i}.{k}") for k, _, _ in s["columns"])
                   + "</tr>")
    out.append("</table></details>")
    return "\n".join(out)


STYLE = ("body{font-family:sans-serif;max-width:1100px;margin:2em auto;line-height:1.4}"
         "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:3px 6px;"
         "font-size:90%;text-align:left}img{max-width:100%;border:1px solid #ddd}"
         "figcaption{font-size:90%;color:#444}.notyet{color:#888}")


def write_html(out, report):
    toc, body = [], []
    for sid, title, ref in SECTIONS:
        if sid in report["sections"]:
            toc.append(f'<li><a href="#{sid}">{html.escape(title)}</a> ({html.escape(ref)})</li>')
            body.append(section_html(report, sid, title, ref))
        else:
            toc.append(f'<li class="notyet">{html.escape(title)} ({html.escape(ref)}): '
                       "not yet</li>")
    page = ["<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
            "<title>The dissertation, regenerated</title>", f"<style>{STYLE}</style></head><body>",
            "<h1>The dissertation, regenerated</h1>",
            f"<p>J. G. Bretl (2009), rerun with buoyscope {html.escape(report['version'])}, tier "
            f'<b>{html.escape(report["tier"])}</b>, {html.escape(report["date"])}; every number '
            'below is in <a href="report.json">report.json</a>, the sweep files and their runs '
            'are in <a href="sweeps/">sweeps/</a>.</p>',
            "<h2>Contents</h2><ol>" + "\n".join(toc) + "</ol>"] + body + ["</body></html>"]
    tmp = os.path.join(out, "index.html.tmp")
    with open(tmp, "w") as f:
        f.write("\n".join(page) + "\n")
    os.replace(tmp, os.path.join(out, "index.html"))


def main():
    ap = argparse.ArgumentParser(prog="report_dissertation.py", description=__doc__.split("\n")[0])
    ap.add_argument("--out", required=True, help="the report's folder")
    ap.add_argument("--tier", choices=sorted(TIERS), default="quick")
    ap.add_argument("-j", "--jobs", type=int, default=2, help="sweep workers (default 2)")
    a = ap.parse_args(sys.argv[1:])
    if not bs.embedded:
        sys.exit("report_dissertation.py runs under `buoyscope script` (it starts `buoyscope "
                 "sweep` and `buoyscope decay`)")
    if a.jobs < 1:
        raise bs.InputError(f"-j {a.jobs}: allowed: 1 or more")
    if not bs.can_render:
        raise bs.InputError("this buoyscope build does not render (no OSMesa): the report needs "
                            "its frames")
    rep = Report(os.path.abspath(a.out), a.tier, a.jobs)
    report = dict(tier=a.tier, version=bs.__version__, date=time.strftime("%Y-%m-%d %H:%M UTC",
                  time.gmtime()), tier_settings=rep.cfg, stated=STATED, sections={},
                  not_yet=[sid for sid, _, _ in SECTIONS if sid not in BUILDERS])
    for sid, title, ref in SECTIONS:
        if sid not in BUILDERS:
            continue
        t0 = time.time()
        s = BUILDERS[sid](rep)
        s.update(title=title, ref=ref, seconds=round(time.time() - t0, 1))
        report["sections"][sid] = s
        print(f"report: {sid} {title}: {s['seconds']} s", flush=True)
    tmp = os.path.join(rep.out, "report.json.tmp")
    with open(tmp, "w") as f:
        json.dump(report, f, indent=1, default=float)
    os.replace(tmp, os.path.join(rep.out, "report.json"))
    # The HTML is made from the file just written, so that every number it shows is in it.
    write_html(rep.out, json.load(open(os.path.join(rep.out, "report.json"))))
    print(f"report: {os.path.join(rep.out, 'index.html')}")


main()
