"""The report's runs and what every section shares: Report (the report's folder and tier; its
sweeps through the sweep engine, the frames and videos of their cases, the plots), the cached
`buoyscope` commands (run_cached, -j at a time by run_jobs), render_once for a scenario's frame,
and the comparison rows against the dissertation's stated numbers (row) or an independent
reference (reference_row). Every run is stamped so that a rerun reuses what is unchanged."""
import json
import os
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import buoyscope as bs  # noqa: E402

from report.stated import STATED  # noqa: E402
from report.tiers import TIERS  # noqa: E402

# assets/ (or share/buoyscope/ when installed): this file is scripts/report/runs.py in it.
ASSETS = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENARIOS = os.path.join(ASSETS, "scenarios")
FRAME_SIZE = (640, 360)
FRAME_CAMERA = "follow"  # the drifting hull stays in view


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


def run_jobs(rep, jobs):
    """Runs the (name, args, outputs) jobs with run_cached, -j of them at a time; returns their
    wall seconds by name."""
    unique = {name: (args, outputs) for name, args, outputs in jobs}
    with ThreadPoolExecutor(max_workers=rep.jobs) as pool:
        futures = {name: pool.submit(run_cached, rep, name, args, outputs)
                   for name, (args, outputs) in unique.items()}
        return {name: f.result() for name, f in futures.items()}
