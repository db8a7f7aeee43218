"""The dissertation, regenerated: reruns the dissertation's studies with this code and writes a
self-contained HTML report (README "Report").

    buoyscope report dissertation --out DIR [--tier smoke|quick|full] [-j N]
                     [--sections s1,s2,...] [--part K/M]
    (or: buoyscope script assets/scripts/report_dissertation.py with the same options)

Writes DIR/index.html (plain HTML, relative links, no network), DIR/report.json (every number
of the HTML), DIR/plots/*.png (matplotlib), DIR/frames/*.png (rendered frames), DIR/videos/*.mp4
(H.264, sections 5-7) and DIR/sweeps/ (the sweep files of the tier and their case folders).
The studies run through the sweep engine (`buoyscope sweep`, -j N workers): a rerun skips the
cases that are done and reruns only the changed ones; frames and videos are reused while their
case and times are unchanged. Sections 1-3 run `ch2-map`, `radiation`, `hump` and `beach`
(-j N at a time, each stamped with its arguments in DIR/sweeps/ and reused) and the 7-DOF
check's independent formulation in this script. Tiers: smoke (seconds; one short case per
section, for the test), quick (minutes on 2 cores; the froude-krylov model, section 3's BIM on
a coarse grid), full (hours; the sweep grids of assets/sweeps/, the weak-scatterer model for
the free-motion studies, the default discretization for section 3). The sections the report does not have yet
are listed as "not yet" in its table of contents. --sections builds only the sections named (a
long tier by parts: each part's runs are kept and reused by the next); the others are listed as
"not in this run".
"""
import argparse
import hashlib
import html
import json
import os
import subprocess
import re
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
    "ch2_zero_lag": dict(value=0.0, unit="-", ref="Sec. 2.2, eq. 2.5",
                         text="with pitch in phase with the wave slope the body-x components of "
                              "gravity and surge cancel, so the pendulum needs a pitch phase lag "
                              "to be excited"),
    "ch2_rotation": dict(value=1.0, unit="-", ref="Sec. 2.2, Fig. 2.2",
                         text="the pendulum motion at the peak power is continuous rotation with "
                              "a mean angular frequency equal to the forcing frequency"),
    "sec35_difference": dict(value=0.02, unit="rad", ref="Sec. 3.5, Fig. 3.3",
                             text="the largest difference between the 7-DOF model and Adams View "
                                  "(in the pendulum angle) is 0.02 rad"),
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
    "capture_width": dict(value=0.30, unit="-", ref="Ch. 6",
                          text="the power conversion reaches about 30 % of the power of the waves "
                               "passing through a width equal to the buoy diameter, at the higher "
                               "frequencies only"),
    "one_way_090": dict(value=0.5, unit="-", ref="Sec. 5.9, Figs. 5.15-5.18",
                        text="of four 1.0 kg runs at 0.9 Hz two ultimately rotate in a single "
                             "direction (opposite for the two) and two revolve and then reverse "
                             "direction several times"),
    "case2_parallel": dict(value=1.0, unit="-", ref="Sec. 5.9, App. C (Table B.2)",
                           text="the hull motions with the 0.25 kg pendulum closely parallel "
                                "those without a pendulum (Case III)"),
    "pitch_exp": dict(value=0.79, unit="Hz", ref="Sec. 5.4 (0.79 +- 0.01 Hz)",
                      text="measured pitch/roll natural frequency, Case III"),
    "heave_exp": dict(value=0.99, unit="Hz", ref="Sec. 5.4 (0.99 +- 0.02 Hz)",
                      text="measured heave natural frequency, Case III"),
    "pitch_model": dict(value=0.81, unit="Hz", ref="Sec. 5.9",
                        text="pitch natural frequency of the dissertation's numerical model"),
    "heave_model": dict(value=0.95, unit="Hz", ref="Sec. 5.9",
                        text="heave natural frequency of the dissertation's numerical model"),
}

# The dissertation's results, in the issue's order. A section this script does not compute is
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
    "smoke": dict(model="cummins", s4_freqs=[0.8], s4_duration=12.0,
                  s1_lags="0,90", s1_freqs="0.8,1.0", s1_bif_freqs="0.8,1.0", s1_bif_angles="1.5",
                  s1_bif_periods=20, s1_bif_transient=10, s2_duration=4.0, s2_step=0.005,
                  s3_heave_ka=[1.0], s3_surge_ka=[], s3_grid="tiny", s3_periods=4,
                  s3_convergence_modes=[], s3_hump=True, s3_beach=False,
                  s6_freqs=[0.8], s6_duration=12.0, decay_duration=8.0,
                  s6_group_freqs=[0.8], s6_amp_freqs=[0.8], s6_amps=[0.01, 0.032],
                  s6_amp_duration=12.0,
                  s7_freqs=[0.9], s7_angles=[1.5, 1.0], s7_duration=12.0,
                  s7_question=[("cummins", 12.0), ("cummins", 24.0)]),
    "quick": dict(model="cummins", s4_freqs=list(np.linspace(0.65, 1.0, 8)),
                  s1_lags="0:180:30", s1_freqs="0.5:1.5:0.1", s1_bif_freqs="0.5:1.5:0.05",
                  s1_bif_angles="0.5,2.5", s1_bif_periods=60, s1_bif_transient=30,
                  s2_duration=20.0, s2_step=0.005, s3_heave_ka=[0.5, 1.0, 2.0],
                  s3_surge_ka=[0.5, 1.0], s3_grid="coarse", s3_periods=6,
                  s3_convergence_modes=["heave"], s3_hump=True, s3_beach=True,
                  s4_duration=40.0, s6_freqs=list(np.linspace(0.65, 1.0, 8)), s6_duration=60.0,
                  s6_group_freqs=[0.8, 0.85, 0.9], s6_amp_freqs=[0.76, 0.8, 0.85],
                  s6_amps=[0.005, 0.01, 0.02, 0.032, 0.045], s6_amp_duration=40.0,
                  decay_duration=15.0, s7_freqs=list(np.linspace(0.7, 1.1, 9)),
                  s7_angles=list(np.linspace(1.0, 2.0, 11)), s7_duration=60.0,
                  s7_question=[("cummins", 60.0), ("cummins", 300.0)]),
    # Weak-scatterer s6: 110 steps per period keeps the 0.65 Hz step (T / 110 = 0.0140 s) under
    # the free-surface grid's stability limit at the default discretization (0.0144 s; the
    # model refuses T / 100 = 0.0154 s), the same steps per period at every frequency.
    "full": dict(model="weak-scatterer", s4_freqs=list(np.linspace(0.65, 1.0, 8)),
                 s1_lags=None, s1_freqs=None, s1_bif_freqs=None, s1_bif_angles=None,
                 s1_bif_periods=None, s1_bif_transient=None, s2_duration=20.0, s2_step=0.001,
                 s3_heave_ka=[0.2, 0.5, 1.0, 1.4, 2.0], s3_surge_ka=[0.5, 1.0, 1.4],
                 s3_grid="default", s3_periods=8,
                 s3_convergence_modes=["heave", "surge"], s3_hump=True, s3_beach=True,
                 s4_duration=60.0, s6_freqs=list(np.linspace(0.65, 1.0, 8)),
                 s6_duration=60.0, s6_set={"solver.steps_per_period": 110}, decay_duration=15.0,
                 s6_group_freqs=[0.8, 0.85, 0.9], s6_amp_freqs=[0.76, 0.8, 0.85],
                 s6_amps=[0.005, 0.01, 0.02, 0.032, 0.045], s6_amp_duration=40.0,
                 s7_freqs=list(np.linspace(0.7, 1.1, 9)), s7_angles=list(np.linspace(1.0, 2.0, 11)),
                 s7_duration=60.0,
                 s7_question=[("weak-scatterer", 60.0), ("cummins", 60.0), ("cummins", 300.0)]),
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
    def __init__(self, out, tier, jobs, part=None):
        self.out, self.tier, self.jobs, self.part = out, tier, jobs, part
        self.cfg = TIERS[tier]
        self.used = {}  # the sweeps of the section being built: name -> done and all cases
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
        share = []
        if self.part is not None:
            # Share K of M: the cases with index % M == K (the sweep engine's --task, which
            # needs at least M cases; a smaller sweep's share is its case K, or none).
            k, m = self.part
            tab = bs.Sweep(path, out=out).table()
            ids = list(tab["case"])
            share = (["--task", str(k), "--array-size", str(m)] if len(ids) >= m else
                     ["--case", str(ids[k])] if k < len(ids) and tab["status"][k] != "done"
                     else None)
        r = None if share is None else subprocess.run(
            [self.exe, "sweep", path, "--out", out, "-j", str(self.jobs), "--format", "csv"]
            + share, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if r is not None and r.returncode != 0:
            sys.exit(f"report_dissertation: sweep {path} failed (exit {r.returncode}):\n"
                     + r.stdout[-3000:])
        sw = bs.Sweep(path, out=out)
        table = sw.table()
        done = table[table["status"] == "done"]
        self.used[name] = dict(done=int(len(done)), cases=int(len(table)))
        if len(done) == 0:
            sys.exit(f"report_dissertation: sweep {path}: no case done yet (--part "
                     f"{self.part[0]}/{self.part[1]} ran none of its cases); run another part")
        return sw, done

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


# ------------------------------------------------------------------ sections 1-3 (Chs. 2-4)
def run_cached(rep, name, args, outputs):
    """Runs `buoyscope ARGS` unless the same command already wrote OUTPUTS: DIR/sweeps/NAME.json
    stamps the arguments, the program's version and the text of the scenario files named in
    them (a rerun after a change redoes only the changed commands). Returns the wall seconds of
    the run that wrote the outputs."""
    stamp_path = os.path.join(rep.out, "sweeps", name + ".json")
    files = {a: open(a).read() for a in args if a.endswith(".toml") and os.path.exists(a)}
    stamp = dict(args=args, version=bs.__version__, files=files)
    if os.path.exists(stamp_path) and all(os.path.exists(o) for o in outputs):
        old = json.load(open(stamp_path))
        if {k: old.get(k) for k in stamp} == stamp:
            return old["wall_s"]
    t0 = time.time()
    r = subprocess.run([rep.exe] + args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       text=True)
    if r.returncode != 0:
        sys.exit(f"report_dissertation: buoyscope {' '.join(args)} failed (exit "
                 f"{r.returncode}):\n" + r.stdout[-3000:])
    stamp["wall_s"] = round(time.time() - t0, 2)
    with open(stamp_path + ".tmp", "w") as f:
        json.dump(stamp, f)
    os.replace(stamp_path + ".tmp", stamp_path)
    return stamp["wall_s"]


def reference_row(quantity, value, ref, statement, ours, unit):
    """A comparison row against an independent reference where the dissertation gives no number
    (its figure compares with the same reference): the same fields as row()."""
    diff = None if ours is None else ours - value
    rel = None if diff is None or value == 0 else diff / value
    return dict(quantity=quantity, unit=unit, dissertation=value, ref=ref, statement=statement,
                buoyscope=ours, difference=diff, relative_difference=rel)


def render_once(rep, name, scenario, t, camera):
    """Renders scenario at time t to frames/NAME.png unless the same frame is there: stamped
    with the scenario's text, t, the camera, the size and the program's version. Returns the
    relative path."""
    rel = os.path.join("frames", name + ".png")
    stamp_path = os.path.join(rep.out, rel + ".json")
    stamp = dict(scenario=scenario.to_toml(False), t=t, camera=camera, size=list(FRAME_SIZE),
                 version=bs.__version__)
    if not (os.path.exists(stamp_path) and os.path.exists(os.path.join(rep.out, rel))
            and json.load(open(stamp_path)) == stamp):
        bs.Simulation(scenario).render(os.path.join(rep.out, rel), t=t, camera=camera,
                                       width=FRAME_SIZE[0], height=FRAME_SIZE[1])
        with open(stamp_path, "w") as f:
            json.dump(stamp, f)
    return rel


def section1(rep):
    c = rep.cfg
    scenario = os.path.join(SCENARIOS, "prescribed-ch2.toml")
    out = os.path.join(rep.out, "sweeps", "s1-ch2-map")
    args = ["ch2-map", scenario, "--out", out]
    for opt, key in (("--lags-deg", "s1_lags"), ("--freqs-hz", "s1_freqs"),
                     ("--bif-freqs-hz", "s1_bif_freqs"), ("--bif-angles", "s1_bif_angles"),
                     ("--bif-periods", "s1_bif_periods"), ("--bif-transient", "s1_bif_transient")):
        if c[key] is not None:  # None: the command's default (Ch. 2's grid)
            args += [opt, str(c[key])]
    pm_path, bif_path = os.path.join(out, "power_map.csv"), os.path.join(out, "bifurcation.csv")
    run_cached(rep, "s1-ch2-map", args, [pm_path, bif_path])
    pm = np.genfromtxt(pm_path, delimiter=",", names=True)
    bif = np.genfromtxt(bif_path, delimiter=",", names=True)
    lags, freqs = np.unique(pm["lag_deg"]), np.unique(pm["frequency_hz"])
    P = np.full((len(lags), len(freqs)), np.nan)
    for r in pm:
        P[np.searchsorted(lags, r["lag_deg"]), np.searchsorted(freqs, r["frequency_hz"])] = \
            r["mean_power_w"]
    i, j = np.unravel_index(np.nanargmax(P), P.shape)
    lag_pk, f_pk, p_pk = float(lags[i]), float(freqs[j]), float(P[i, j])
    best = np.nanmax(P, axis=0)
    zero = P[0] if lags[0] == 0 else None
    zero_ratio = None if zero is None else float(np.max(zero[best > 0] / best[best > 0]))
    # The pendulum at the map's peak: the same prescribed run, its mean rate over the second
    # half against the forcing frequency.
    base = bs.Scenario(scenario)
    periods = 10  # ch2-map's default --periods, as in Ch. 2
    sets = [f"hydro.pitch_phase_lag_deg={lag_pk!r}", f"waves.frequency_hz={f_pk!r}",
            f"solver.duration={periods / f_pk!r}"]
    sim = bs.Simulation(base, set=sets)
    sim.advance_to(periods / f_pk)
    ts = sim.timeseries()
    half = ts["t"] >= ts["t"][-1] / 2
    th, eh = ts["t"][half], ts["eta7"][half]
    rate = (eh[-1] - eh[0]) / (th[-1] - th[0])
    rotation = float(abs(rate) / (2 * np.pi * f_pk))
    last = ts["t"] >= ts["t"][-1] - 1 / f_pk
    t_frame = float(ts["t"][last][np.argmax(np.abs(ts["pitch"][last]))])
    # Is the map's power the steady state? The same run continued to 6 x the map's periods:
    # the rms pendulum rate over the map's periods and over the last of them.
    long = bs.Simulation(base, set=sets[:2] + [f"solver.duration={6 * periods / f_pk!r}"])
    long.advance_to(6 * periods / f_pk)
    tl = long.timeseries()
    rms_map = float(np.sqrt(np.mean(tl["eta7_dot"][tl["t"] <= periods / f_pk] ** 2)))
    rms_late = float(np.sqrt(np.mean(tl["eta7_dot"][tl["t"] >= 5 * periods / f_pk] ** 2)))
    bif_lag = float(base["hydro.pitch_phase_lag_deg"])
    rows = [dict(frequency_hz=float(f), best_lag_deg=float(lags[np.nanargmax(P[:, k])]),
                 max_power_w=float(best[k]),
                 zero_lag_power_w=None if zero is None else float(zero[k]))
            for k, f in enumerate(freqs)]

    fig, ax = plt.subplots(1, 2, figsize=(13, 4.3))
    df = (freqs[1] - freqs[0]) / 2 if len(freqs) > 1 else 0.05
    dl = (lags[1] - lags[0]) / 2 if len(lags) > 1 else 15
    im = ax[0].imshow(P, origin="lower", aspect="auto", cmap="viridis",
                      extent=[freqs[0] - df, freqs[-1] + df, lags[0] - dl, lags[-1] + dl])
    fig.colorbar(im, ax=ax[0], label="mean power (W)")
    ax[0].plot([f_pk], [lag_pk], "r*", ms=12, label=f"buoyscope peak {p_pk:.3g} W")
    if zero is not None:
        ax[0].axhline(0, color="w", lw=3, ls="--",
                      label="dissertation: no excitation at zero lag (eq. 2.5)")
    ax[0].set_xlabel("wave frequency (Hz)")
    ax[0].set_ylabel("pitch phase lag (deg)")
    ax[0].set_title("Fig. 2.2: mean power, 1 kg, r = 0.25 m")
    ax[0].legend(fontsize=7, loc="upper right")
    for a0 in sorted(set(bif["initial_angle"])):
        sel = bif["initial_angle"] == a0
        ax[1].plot(bif["frequency_hz"][sel], bif["eta7_dot"][sel], ".", ms=3,
                   label=f"buoyscope, initial angle {a0:g} rad")
    fb = np.array([bif["frequency_hz"].min(), bif["frequency_hz"].max()])
    ax[1].plot(fb, 2 * np.pi * fb, "r--", lw=0.8,
               label="dissertation: rotation at the forcing frequency, +-2 pi f (Sec. 2.2)")
    ax[1].plot(fb, -2 * np.pi * fb, "r--", lw=0.8)
    ax[1].set_xlabel("wave frequency (Hz)")
    ax[1].set_ylabel("pendulum rate, once per period (rad/s)")
    ax[1].set_title(f"Fig. 2.3: bifurcation diagram, lag {bif_lag:g} deg")
    if bif_lag in lags:
        tw = ax[1].twinx()
        tw.plot(freqs, P[np.searchsorted(lags, bif_lag)], "k-", lw=0.8,
                label=f"mean power at {bif_lag:g} deg (map)")
        tw.set_ylabel("mean power (W)")
        tw.legend(fontsize=7, loc="lower right")
    ax[1].legend(fontsize=7, loc="upper left")
    for a in ax:
        a.grid(alpha=0.3)
    plot = rep.savefig(fig, "s1_power_map")

    frame_sc = bs.Scenario(scenario, set=sets)
    rel = render_once(rep, "s1_peak_power", frame_sc, t_frame, FRAME_CAMERA)
    return dict(model="prescribed (hull motion imposed: surge and heave RAO 1, pitch k a lagging "
                      "the wave slope; linear-damper PTO c = 0.02 N m s; `buoyscope ch2-map`)",
                compare=[row("power at zero lag / the best lag's, largest over the frequencies",
                             "ch2_zero_lag", zero_ratio, "-", relative=False),
                         row(f"mean pendulum rate / forcing frequency at the map's peak "
                             f"({f_pk:.3g} Hz, {lag_pk:g} deg)", "ch2_rotation", rotation, "-")],
                columns=[("frequency_hz", "wave frequency", "Hz"),
                         ("best_lag_deg", "lag of the most power", "deg"),
                         ("max_power_w", "most power", "W"),
                         ("zero_lag_power_w", "power at zero lag", "W")],
                rows=rows,
                figures=[dict(src=plot, caption="Left: mean PTO power over the simulated "
                              "periods for each pitch phase lag and wave frequency (10 periods at "
                              "T/1000 as in Ch. 2); the zero-lag row is where eq. 2.5 cancels the "
                              "first-order excitation. Right: the pendulum rate sampled once per "
                              "wave period after the transient, one colour per initial angle: a "
                              "single point per frequency is a periodic response, a vertical "
                              "smear quasi-periodic or chaotic motion; points near the dashed "
                              "lines are rotation at the forcing frequency, where the black "
                              "power curve should be high. At the map's peak the rms pendulum "
                              f"rate is {rms_map:.3g} rad/s over the map's {periods} periods "
                              f"and {rms_late:.3g} rad/s over periods {5 * periods}-"
                              f"{6 * periods} of a longer run: a rate that falls this way "
                              "means the map's power is the release transient of the initial "
                              "angle, not a steady response.")],
                frames=[dict(src=rel, t=t_frame, caption=f"The map's peak ({f_pk:.3g} Hz, lag "
                             f"{lag_pk:g} deg) at peak pitch in the last period, t = "
                             f"{t_frame:.2f} s.")])


# The independent formulation of Sec. 3.5 (a port of the oracle of tests/physics/dynamics_test):
# Lagrange's equations in inertial coordinates q = (X, Y, Z, roll, pitch, yaw, eta7) with 3-2-1
# Euler angles (R = Rz(yaw) Ry(pitch) Rx(roll)), the mass matrix from the position Jacobians of
# the hull CG and the pendulum point mass and the angular-velocity Jacobian, dM/dq by central
# differences, M qdd = Q + dT/dq - Mdot qd, RK4. It shares nothing with buoyscope's body-frame
# quaternion formulation but the parameters.
def _rot(axis, a):
    c, s = np.cos(a), np.sin(a)
    o, z = np.ones_like(a), np.zeros_like(a)
    m = {0: [[o, z, z], [z, c, -s], [z, s, c]], 1: [[c, z, s], [z, o, z], [-s, z, c]],
         2: [[c, -s, z], [s, c, z], [z, z, o]]}[axis]
    return np.stack([np.stack(r, -1) for r in m], -2)


def _skew(v):
    return np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]], float)


class LagrangeOracle:
    def __init__(self, hull_mass, mass, g, cg, pivot, inertia_cg, plane, arm, moment, omega):
        self.M, self.m, self.g, self.arm, self.omega = hull_mass, mass, g, arm, omega
        self.rg, self.pivot, self.moment = (np.asarray(v, float) for v in (cg, pivot, moment))
        self.Ig, self.plane = np.asarray(inertia_cg, float), np.asarray(plane, float)

    def jacobians(self, q):
        """For a batch q (n, 7): the Jacobians (n, 3, 7) of the CG, the pendulum mass and the
        inertial angular velocity, and R (n, 3, 3)."""
        n = q.shape[0]
        A, B, C = _rot(2, q[:, 5]), _rot(1, q[:, 4]), _rot(0, q[:, 3])
        AB = A @ B
        R = AB @ C
        dR = [AB @ _skew([1, 0, 0]) @ C, A @ _skew([0, 1, 0]) @ B @ C, _skew([0, 0, 1]) @ R]
        e = q[:, 6]
        r = self.pivot + self.arm * np.stack([np.cos(e), np.sin(e), np.zeros(n)], -1) @ self.plane.T
        r_e = self.arm * np.stack([-np.sin(e), np.cos(e), np.zeros(n)], -1) @ self.plane.T
        JG, Jm, Jw = np.zeros((n, 3, 7)), np.zeros((n, 3, 7)), np.zeros((n, 3, 7))
        JG[:, :, :3] = Jm[:, :, :3] = np.eye(3)
        for k in range(3):
            JG[:, :, 3 + k] = dR[k] @ self.rg
            Jm[:, :, 3 + k] = np.einsum("nij,nj->ni", dR[k], r)
        Jm[:, :, 6] = np.einsum("nij,nj->ni", R, r_e)
        Jw[:, :, 3] = AB[:, :, 0]  # omega = yaw' z + pitch' (Rz y) + roll' (Rz Ry x)
        Jw[:, :, 4] = A[:, :, 1]
        Jw[:, 2, 5] = 1.0
        return JG, Jm, Jw, R

    def mass(self, q):
        JG, Jm, Jw, R = self.jacobians(q)
        T = lambda a: np.swapaxes(a, 1, 2)  # noqa: E731
        I = R @ self.Ig @ T(R)
        return self.M * T(JG) @ JG + T(Jw) @ I @ Jw + self.m * T(Jm) @ Jm, (JG, Jm, Jw, R)

    def accel(self, t, q, qd, h=1e-6):
        qs = np.repeat(q[None], 15, axis=0)
        qs[1:8] += h * np.eye(7)
        qs[8:] -= h * np.eye(7)
        Ms, (JG, Jm, Jw, R) = self.mass(qs)
        dM = (Ms[1:8] - Ms[8:]) / (2 * h)  # dM / dq_k
        Mdot = np.einsum("kij,k->ij", dM, qd)
        dTdq = 0.5 * np.einsum("i,kij,j->k", qd, dM, qd)
        Q = -(self.M * self.g * JG[0, 2] + self.m * self.g * Jm[0, 2])
        Q = Q + Jw[0].T @ (R[0] @ (self.moment * np.cos(self.omega * t)))  # body-frame moment
        return np.linalg.solve(Ms[0], Q + dTdq - Mdot @ qd)

    def run(self, q0, t_end, h, every):
        """RK4 at step h from rest at q0; returns the times and q every `every` steps."""
        q, qd = np.array(q0, float), np.zeros(7)
        ts, qs = [0.0], [q.copy()]
        for k in range(int(round(t_end / h))):
            t = k * h
            a1 = self.accel(t, q, qd)
            a2 = self.accel(t + h / 2, q + h / 2 * qd, qd + h / 2 * a1)
            a3 = self.accel(t + h / 2, q + h / 2 * (qd + h / 2 * a1), qd + h / 2 * a2)
            a4 = self.accel(t + h, q + h * (qd + h / 2 * a2), qd + h * a3)
            q = q + h * qd + h * h / 6 * (a1 + a2 + a3)
            qd = qd + h / 6 * (a1 + 2 * a2 + 2 * a3 + a4)
            if (k + 1) % every == 0:
                ts.append((k + 1) * h)
                qs.append(q.copy())
        return np.array(ts), np.array(qs)


def section2(rep):
    c = rep.cfg
    sc = bs.Scenario(os.path.join(SCENARIOS, "vacuum-pitch-moment.toml"))
    sc["pendulum.initial_angle"] = 0.3  # off the symmetry plane: all seven DOF couple
    sc["solver.duration"] = c["s2_duration"]
    for key in ("external.force", "initial.velocity", "initial.angular_velocity"):
        if np.any(np.asarray(sc[key], float)):
            raise bs.InputError(f"s2: the independent formulation assumes {key} = 0")
    sim = bs.Simulation(sc)
    sim.advance_to(c["s2_duration"])
    ts = sim.timeseries()
    inertia = np.asarray(sc["hull.inertia"], float).reshape(3, 3)
    if not np.any(inertia):  # zero: from the gyration radii, as engine/physics/model.cpp
        inertia = np.diag(sc["hull.mass"] * np.asarray(sc["hull.gyration_radii"]) ** 2)
    oracle = LagrangeOracle(sc["hull.mass"], sc["pendulum.mass"], sc["environment.gravity"],
                            sc["hull.cg"], sc["pendulum.pivot"], inertia,
                            _rot(0, np.radians(sc["pendulum.plane_angle_deg"])),
                            sc["pendulum.arm_length"], sc["external.moment"],
                            sc["external.frequency_rad_s"])
    h = c["s2_step"]
    every = max(1, int(round(1 / (sc["output.rate_hz"] * h))))
    q0 = np.zeros(7)
    q0[6] = sc["pendulum.initial_angle"]
    # The independent run is stamped with the scenario, its step and this script's text, so a
    # rerun reuses it.
    cache = os.path.join(rep.out, "sweeps", "s2-lagrange.npz")
    stamp = json.dumps(dict(scenario=sc.to_toml(False), step=h, every=every,
                            code=hashlib.sha1(open(__file__, "rb").read()).hexdigest()),
                       sort_keys=True)
    old = np.load(cache) if os.path.exists(cache) else None
    if old is not None and str(old["stamp"]) == stamp:
        to, qo, oracle_s = old["t"], old["q"], float(old["seconds"])
    else:
        t0 = time.time()
        to, qo = oracle.run(q0, c["s2_duration"], h, every)
        oracle_s = time.time() - t0
        np.savez(cache + ".tmp.npz", t=to, q=qo, seconds=oracle_s, stamp=stamp)
        os.replace(cache + ".tmp.npz", cache)
    t = ts["t"]
    ref = {name: np.interp(t, to, qo[:, k]) for k, name in
           ((3, "roll"), (4, "pitch"), (5, "yaw"), (6, "eta7"))}
    diff = {name: np.abs(np.remainder(ts[name] - ref[name] + np.pi, 2 * np.pi) - np.pi)
            for name in ref}
    d_eta = float(diff["eta7"].max())
    d_euler = float(max(diff[n].max() for n in ("roll", "pitch", "yaw")))
    rows = [dict(coordinate=n, largest_excursion_rad=float(np.max(np.abs(ref[n] - ref[n][0]))),
                 largest_difference_rad=float(diff[n].max())) for n in ("eta7", "roll", "pitch",
                                                                        "yaw")]
    fig, ax = plt.subplots(1, 3, figsize=(15, 4))
    ax[0].plot(t, ts["eta7"], lw=1.5, label="buoyscope")
    ax[0].plot(t, ref["eta7"], "k--", lw=0.8, label="independent Lagrange formulation")
    ax[0].set_ylabel("pendulum angle eta7 (rad)")
    ax[0].set_title("Fig. 3.3: pendulum angle")
    for n, col in (("roll", "tab:blue"), ("pitch", "tab:orange"), ("yaw", "tab:green")):
        ax[1].plot(t, ts[n], color=col, lw=1.5, label=f"{n}, buoyscope")
        ax[1].plot(t, ref[n], "k--", lw=0.6)
    ax[1].plot([], [], "k--", lw=0.6, label="independent Lagrange formulation")
    ax[1].set_ylabel("3-2-1 Euler angle (rad)")
    ax[1].set_title("hull orientation")
    for n in ("eta7", "roll", "pitch", "yaw"):
        ax[2].semilogy(t[1:], np.maximum(diff[n][1:], 1e-16), lw=0.8, label=f"|d {n}|")
    ax[2].axhline(STATED["sec35_difference"]["value"], color="tab:red", ls="--", lw=0.8,
                  label="dissertation: 0.02 rad vs Adams View (Sec. 3.5)")
    ax[2].set_ylabel("|buoyscope - independent| (rad)")
    ax[2].set_title("differences")
    for a in ax:
        a.set_xlabel("time (s)")
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    plot = rep.savefig(fig, "s2_seven_dof")
    k = int(np.argmax(np.abs(ts["pitch"])))
    tf = float(t[k])
    # The hull falls freely (no water): a side camera aimed at where it is then.
    camera = dict(preset="side", target=[float(ts[a][k]) for a in ("x", "y", "z")])
    rel = render_once(rep, "s2_peak_pitch", sc, tf, camera)
    return dict(model=f"none (vacuum: gravity and the body-frame moment F5 = cos(5.2 t) N m only; "
                      f"buoyscope's {sc['solver.integrator']} at dt = {sim.dt:g} s) against "
                      f"Lagrange's equations in inertial coordinates (X, 3-2-1 Euler angles, "
                      f"eta7) written in numpy in this script, RK4 at {h:g} s "
                      f"({oracle_s:.1f} s)",
                compare=[row("largest pendulum-angle difference to the independent formulation",
                             "sec35_difference", d_eta, "rad"),
                         row("largest Euler-angle difference to the independent formulation",
                             "sec35_difference", d_euler, "rad")],
                columns=[("coordinate", "coordinate", ""),
                         ("largest_excursion_rad", "largest excursion from the start", "rad"),
                         ("largest_difference_rad", "largest difference", "rad")],
                rows=rows,
                figures=[dict(src=plot, caption=f"The Case I hull and 1 kg pendulum in vacuum "
                              f"for {c['s2_duration']:g} s from eta7 = 0.3 rad, driven by a "
                              "body-frame pitch moment cos(5.2 t): buoyscope (solid) and the "
                              "independent formulation (dashed) on top of each other; right, "
                              "their differences against the dissertation's 0.02 rad against "
                              "Adams View.")],
                frames=[dict(src=rel, t=tf, caption=f"The falling hull (seen from the side, "
                             f"{-float(ts['z'][k]):.0f} m below its start) at its peak pitch, t = "
                             f"{tf:.2f} s, with the pendulum.")])


def simpson(a, b, n):
    """The nodes and weights of Simpson's rule on [a, b] with n (even) panels."""
    x = np.linspace(a, b, n + 1)
    w = np.full(n + 1, 2.0)
    w[1::2] = 4.0
    w[[0, -1]] = 1.0
    return x, w * (b - a) / (3 * n)


def bessel_j0_y0(x):
    """J0 and Y0 of an array x > 0 from their integral forms (numpy only):
    J0 = 1/pi int_0^pi cos(x sin t) dt, Y0 = 1/pi int_0^pi sin(x sin t) dt
    - 2/pi int_0^inf exp(-x sinh t) dt (Simpson's rule)."""
    x = np.asarray(x, float)[..., None]
    th, w = simpson(0, np.pi, 400)
    j0 = (np.cos(x * np.sin(th)) @ w) / np.pi
    s, ws = simpson(0, 12, 4800)
    y0 = (np.sin(x * np.sin(th)) @ w) / np.pi - 2 / np.pi * (np.exp(-x * np.sinh(s)) @ ws)
    return j0, y0


def cauchy_poisson(r, t, A, s, g):
    """The linear deep-water spreading of eta(r, 0) = A exp(-r^2 / s^2), phi = 0:
    eta = A s^2 / 2 int_0^inf k exp(-k^2 s^2 / 4) J0(k r) cos(sqrt(g k) t) dk (Simpson's rule
    to k = 14 / s), for one r and an array t."""
    k, w = simpson(0, 14 / s, 3000)
    j0 = bessel_j0_y0(k * r)[0] if r > 0 else np.ones_like(k)
    f = k * np.exp(-k * k * s * s / 4) * j0
    return A * s * s / 2 * (np.cos(np.sqrt(g * k)[None, :] * np.asarray(t)[:, None]) @ (f * w))


def hulme_table(mode):
    """Hulme (1982) from the repository's copy: tests/data in the source tree, data/ beside the
    scripts in an installed share folder."""
    name = f"hulme-1982-hemisphere-{mode}.csv"
    for d in (os.path.join(ASSETS, "data"), os.path.join(os.path.dirname(ASSETS), "tests",
                                                         "data")):
        path = os.path.join(d, name)
        if os.path.exists(path):
            lines = [ln for ln in open(path) if not ln.startswith("#")]
            return path, np.genfromtxt(lines, delimiter=",", names=True)
    sys.exit(f"report_dissertation: {name} not found in {ASSETS}/data or the source tree's "
             "tests/data")


# The radiation discretizations: "tiny" the grid of tests/cli/bim_commands_test.cpp (8 x 4 body
# panels, 8 nodes per wavelength; the smoke tier), "coarse" the unit-tier grid of
# tests/bim/test_radiation.cpp
# (12 x 6 body panels, 10 nodes per wavelength, inner region 0.5 and beach 1.0 wavelengths),
# "default" the dissertation's (Sec. 4.6: 16 x 9, 30 nodes per wavelength, T/100).
S3_GRIDS = {"tiny": ["hull.radial_sections=8", "hull.vertical_sections=4",
                     "hydro.bim.nodes_per_wavelength=8", "hydro.bim.inner_radius=0.4",
                     "hydro.bim.beach_width=0.5"],
            "coarse": ["hull.radial_sections=12", "hull.vertical_sections=6",
                       "hydro.bim.nodes_per_wavelength=10", "hydro.bim.inner_radius=0.5",
                       "hydro.bim.beach_width=1.0"],
            "default": []}
# The convergence sets about each grid (App. C.1): steps per period, body panels (radial x
# vertical), free-surface nodes per wavelength; the middle value is the grid's own.
S3_CONVERGENCE = {"coarse": dict(steps=[80, 100, 130], body=[(8, 4), (12, 6), (16, 9)],
                                 surface=[8, 10, 15]),
                  "default": dict(steps=[80, 100, 200], body=[(8, 4), (16, 9), (24, 13)],
                                  surface=[15, 30, 45])}


def radiation_job(rep, mode, ka, grid, extra=(), steps=None):
    """The `buoyscope radiation` run of one ka on a grid (S3_GRIDS) with extra --set and an
    explicit step count (None: the command's default, raised to the stability limit): a job
    for run_jobs, named by its settings."""
    c = rep.cfg
    name = f"s3-{mode}-ka{ka:g}-{grid}" + "".join(
        "-" + e.split(".")[-1].replace("_sections", "").replace("nodes_per_wavelength", "npw")
        .replace("=", "") for e in extra) + ("" if steps is None else f"-spp{steps}")
    csv = os.path.join(rep.out, "sweeps", name + ".csv")
    args = ["radiation", "--radius", "1", "--mode", mode, "--ka", repr(float(ka)), "--out", csv,
            "--periods", str(c["s3_periods"]), "--fit-periods", "3" if c["s3_periods"] >= 6
            else "2"]
    if steps is not None:
        args += ["--steps-per-period", str(steps)]
    for s in list(S3_GRIDS[grid]) + list(extra):
        args += ["--set", s]
    return name, args, [csv]


def run_jobs(rep, jobs):
    """Runs the (name, args, outputs) jobs with run_cached, -j of them at a time; returns their
    wall seconds by name."""
    from concurrent.futures import ThreadPoolExecutor
    unique = {name: (args, outputs) for name, args, outputs in jobs}
    with ThreadPoolExecutor(max_workers=rep.jobs) as pool:
        futures = {name: pool.submit(run_cached, rep, name, args, outputs)
                   for name, (args, outputs) in unique.items()}
        return {name: f.result() for name, f in futures.items()}


def radiation_result(job, walls):
    name, _, (csv,) = job
    r = np.genfromtxt(csv, delimiter=",", names=True)
    return dict(added_mass=float(r["added_mass"]), damping=float(r["damping"]),
                added_mass_inf=float(r["added_mass_inf"]), unknowns=int(r["unknowns"]),
                wall_s=float(walls[name]))


def section3(rep):
    c = rep.cfg
    grid = c["s3_grid"]
    tables = {m: hulme_table(m) for m in ("heave", "surge")}
    # Every run of the section first, -j at a time: the Hulme points, the convergence sets
    # about the grid's own (App. C.1; ka = 1), the hump and the beach.
    hulme_jobs = {(mode, float(ka)): radiation_job(rep, mode, ka, grid)
                  for mode, kas in (("heave", c["s3_heave_ka"]), ("surge", c["s3_surge_ka"]))
                  for ka in kas}
    conv_jobs = {}
    if c["s3_convergence_modes"]:
        # The middle value of each set is the grid's own: that run is the Hulme run at ka = 1
        # (the default 100 steps per period, above the stability limit there).
        cs = S3_CONVERGENCE[grid]
        for mode in c["s3_convergence_modes"]:
            for kind in ("steps", "body", "surface"):
                for i, v in enumerate(cs[kind]):
                    extra, steps = [], None
                    if i != 1 and kind == "steps":
                        steps = v
                    elif i != 1 and kind == "body":
                        extra = [f"hull.radial_sections={v[0]}", f"hull.vertical_sections={v[1]}"]
                    elif i != 1:
                        extra = [f"hydro.bim.nodes_per_wavelength={v}"]
                    conv_jobs[(mode, kind, v)] = radiation_job(rep, mode, 1.0, grid, extra, steps)
    A0, s0 = 0.01, 0.4  # the hump's height and width (m)
    hump_csv = os.path.join(rep.out, "sweeps", "s3-hump.csv")
    beach_csv = os.path.join(rep.out, "sweeps", "s3-beach.csv")
    other = []
    if c["s3_hump"]:
        other.append(("s3-hump", ["hump", "--amplitude", repr(A0), "--width", repr(s0), "--out",
                                  hump_csv], [hump_csv]))
    if c["s3_beach"]:
        other.append(("s3-beach", ["beach", "--radius", "1", "--ka", "1", "--periods", "8",
                                   "--fit-periods", "1", "--steps-per-period", "70", "--out",
                                   beach_csv, "--set", "hull.radial_sections=12", "--set",
                                   "hull.vertical_sections=6", "--set",
                                   "hydro.bim.nodes_per_wavelength=12", "--set",
                                   "hydro.bim.inner_radius=1.0"], [beach_csv]))
    walls = run_jobs(rep, list(hulme_jobs.values()) + list(conv_jobs.values()) + other)
    runs = {key: radiation_result(job, walls) for key, job in hulme_jobs.items()}
    compare, rows = [], []
    for (mode, ka), r in runs.items():
        path, tab = tables[mode]
        near = np.nonzero(np.abs(tab["ka"] - ka) < 1e-9)[0]
        hA = float(tab["added_mass"][near[0]]) if len(near) else None
        hB = float(tab["damping"][near[0]]) if len(near) else None
        rows.append(dict(mode=mode, ka=ka, added_mass=r["added_mass"], hulme_added_mass=hA,
                         damping=r["damping"], hulme_damping=hB, unknowns=r["unknowns"],
                         wall_s=r["wall_s"]))
        if hA is None:
            continue
        table = "Table 1" if mode == "heave" else "Table 2"
        fig = "Fig. 4.4" if mode == "heave" else "Fig. 4.5"
        what = "A33" if mode == "heave" else "A11"
        for q, v, ours, lab in ((what, hA, r["added_mass"], "added mass"),
                                (what.replace("A", "B"), hB, r["damping"], "damping")):
            compare.append(reference_row(
                f"{mode} {lab} {q} at ka = {ka:g}", v,
                f"Hulme (1982) {table} ({os.path.relpath(path, os.path.dirname(ASSETS))}); "
                f"the dissertation's {fig} compares with it, no number in its text",
                f"Hulme's {mode} {lab}, normalized by rho 2/3 pi a^3"
                + ("" if lab == "added mass" else " omega"), ours, "-"))

    conv = {}
    for (mode, kind, v), job in conv_jobs.items():
        r = radiation_result(job, walls)
        conv.setdefault(mode, dict(steps=[], body=[], surface=[]))[kind].append((v, r))
        rows.append(dict(mode=f"{mode}, convergence: {kind} "
                         f"{v if kind != 'body' else '%dx%d' % v}", ka=1.0,
                         added_mass=r["added_mass"], hulme_added_mass=None,
                         damping=r["damping"], hulme_damping=None, unknowns=r["unknowns"],
                         wall_s=r["wall_s"]))

    # Cauchy-Poisson: the free surface alone, a Gaussian hump (`buoyscope hump`, the grid of
    # tests/bim/test_free_surface.cpp), against the quadrature of the linear solution here.
    hump = None
    if c["s3_hump"]:
        wall = walls["s3-hump"]
        hd = np.genfromtxt(hump_csv, delimiter=",", names=True)
        probes = []
        for q in sorted(set(int(v) for v in hd["probe"])):
            sel = hd["probe"] == q
            r, t = float(hd["r"][sel][0]), hd["t"][sel]
            probes.append(dict(r=r, t=t, eta=hd["eta"][sel],
                               ref=cauchy_poisson(r, t, A0, s0, 9.81)))
        err = max(float(np.max(np.abs(p["eta"] - p["ref"]))) for p in probes) / A0
        hump = dict(probes=probes, error=err)
        compare.append(reference_row(
            "Gaussian hump: largest |BIM - Cauchy-Poisson| / initial height", 0.0,
            "Cauchy-Poisson integral (linear theory; no number in the dissertation)",
            "the linear spreading of an initial hump in deep water, by quadrature in this "
            "script", err, "-"))
        rows += [dict(mode=f"hump, probe at r = {p['r']:.3f} m", ka=None,
                      added_mass=None, hulme_added_mass=None, damping=None, hulme_damping=None,
                      unknowns=None, wall_s=wall) for p in probes]
    # The beach: the heaving hemisphere's ring wave (`buoyscope beach`, the grid of
    # tests/bim/test_beach.cpp) fitted here as C_out H0(1)(kr) + C_in H0(2)(kr).
    beach = None
    if c["s3_beach"]:
        wall = walls["s3-beach"]
        bd = np.genfromtxt(beach_csv, delimiter=",", names=True)
        k, w, amp = float(bd["k"][0]), float(bd["omega"][0]), float(bd["amplitude"][0])
        z = bd["re"] + 1j * bd["im"]
        j0, y0 = bessel_j0_y0(k * bd["r"])
        H = np.stack([j0 + 1j * y0, j0 - 1j * y0], axis=1)
        C = np.linalg.lstsq(H, z, rcond=None)[0]
        reflection = float(abs(C[1]) / abs(C[0]))
        g, rho = 9.81, 1000.0
        P = 2 * rho * g * abs(C[0]) ** 2 * (g / (2 * w)) / k
        B = float(2 * P / (w * w * amp * amp) / (rho * 2 / 3 * np.pi * w))
        _, tab = tables["heave"]
        hB = float(tab["damping"][np.nonzero(np.abs(tab["ka"] - 1.0) < 1e-9)[0][0]])
        beach = dict(r=bd["r"], z=z, H=H, C=C)
        compare.append(reference_row(
            "beach: reflected / outgoing wave amplitude |C_in / C_out|", 0.0,
            "an outgoing-only field (no number in the dissertation; its beach follows Lee, "
            "Sec. 4.5)", "a beach that absorbs the radiated wave reflects nothing", reflection,
            "-"))
        compare.append(reference_row(
            "beach: heave damping from the radiated wave's power, ka = 1", hB,
            "Hulme (1982) Table 1", "the outgoing wave carries the body's radiated power, "
            "B = 2 P / (omega^2 X^2), normalized by rho 2/3 pi a^3 omega", B, "-"))
        rows.append(dict(mode=f"beach, {len(bd)} rings", ka=1.0,
                         added_mass=None, hulme_added_mass=None, damping=B, hulme_damping=hB,
                         unknowns=int(bd["unknowns"][0]), wall_s=wall))

    figures = []
    fig, ax = plt.subplots(1, 2, figsize=(12, 4))
    for mode, mk, col in (("heave", "o", "tab:blue"), ("surge", "s", "tab:green")):
        path, tab = tables[mode]
        ax[0].plot(tab["ka"], tab["added_mass"], "-", color=col, lw=0.8,
                   label=f"Hulme (1982) {mode} (the reference of Figs. 4.4-4.5)")
        ax[1].plot(tab["ka"], tab["damping"], "-", color=col, lw=0.8,
                   label=f"Hulme (1982) {mode} (the reference of Figs. 4.4-4.5)")
        pts = [(ka, r) for (m, ka), r in runs.items() if m == mode]
        if pts:
            ax[0].plot([p[0] for p in pts], [p[1]["added_mass"] for p in pts], mk, color=col,
                       label=f"buoyscope {mode} ({grid} grid)")
            ax[1].plot([p[0] for p in pts], [p[1]["damping"] for p in pts], mk, color=col,
                       label=f"buoyscope {mode} ({grid} grid)")
    ax[0].set_ylabel("added mass / (rho 2/3 pi a^3) (-)")
    ax[1].set_ylabel("damping / (rho 2/3 pi a^3 omega) (-)")
    ax[0].set_title("Figs. 4.4-4.5: added mass of the hemisphere")
    ax[1].set_title("Figs. 4.4-4.5: damping of the hemisphere")
    for a in ax:
        a.set_xlim(0, 2.6)
        a.set_xlabel("ka = omega^2 a / g (-)")
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    figures.append(dict(src=rep.savefig(fig, "s3_hulme"), caption="Forced heave and surge of "
                        "the floating hemisphere in calm water (`buoyscope radiation`, the "
                        f"{grid} grid), the Fourier fit after the transient, against Hulme's "
                        "(1982) tables; the dissertation finds its heave damping over- and its "
                        "surge damping under-predicted at the higher frequencies (Sec. 4.6)."))
    if conv:
        modes = list(conv)
        fig, ax = plt.subplots(len(modes), 3, figsize=(14, 3.6 * len(modes)), squeeze=False)
        for i, mode in enumerate(modes):
            _, tab = tables[mode]
            at1 = np.nonzero(np.abs(tab["ka"] - 1.0) < 1e-9)[0][0]
            for j, (kind, xlabel) in enumerate((("steps", "time steps per period"),
                                                ("body", "body panels (radial x vertical)"),
                                                ("surface", "free-surface nodes per wavelength"))):
                pts = conv[mode][kind]
                x = [v[0] * v[1] if kind == "body" else v for v, _ in pts]
                a = ax[i, j]
                hA, hB = float(tab["added_mass"][at1]), float(tab["damping"][at1])
                a.plot(x, [100 * (r["added_mass"] / hA - 1) for _, r in pts], "o-",
                       label="added mass, buoyscope")
                a.plot(x, [100 * (r["damping"] / hB - 1) for _, r in pts], "s-",
                       label="damping, buoyscope")
                a.axhline(0, color="tab:red", ls="--", lw=0.8,
                          label=f"Hulme (1982): A {hA:g}, B {hB:g}")
                if kind == "body":
                    a.set_xticks(x)
                    a.set_xticklabels([f"{v[0]}x{v[1]}" for v, _ in pts])
                a.set_xlabel(xlabel)
                a.set_ylabel("difference from Hulme (%)")
                a.set_title(f"App. C.1: {mode}, ka = 1, {kind}")
                a.grid(alpha=0.3)
                a.legend(fontsize=6)
        figures.append(dict(src=rep.savefig(fig, "s3_convergence"), caption="Convergence at "
                            "ka = 1 (like the dissertation's App. C.1, Figs. C.1-C.4): each "
                            "setting varied about the grid's own with the others held, as the "
                            "difference from Hulme's value."))

    if hump or beach:
        panels = [p for p in ("hump", "beach") if (hump if p == "hump" else beach)]
        fig, axs = plt.subplots(1, len(panels), figsize=(6 * len(panels), 4), squeeze=False)
        ax = dict(zip(panels, axs[0]))
        if hump:
            for p in hump["probes"]:
                ln, = ax["hump"].plot(p["t"], p["eta"] * 1000, lw=1.5,
                                 label=f"BIM, r = {p['r']:.2f} m")
                ax["hump"].plot(p["t"], p["ref"] * 1000, "k--", lw=0.8, zorder=3)
            ax["hump"].plot([], [], "k--", lw=0.8, label="Cauchy-Poisson (linear theory)")
            ax["hump"].set_xlabel("time (s)")
            ax["hump"].set_ylabel("free-surface elevation (mm)")
            ax["hump"].set_title(f"Gaussian hump: largest error {100 * hump['error']:.2f} % of A")
        if beach:
            order = np.argsort(beach["r"])
            r, z = beach["r"][order], beach["z"][order]
            ax["beach"].plot(r, z.real * 1000, "o", label="BIM ring mean, Re")
            ax["beach"].plot(r, z.imag * 1000, "s", label="BIM ring mean, Im")
            out_only = (beach["H"][order, 0] * beach["C"][0]) * 1000
            ax["beach"].plot(r, out_only.real, "k-", lw=0.8,
                             label="outgoing part C_out H0(1)(kr), Re")
            ax["beach"].plot(r, out_only.imag, "k--", lw=0.8, label="outgoing part, Im")
            ax["beach"].set_xlabel("distance from the axis r (m; a = 1 m)")
            ax["beach"].set_ylabel("complex wave amplitude (mm)")
            ax["beach"].set_title("numerical beach: heave at ka = 1, the inner region")
        for a in ax.values():
            a.grid(alpha=0.3)
            a.legend(fontsize=7)
        figures.append(dict(src=rep.savefig(fig, "s3_free_surface"), caption="Left: a 1 cm "
                            "Gaussian hump (s = 0.4 m) spreading on the free-surface grid alone "
                            "(`buoyscope hump`), solid, against the linear Cauchy-Poisson "
                            "solution, dashed. Right: the ring-mean wave of the heaving "
                            "hemisphere over its last period (`buoyscope beach`) and the "
                            "outgoing Hankel wave fitted to it; a reflection from the beach "
                            "would show as the difference."))

    # The frame: the Case III hull released from a 3 cm heave offset in calm water, coupled to
    # the weak-scatterer model on the coarse grid, when the radiated ring wave has left it.
    sc = bs.Scenario(os.path.join(SCENARIOS, "case3-no-pendulum.toml"))
    sc["waves.amplitude"] = 0.0
    sc["hydro.model"] = "weak-scatterer"
    frame_grid = "coarse" if grid == "default" else grid
    for s in S3_GRIDS[frame_grid]:
        sc.override(s)
    sc["initial.position"] = [0.0, 0.0, -0.03]
    t_frame = 0.6
    rel = render_once(rep, "s3_heave_release", sc, t_frame, "side")
    return dict(model=f"weak-scatterer BIM, forced motion of the unit hemisphere ({grid} grid; "
                      "`buoyscope radiation`)",
                compare=compare,
                columns=[("mode", "run", ""), ("ka", "ka", "-"),
                         ("added_mass", "added mass", "-"),
                         ("hulme_added_mass", "Hulme", "-"), ("damping", "damping", "-"),
                         ("hulme_damping", "Hulme", "-"), ("unknowns", "unknowns", ""),
                         ("wall_s", "wall", "s")],
                rows=rows, figures=figures,
                frames=[dict(src=rel, t=t_frame, caption="The Case III hull released from 3 cm "
                             "below its equilibrium in calm water (weak-scatterer model, "
                             f"{frame_grid} grid) at t = {t_frame:g} s, with the free-surface "
                             "source mesh (the points above the surface are its desingularized "
                             "sources).")])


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


def case3_columns(t):
    """The quantities sections 5 and 6 take from finished Case III cases t (in t's order): wave
    frequency, drift, Stokes drift, encounter frequency, pitch amplitude, drift / Stokes."""
    u, us = t["drift_speed_m_s"], t["stokes_drift_m_s"]
    return (t["waves.frequency_hz"], u, us, t["encounter_frequency_hz"],
            t["pitch_amplitude_rad"], u / us)


def value_at(f, freq, values, tol=1e-6):
    """values at the wave frequency freq of f (within tol), or None when no case has it."""
    near = np.nonzero(np.abs(f - freq) < tol)[0]
    return float(values[near[0]]) if len(near) else None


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
    f, u, us, fe, pitch, ratio = case3_columns(t)
    rao = t["pitch_rao_rad_per_rad"]
    k = int(np.argmax(ratio))

    def at(freq, values):
        return value_at(f, freq, values)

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


def s6_groups(rep, regular):
    """The tank's wave groups (Sec. 5.7: leading and trailing waves 10-20 % higher than the steady
    part) against the regular waves with a ramp: does the transient start a drift that the steady
    waves keep? One row per frequency of both sweeps."""
    c = rep.cfg
    _, g = rep.sweep("s6-case3-group", "case3-no-pendulum.toml",
                     dict({"waves.amplitude": 0.032, "solver.duration": c["s6_duration"],
                           "hydro.model": c["model"], "waves.type": "group"}, **c.get("s6_set", {})),
                     [("waves.frequency_hz", c["s6_group_freqs"])],
                     "Case III in wave groups (Sec. 5.7)")
    rows = []
    for f in sorted(g["waves.frequency_hz"]):
        i = np.nonzero(np.abs(regular["waves.frequency_hz"] - f) < 1e-6)[0]
        j = np.nonzero(np.abs(g["waves.frequency_hz"] - f) < 1e-6)[0]
        if len(i) == 0 or len(j) == 0:
            continue
        r, q = regular[i[0]], g[j[0]]
        rows.append(dict(wave_frequency_hz=float(f),
                         regular_over_stokes=float(r["drift_speed_m_s"] / r["stokes_drift_m_s"]),
                         group_over_stokes=float(q["drift_speed_m_s"] / q["stokes_drift_m_s"]),
                         regular_fe_hz=float(r["encounter_frequency_hz"]),
                         group_fe_hz=float(q["encounter_frequency_hz"])))
    return dict(title="Wave groups (leading waves 15 % high for 2 periods) against regular "
                "waves with a ramp", rows=rows,
                columns=[("wave_frequency_hz", "wave frequency", "Hz"),
                         ("regular_over_stokes", "drift / Stokes, regular", "-"),
                         ("group_over_stokes", "drift / Stokes, group", "-"),
                         ("regular_fe_hz", "encounter, regular", "Hz"),
                         ("group_fe_hz", "encounter, group", "Hz")])


def s6_amplitude(rep):
    """The drift question's amplitude study: Case III soft-moored (20 N/m, 20 N s/m, so the mean
    force is measured rather than a drift) at several wave amplitudes; the mean wave force along
    the waves over A^2 and its largest parts. Linear theory makes force / A^2 independent of A."""
    c = rep.cfg
    _, t = rep.sweep("s6-case3-amplitude", "case3-no-pendulum.toml",
                     dict({"solver.duration": c["s6_amp_duration"], "hydro.model": c["model"],
                           "external.mooring_stiffness": 20.0,
                           "external.mooring_damping": 20.0}, **c.get("s6_set", {})),
                     [("waves.frequency_hz", c["s6_amp_freqs"]), ("waves.amplitude", c["s6_amps"])],
                     "Case III mean wave force against wave amplitude (the drift question)")
    names = [n for n in t.dtype.names if n.startswith("load_means.parts.")
             and n.endswith(".along_waves_n") and ".external." not in n and ".gravity." not in n]
    rows = []
    for r in sorted(t, key=lambda r: (r["waves.frequency_hz"], r["waves.amplitude"])):
        A2 = float(r["waves.amplitude"]) ** 2
        parts = {n.split(".")[2]: float(r[n]) for n in names if np.isfinite(r[n])}
        total = sum(parts.values())
        big = sorted(parts.items(), key=lambda kv: -abs(kv[1]))[:3]
        rows.append(dict(wave_frequency_hz=float(r["waves.frequency_hz"]),
                         amplitude_m=float(r["waves.amplitude"]),
                         pitch_amplitude_rad=float(r["pitch_amplitude_rad"]),
                         mean_wave_force_n=total, force_over_a2=total / A2,
                         largest_parts=", ".join(f"{k} {v / A2:.0f}" for k, v in big)))
    return dict(title="Mean wave force along the waves against amplitude, soft-moored "
                "(N / m^2 = force / A^2; largest parts / A^2)", rows=rows,
                columns=[("wave_frequency_hz", "wave frequency", "Hz"),
                         ("amplitude_m", "wave amplitude", "m"),
                         ("pitch_amplitude_rad", "pitch amplitude", "rad"),
                         ("mean_wave_force_n", "mean wave force", "N"),
                         ("force_over_a2", "force / A^2", "N/m^2"),
                         ("largest_parts", "largest parts / A^2", "")])


S6_NOTE = ("The drift question (docs/validation.md \"The drift question with the new rungs\" and "
           "\"The amplitude study\"): linear theory gives this hull a mean wave force of only "
           "0.02-0.35 N at 0.70-0.90 Hz in 3.2 cm waves; a rung whose second-order force is complete "
           "(the weak-scatterer) drifts a few times the Stokes drift, a linear rung (cummins, the "
           "shipped default) within about 1 x, and a rung with only the body-exact Froude-Krylov "
           "pressure (froude-krylov) 10-16 x, which is its artefact, not evidence. The wave-group and "
           "amplitude tables below are this report's own runs with its model. The tank's fast "
           "drift and its lock-in near 0.76 Hz are reached by no rung; nothing was tuned to "
           "reach them.")


def section6(rep):
    c = rep.cfg
    sw, t = case3_sweep(rep)
    order = np.argsort(t["waves.frequency_hz"])
    t = t[order]
    f, u, us, fe, pitch, ratio = case3_columns(t)
    k = int(np.argmax(ratio))
    at065 = value_at(f, 0.65, ratio, tol=0.005)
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
                             "waves.")],
                tables=[s6_groups(rep, t), s6_amplitude(rep)],
                notes=[S6_NOTE])


S7_REVOLUTION = 0.5  # revolutions in one wave period that count as rotating (not swinging)
S7_SETTLED = 0.75  # share of the last third's periods that rotate, all one way, for "settled"


def s7_behaviour(ts, period):
    """What the pendulum does in a run (Figs. 5.15-5.18): the net revolutions of eta7 in each
    whole wave period; a period with at least S7_REVOLUTION of them rotates (sign = direction);
    the run settles when at least S7_SETTLED of its last third's periods rotate, all the same
    way. Returns (label, reversals between rotating periods, settled direction or 0, the share
    of periods that rotate)."""
    t, eta = ts["t"], ts["eta7"]
    edges = np.arange(t[0], t[-1] + 1e-9, period)
    turns = np.diff(np.interp(edges, t, eta)) / (2 * np.pi)
    signs = [int(np.sign(n)) for n in turns if abs(n) >= S7_REVOLUTION]
    reversals = int(sum(a != b for a, b in zip(signs, signs[1:])))
    last = [int(np.sign(n)) for n in turns[len(turns) * 2 // 3:] if abs(n) >= S7_REVOLUTION]
    n_last = len(turns) - len(turns) * 2 // 3
    settled = 0
    if n_last and len(last) >= S7_SETTLED * n_last and len(set(last)) == 1:
        settled = last[0]
    way = {1: "+", -1: "-"}.get(settled, "")
    times = "once" if reversals == 1 else f"{reversals} times"
    if not signs:
        label = "swings, no full rotation"
    elif settled and reversals == 0:
        label = f"rotates one way ({way})"
    elif settled:
        label = f"reverses {times}, then rotates one way ({way})"
    else:
        label = f"reverses {times}" if reversals else "rotates at times, one way"
    return label, reversals, settled, len(signs) / max(len(turns), 1)


def s7_timeseries(rep, sw, t, freq):
    """Figs. 5.15-5.18: pendulum rate and clutch torque of up to four runs at freq (one of each
    behaviour first), every run at freq classified; returns (figure, rows, one-way fraction)."""
    at = [i for i in np.argsort(t["pendulum.initial_angle"])
          if abs(t["waves.frequency_hz"][i] - freq) < 1e-6]
    runs, rows = [], []
    for i in at:
        case = str(t["case"][i])
        ts = np.genfromtxt(os.path.join(sw.case_dir(case), "timeseries.csv"), delimiter=",",
                           names=True)
        label, rev, settled, frac = s7_behaviour(ts, 1.0 / freq)
        runs.append((i, case, ts, label, settled))
        rows.append(dict(case=case, initial_angle_rad=float(t["pendulum.initial_angle"][i]),
                         behaviour=label, reversals=rev, settled_direction=settled,
                         rotating_fraction=frac, mean_power_w=float(t["mean_power_w"][i])))
    first, kinds = [], set()
    for n, r in enumerate(runs):  # one of each behaviour (and direction) first, then by angle
        kind = (r[3].split(" ")[0], r[4])
        if kind not in kinds:
            kinds.add(kind)
            first.append(n)
    order = first + [n for n in range(len(runs)) if n not in first]
    shown = [runs[n] for n in sorted(order[:4])]  # runs are in angle order
    fig, ax = plt.subplots(2, len(shown), figsize=(max(3.6 * len(shown) + 1, 7), 5.4),
                           sharex=True, squeeze=False)
    for k, (i, case, ts, label, _) in enumerate(shown):
        ax[0, k].plot(ts["t"], ts["eta7_dot"], lw=0.7, label="pendulum rate")
        ax[0, k].set_title(f"initial angle {float(t['pendulum.initial_angle'][i]):.1f} rad\n"
                           f"{label}", fontsize=9)
        ax[1, k].plot(ts["t"], ts["pto_torque"], lw=0.7, color="tab:red", label="clutch torque")
        ax[1, k].set_xlabel("time (s)")
        for a in ax[:, k]:
            a.grid(alpha=0.3)
            a.legend(fontsize=7, loc="upper right")
    ax[0, 0].set_ylabel("relative rate d(eta7)/dt (rad/s)")
    ax[1, 0].set_ylabel("clutch torque (N m)")
    fig.suptitle(f"Figs. 5.15-5.18: Case I at {freq:.3g} Hz\n(dissertation: of four runs two "
                 "settle to rotation, opposite ways; two reverse repeatedly)", fontsize=10)
    one_way = sum(1 for r in rows if r["settled_direction"] != 0) / len(rows) if rows else None
    return rep.savefig(fig, "s7_timeseries"), rows, one_way


def s7_case2(rep, case3):
    """Case II (0.25 kg, 0.06 N m) in the waves of the Case III sweep (its frequencies in its
    order, so that a --part share holds the same frequencies of both) beside Case III (that
    sweep's table case3): pitch, heave and drift of both; returns (figure, rows, the mean
    pitch amplitude ratio)."""
    c = rep.cfg
    sw, t = rep.sweep("s7-case2-frequency", "case2-pendulum-0.25kg.toml",
                      dict({"waves.amplitude": 0.032, "solver.duration": c["s6_duration"],
                            "hydro.model": c["model"], "pendulum.initial_rate": 0.0},
                           **c.get("s6_set", {})),
                      [("waves.frequency_hz", c["s6_freqs"])],
                      "Case II beside Case III (Sec. 5.9, App. C)")
    rows = []
    for i in np.argsort(t["waves.frequency_hz"]):
        fr = float(t["waves.frequency_hz"][i])
        j = np.nonzero(np.abs(case3["waves.frequency_hz"] - fr) < 1e-6)[0]
        if not len(j):
            continue
        j = j[0]
        rows.append(dict(wave_frequency_hz=fr,
                         pitch_case2_rad=float(t["pitch_amplitude_rad"][i]),
                         pitch_case3_rad=float(case3["pitch_amplitude_rad"][j]),
                         heave_case2_m=float(t["heave_amplitude_m"][i]),
                         heave_case3_m=float(case3["heave_amplitude_m"][j]),
                         drift_case2_m_s=float(t["drift_speed_m_s"][i]),
                         drift_case3_m_s=float(case3["drift_speed_m_s"][j]),
                         power_case2_w=float(t["mean_power_w"][i])))
    fig, ax = plt.subplots(1, 3, figsize=(13, 3.6))
    f = [r["wave_frequency_hz"] for r in rows]
    for a, key, lab in ((ax[0], "pitch", "pitch amplitude (rad)"),
                        (ax[1], "heave", "heave amplitude (m)"),
                        (ax[2], "drift", "drift speed (m/s)")):
        unit = {"pitch": "rad", "heave": "m", "drift": "m_s"}[key]
        a.plot(f, [r[f"{key}_case3_{unit}"] for r in rows], "s-", label="Case III, no pendulum")
        a.plot(f, [r[f"{key}_case2_{unit}"] for r in rows], "o--", label="Case II, 0.25 kg")
        a.set_xlabel("wave frequency (Hz)")
        a.set_ylabel(lab)
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    ax[0].set_title("Sec. 5.9: Case II parallels Case III")
    ratio = [r["pitch_case2_rad"] / r["pitch_case3_rad"] for r in rows if r["pitch_case3_rad"]]
    return rep.savefig(fig, "s7_case2"), rows, float(np.mean(ratio)) if ratio else None


def s7_question(rep, freq):
    """The section 7 question (the tank's ~0.30 capture-width ratio and 2 of 4 runs settling to
    one-way rotation at 0.9 Hz): the Fig. 5.24 grid per model and run length of the tier, its
    highest capture-width ratio, where, and how many of the runs at freq settle one way."""
    c = rep.cfg
    rows = []
    for model, duration in c["s7_question"]:
        main = model == c["model"] and duration == c["s7_duration"]
        name = "s7-case1-power" if main else f"s7-question-{model}-{duration:g}s"
        sw, t = rep.sweep(name, "case1-pendulum-1kg.toml",
                          {"solver.duration": duration, "pendulum.initial_rate": 0.0,
                           "hydro.model": model},
                          [("waves.frequency_hz", c["s7_freqs"]),
                           ("pendulum.initial_angle", c["s7_angles"])],
                          "Case I power vs frequency and initial angle (Fig. 5.24)")
        k = int(np.argmax(t["capture_width_ratio"]))
        at = [i for i in range(len(t)) if abs(t["waves.frequency_hz"][i] - freq) < 1e-6]
        settled = 0
        for i in at:
            ts = np.genfromtxt(os.path.join(sw.case_dir(str(t["case"][i])), "timeseries.csv"),
                               delimiter=",", names=True)
            settled += s7_behaviour(ts, 1.0 / freq)[2] != 0
        rows.append(dict(model=model, duration_s=float(duration),
                         max_capture_width_ratio=float(t["capture_width_ratio"][k]),
                         at_hz=float(t["waves.frequency_hz"][k]),
                         one_way=f"{settled} of {len(at)}"))
    return dict(title=f"The section 7 question: model, run length, highest capture-width ratio, "
                f"runs at {freq:.3g} Hz settling to one-way rotation (the tank: ~0.30; 2 of 4)",
                rows=rows,
                columns=[("model", "model", ""), ("duration_s", "run length", "s"),
                         ("max_capture_width_ratio", "highest capture-width ratio", "-"),
                         ("at_hz", "at", "Hz"), ("one_way", "one-way", "")])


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
    fs = sorted(set(float(x) for x in f))
    f09 = min(fs, key=lambda x: abs(x - 0.9))
    ts_plot, behaviour, one_way = s7_timeseries(rep, sw, t, f09)
    case2_plot, case2_rows, pitch_ratio = s7_case2(rep, case3_sweep(rep)[1])
    k = int(np.argmax(power))
    case = str(t["case"][k])
    frame, tf = rep.frame(sw, case, "s7_peak_power")
    video = rep.video(sw, case, "s7_peak_power", column="pto_power")
    return dict(model=c["model"],
                compare=[row("R^2 of mean power on the pitch amplitude", "power_r2", r2,
                             "-"),
                         row("highest capture-width ratio (mean power / wave power through "
                             "the hull diameter)", "capture_width",
                             float(np.max(t["capture_width_ratio"])), "-"),
                         row(f"fraction of the {f09:.3g} Hz runs that settle to rotation in "
                             "one direction", "one_way_090", one_way, "-"),
                         row("Case II / Case III pitch amplitude, mean over the frequencies",
                             "case2_parallel", pitch_ratio, "-")],
                columns=[("wave_frequency_hz", "wave frequency", "Hz"), ("runs", "runs", ""),
                         ("min_power_w", "lowest mean power", "W"),
                         ("mean_power_w", "mean over the angles", "W"),
                         ("max_power_w", "highest mean power", "W")],
                rows=rows,
                figures=[dict(src=plot, caption="Left: one point per run; the dissertation "
                              "finds power consistently low at low frequency and extremely "
                              "variable with the initial angle at the same frequency elsewhere "
                              "(Sec. 5.9). Right: power against the pitch amplitude with "
                              "its least-squares line."),
                         dict(src=ts_plot, caption=f"Pendulum rate and clutch torque of up to "
                              f"four {f09:.3g} Hz runs (one of each behaviour first; every "
                              f"{f09:.3g} Hz run is classified in the table below): a run "
                              "rotates in a wave period when eta7 turns at least half a "
                              "revolution in it, settles when three quarters of the periods of "
                              "its last third rotate, all the same way. The clutch torque is "
                              "+-0.17 N m while it slips and smaller while it sticks."),
                         dict(src=case2_plot, caption="Case II (0.25 kg pendulum, 0.06 N m "
                              "clutch) and Case III (no pendulum) in the same waves: the "
                              "dissertation finds the Case II hull motions close to Case III's "
                              "(App. C).")],
                tables=[dict(title=f"Case I runs at {f09:.3g} Hz: what the pendulum does",
                             rows=behaviour,
                             columns=[("initial_angle_rad", "initial angle", "rad"),
                                      ("behaviour", "behaviour", ""),
                                      ("reversals", "direction reversals", ""),
                                      ("rotating_fraction", "wave periods rotating", "-"),
                                      ("mean_power_w", "mean power", "W"), ("case", "case", "")]),
                        dict(title="Case II beside Case III", rows=case2_rows,
                             columns=[("wave_frequency_hz", "wave frequency", "Hz"),
                                      ("pitch_case2_rad", "pitch, Case II", "rad"),
                                      ("pitch_case3_rad", "pitch, Case III", "rad"),
                                      ("heave_case2_m", "heave, Case II", "m"),
                                      ("heave_case3_m", "heave, Case III", "m"),
                                      ("drift_case2_m_s", "drift, Case II", "m/s"),
                                      ("drift_case3_m_s", "drift, Case III", "m/s"),
                                      ("power_case2_w", "mean power, Case II", "W")]),
                        s7_question(rep, f09)],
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


BUILDERS = {"s1": section1, "s2": section2, "s3": section3, "s4": section4, "s5": section5,
            "s6": section6, "s7": section7, "s8": section8}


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
           f'<span data-json="{p}.seconds">{fmt(s["seconds"])}</span> s.</p>']
    for name, u in s.get("sweeps", {}).items():
        if u["done"] < u["cases"]:
            out.append(f'<p class="notyet">Built from <span data-json="{p}.sweeps.{name}.done">'
                       f'{u["done"]}</span> of <span data-json="{p}.sweeps.{name}.cases">'
                       f'{u["cases"]}</span> cases of sweep {html.escape(name)} (a --part run: '
                       "the other parts are not done yet).</p>")
    out += [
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
    for note in s.get("notes", []):
        out.append(f"<p>{html.escape(note)}</p>")
    for n, tab in enumerate(s.get("tables", [])):
        out.append(f"<h3>{html.escape(tab['title'])}</h3><table><tr>"
                   + "".join(f"<th>{html.escape(lab)}{' (' + u + ')' if u else ''}</th>"
                             for _, lab, u in tab["columns"]) + "</tr>")
        for i in range(len(tab["rows"])):
            out.append("<tr>" + "".join(cell(report, f"{p}.tables.{n}.rows.{i}.{k}")
                                        for k, _, _ in tab["columns"]) + "</tr>")
        out.append("</table>")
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
         "figcaption{font-size:90%;color:#444}.notyet{color:#888}"
         ".banner{border:2px solid #c60;background:#fff4e5;padding:0.6em 1em}")


# What each tier's numbers can be trusted for (the banner under the title).
TIER_NOTES = {
    "smoke": "A smoke-tier report: one short case per section, to check that every part of the "
             "pipeline runs. Its runs are far too short and too coarse for their numbers to mean "
             "anything (drift speeds, powers and capture widths are start-up transients); do not "
             "compare them with the dissertation. Build the quick or full tier for that.",
    "quick": "A quick-tier report: minutes on two cores, the fast models and coarse grids. Its "
             "numbers show the trends; the full tier is the one to compare with the "
             "dissertation's figures.",
}


def tier_banner(tier):
    note = TIER_NOTES.get(tier)
    return [f'<p class="banner tier-{html.escape(tier)}"><b>Note.</b> {html.escape(note)}</p>'] \
        if note else []


def write_html(out, report):
    toc, body = [], []
    for sid, title, ref in SECTIONS:
        if sid in report["sections"]:
            toc.append(f'<li><a href="#{sid}">{html.escape(title)}</a> ({html.escape(ref)})</li>')
            body.append(section_html(report, sid, title, ref))
        elif sid in report.get("left_out", []):
            toc.append(f'<li class="notyet">{html.escape(title)} ({html.escape(ref)}): '
                       "not in this run</li>")
        else:
            toc.append(f'<li class="notyet">{html.escape(title)} ({html.escape(ref)}): '
                       "not yet</li>")
    page = ["<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
            "<title>The dissertation, regenerated</title>", f"<style>{STYLE}</style></head><body>",
            "<h1>The dissertation, regenerated</h1>",
            f"<p>J. G. Bretl (2009), rerun with "
            f"{html.escape(report.get('program', 'buoyscope ' + report['version']))}, tier "
            f'<b>{html.escape(report["tier"])}</b>, {html.escape(report["date"])}; every number '
            'below is in <a href="report.json">report.json</a>, the sweep files and their runs '
            'are in <a href="sweeps/">sweeps/</a>.</p>',
            ] + tier_banner(report["tier"]) + [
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
    ap.add_argument("--sections", default="all",
                    help="comma-separated section ids to build (s1 ... s8; default all); the "
                         "others are listed as not in this run")
    ap.add_argument("--part", default=None, metavar="K/M",
                    help="run share K of M (0 <= K < M) of every sweep's cases, those with index "
                         "%% M == K, and build the sections from every case done so far (this "
                         "part's and earlier parts'): a long tier over several sittings")
    a = ap.parse_args(sys.argv[1:])
    if not bs.embedded:
        sys.exit("report_dissertation.py runs under `buoyscope script` (it starts `buoyscope "
                 "sweep` and `buoyscope decay`)")
    if a.jobs < 1:
        raise bs.InputError(f"-j {a.jobs}: allowed: 1 or more")
    ids = [sid for sid, _, _ in SECTIONS]
    chosen = ids if a.sections == "all" else [x.strip() for x in a.sections.split(",")]
    bad = [x for x in chosen if x not in ids]
    if bad or not chosen:
        raise bs.InputError(f"--sections {a.sections}: {', '.join(bad) or 'empty'} not a section; "
                            f"allowed: all or a comma-separated list of {', '.join(ids)}")
    if not bs.can_render:
        raise bs.InputError("this buoyscope build does not render (no OSMesa): the report needs "
                            "its frames")
    part = None
    if a.part is not None:
        m = re.fullmatch(r"\s*(\d+)\s*/\s*(\d+)\s*", a.part)
        if not m or int(m.group(2)) < 1 or int(m.group(1)) >= int(m.group(2)):
            raise bs.InputError(f"--part {a.part}: allowed: K/M with whole numbers 0 <= K < M "
                                "(e.g. 0/3, 1/3, 2/3)")
        part = (int(m.group(1)), int(m.group(2)))
    rep = Report(os.path.abspath(a.out), a.tier, a.jobs, part)
    report = dict(tier=a.tier, part=a.part, version=bs.__version__,
                  program=getattr(bs, "__provenance__", "buoyscope " + bs.__version__),
                  date=time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), tier_settings=rep.cfg,
                  stated=STATED, sections={},
                  not_yet=[sid for sid, _, _ in SECTIONS if sid not in BUILDERS],
                  left_out=[sid for sid in ids if sid in BUILDERS and sid not in chosen])
    for sid, title, ref in SECTIONS:
        if sid not in BUILDERS or sid not in chosen:
            continue
        t0 = time.time()
        rep.used = {}
        s = BUILDERS[sid](rep)
        s.update(title=title, ref=ref, seconds=round(time.time() - t0, 1), sweeps=rep.used)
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
