"""Soak test (scripts/soak, docs/validation.md "Reliability"): long runs of the programs a user
leaves running, with their resident memory, open file descriptors and threads sampled every few
seconds from /proc.
  1. the explorer under Xvfb for most of the time, driven in a loop: its script
     (explorer_soak.py) changes the clutch torque, wave frequency and pendulum angle and resets;
     this driver pauses and resumes (space), resets (r), saves PNGs and starts/stops MP4s with the
     panel's buttons (positions from --print-layout), keeping only the newest captures on disk;
  2. a 2000-frame render (MP4 and a PNG every 100 frames);
  3. a sweep of 200 short cases (2 s of simulated time each, two workers), when this build has
     `buoyscope sweep` (skipped otherwise); the coordinator process is sampled.
Pass: after the warm-up (the first full cycle of actions, a capture included, and at least 20 %
of the phase) the resident memory grows by less than 5 %, compared in the same state: the median
of the last 10 % of the idle samples (no MP4 being encoded) against the median of the first 10 %
of the idle samples after the warm-up, and the same for the recording samples when there are
enough; the descriptors and threads never exceed what the warm-up saw in the same state. Writes OUT/soak.csv (every sample), OUT/soak.json (figures
and verdicts) and OUT/soak-memory.png (matplotlib).
Usage: soak.py BUOYSCOPE_EXE SOURCE_DIR OUT_DIR MINUTES
       soak.py --verdict OUT_DIR   (judge the samples of a finished soak again: soak.json, plot)"""
import json
import os
import shutil
import statistics
import subprocess
import sys
import time

REVERDICT = len(sys.argv) == 3 and sys.argv[1] == "--verdict"
if REVERDICT:  # soak.py --verdict OUT_DIR: judge a finished soak's samples again
    exe, root, out, minutes = None, None, sys.argv[2], None
elif len(sys.argv) == 5:
    exe, root, out, minutes = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
else:
    sys.exit(__doc__)
here = os.path.dirname(os.path.abspath(__file__))
scenario = os.path.join(root or "", "assets/scenarios/default.toml")
PERIOD = 2.0  # seconds between samples
W, H = 1280, 720
if not REVERDICT:
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
samples = []  # (phase, t, rss_kb, threads, fds, state)
notes = []


def proc_stats(pid):
    rss = threads = None
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                rss = int(line.split()[1])
            elif line.startswith("Threads:"):
                threads = int(line.split()[1])
    return rss, threads, len(os.listdir(f"/proc/{pid}/fd"))


class Sampler:
    def __init__(self, phase, pid):
        self.phase, self.pid, self.t0, self.next = phase, pid, time.time(), 0.0

    def poll(self, state="idle"):
        """Take a sample when one is due; False once the process is gone."""
        t = time.time() - self.t0
        if t < self.next:
            return True
        self.next = t + PERIOD
        try:
            rss, threads, fds = proc_stats(self.pid)
        except (FileNotFoundError, ProcessLookupError):
            return False
        if rss is None:
            return False
        samples.append((self.phase, t, rss, threads, fds, state))
        return True


def explorer_phase(seconds):
    for tool in ("Xvfb", "xdotool"):
        if not shutil.which(tool):
            sys.exit(f"{tool} missing (apt-get install xvfb xdotool)")
    r_fd, w_fd = os.pipe()
    xvfb = subprocess.Popen(["Xvfb", "-displayfd", str(w_fd), "-screen", "0", f"{W}x{H}x24",
                             "-nolisten", "tcp"], pass_fds=(w_fd,), stderr=subprocess.DEVNULL)
    os.close(w_fd)
    env = dict(os.environ, DISPLAY=":" + os.read(r_fd, 16).decode().strip())
    caps = os.path.join(out, "explore")
    os.makedirs(caps)
    log = open(os.path.join(out, "explorer.out"), "w")
    app = subprocess.Popen([exe, "explore", scenario, "--print-layout", "--out", caps,
                            "--script", os.path.join(here, "explorer_soak.py"), "--arg", out],
                           env=env, stdout=log, stderr=subprocess.STDOUT, text=True)
    text = lambda: open(os.path.join(out, "explorer.out")).read()

    def xdo(*args):
        subprocess.run(["xdotool", *map(str, args)], env=env, check=True)

    def frames_drawn():
        with open(os.path.join(out, "explorer.out")) as f:
            return sum(1 for l in f if l.startswith("frame "))

    def wait_frame(timeout=30):
        """Until the explorer has drawn another frame (ImGui sees one input event per frame)."""
        start, t0 = frames_drawn(), time.time()
        while frames_drawn() <= start and time.time() - t0 < timeout and app.poll() is None:
            time.sleep(0.05)

    def click(name):
        x0, y0, x1, y1 = layout[name]
        xdo("mousemove", int((x0 + x1) / 2), int((y0 + y1) / 2))
        wait_frame()
        xdo("mousedown", 1)
        wait_frame()
        xdo("mouseup", 1)
        wait_frame()
        xdo("mousemove", 640, 400)

    def prune():
        """Keep the two newest captures of each kind (the disk stays flat)."""
        for ext in (".png", ".mp4"):
            files = sorted((f for f in os.listdir(caps) if f.endswith(ext)),
                           key=lambda f: os.path.getmtime(os.path.join(caps, f)))
            for f in files[:-2]:
                os.remove(os.path.join(caps, f))

    t0 = time.time()
    while "ready" not in text():
        if app.poll() is not None or time.time() - t0 > 120:
            sys.exit("the explorer did not start:\n" + text())
        time.sleep(0.2)
    layout = {l.split()[1]: list(map(float, l.split()[2:6]))
              for l in text().splitlines() if l.startswith("layout ")}
    # One cycle of actions every `cycle` seconds, at these fractions of it.
    cycle = max(15.0, min(60.0, seconds / 4))
    actions = [(0.10, "pause"), (0.20, "resume"), (0.35, "png"), (0.50, "reset"),
               (0.60, "video"), (0.80, "video"), (0.90, "prune")]
    sampler = Sampler("explorer", app.pid)
    recording, done, counts = False, set(), {}
    warmup_s = None  # the end of the first cycle: every action (a capture included) seen once
    start = time.time()
    while time.time() - start < seconds:
        t = time.time() - start
        k = int(t // cycle)
        for frac, what in actions:
            if (k, frac) in done or t < (k + frac) * cycle:
                continue
            done.add((k, frac))
            counts[what] = counts.get(what, 0) + 1
            if what in ("pause", "resume"):
                xdo("key", "space")
            elif what == "reset":
                xdo("key", "r")
            elif what == "png":
                click("button.save_png")
            elif what == "video":
                click("button.video")
                recording = not recording
            elif what == "prune":
                prune()
                if warmup_s is None:
                    warmup_s = time.time() - start
        if app.poll() is not None:
            sys.exit("the explorer exited during the soak:\n" + text()[-3000:])
        sampler.poll("recording" if recording else "idle")
        time.sleep(0.2)
    if recording:
        click("button.video")
    xdo("key", "Escape")
    try:
        app.wait(60)
    except subprocess.TimeoutExpired:
        app.kill()
        notes.append("the explorer did not close on Escape")
    xvfb.terminate()
    xvfb.wait()
    frames = int(open(os.path.join(out, "explorer_frames.txt")).read() or 0)
    return {"seconds": seconds, "cycle_s": cycle, "warmup_s": warmup_s or seconds,
            "frames": frames, "actions": counts,
            "exit_code": app.returncode, "captures_kept": sorted(os.listdir(caps))}


def render_phase(frames=2000):
    d = os.path.join(out, "render")
    fps = 30
    log = open(os.path.join(out, "render.out"), "w")
    t0 = time.time()
    p = subprocess.Popen([exe, "render", scenario, "--out", d, "--fps", str(fps), "--duration",
                          repr((frames - 1) / fps), "--width", "480", "--height", "270",
                          "--png-every", "100"], stdout=log, stderr=subprocess.STDOUT)
    sampler = Sampler("render", p.pid)
    while p.poll() is None:
        sampler.poll()
        time.sleep(0.2)
    n = None
    if shutil.which("ffprobe"):
        r = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                            "-show_entries", "stream=nb_read_frames", "-of", "csv=p=0",
                            os.path.join(d, "video.mp4")], capture_output=True, text=True)
        n = int(r.stdout.strip()) if r.stdout.strip().isdigit() else None
    return {"seconds": time.time() - t0, "exit_code": p.returncode, "frames": frames,
            "video_frames": n}


def sweep_phase(cases=200):
    """A sweep of `cases` short cases (2 s each, a 20 x 10 grid of torque and wave frequency),
    two workers at once; the sampled process is the coordinator that starts the workers,
    gathers their results and writes the table."""
    if subprocess.run([exe, "help", "sweep"], capture_output=True).returncode != 0:
        notes.append("no `buoyscope sweep` in this build: the 200-case sweep was skipped")
        return None
    n_torque = 20
    n_freq = cases // n_torque
    spec = os.path.join(out, "soak-sweep.toml")  # base: absolute (the spec is not beside it)
    with open(spec, "w") as f:
        f.write(f'base = "{os.path.abspath(scenario)}"\ncombine = "grid"\n[set]\n"solver.duration" = 2.0\n'
                f'[[axis]]\nkey = "pto.torque"\nlinspace = [0.05, 0.2, {n_torque}]\n'
                f'[[axis]]\nkey = "waves.frequency_hz"\nlinspace = [0.6, 1.3, {n_freq}]\n')
    d = os.path.join(out, "sweep")
    log = open(os.path.join(out, "sweep.out"), "w")
    t0 = time.time()
    p = subprocess.Popen([exe, "sweep", spec, "--out", d, "-j", "2", "--format", "csv"],
                         stdout=log, stderr=subprocess.STDOUT)
    sampler = Sampler("sweep", p.pid)
    while p.poll() is None:
        sampler.poll()
        time.sleep(0.2)
    done = sum(os.path.exists(os.path.join(d, "cases", c, "done.json"))
               for c in os.listdir(os.path.join(d, "cases"))) if os.path.isdir(
                   os.path.join(d, "cases")) else 0
    rows = 0
    if os.path.exists(os.path.join(d, "sweep.csv")):
        rows = sum(1 for _ in open(os.path.join(d, "sweep.csv"))) - 1
    return {"seconds": time.time() - t0, "exit_code": p.returncode, "cases": n_torque * n_freq,
            "cases_done": done, "table_rows": rows}


def verdict(phase, info_seconds):
    """Growth compares like with like: the idle samples (no capture being encoded) of the first
    10 % after the warm-up against the idle samples of the last 10 %, so that an encoder's
    buffers at either end do not count as growth. The recording samples are compared the same
    way when there are enough of them (reported, and failing too)."""
    rows = [s for s in samples if s[0] == phase]
    if len(rows) < 10:
        return {"ok": False, "why": f"only {len(rows)} samples"}
    span = rows[-1][1]
    warm = max(0.2 * span, (info_seconds or 0))
    after = [r for r in rows if r[1] >= warm]
    res = {"samples": len(rows), "warmup_s": warm,
           "rss_peak_mb": max(r[2] for r in rows) / 1024, "ok": True}
    for state in ("idle", "recording"):
        a = [r for r in after if r[5] == state]
        if len(a) < 10 and state == "recording":
            continue
        if len(a) < 6:
            return {"ok": False, "why": f"only {len(a)} {state} samples after the warm-up"}
        n10 = max(3, len(a) // 10)
        base = statistics.median(r[2] for r in a[:n10])
        final = statistics.median(r[2] for r in a[-n10:])
        growth = (final - base) / base
        key = "" if state == "idle" else "_recording"
        res.update({f"rss{key}_after_warmup_mb": base / 1024, f"rss{key}_final_mb": final / 1024,
                    f"rss{key}_growth": growth})
        res["ok"] = res["ok"] and growth < 0.05
    # Descriptors and threads: growth is a rise of the typical count (median of the last tenth
    # of the same-state samples after the warm-up against the first tenth), or a floor above
    # anything the warm-up saw; a single sample catching a file being written (one descriptor
    # more for a moment) is a peak, reported but not growth.
    for col, name in ((3, "threads"), (4, "fds")):
        for state in ("idle", "recording"):
            w = [r[col] for r in rows if r[1] < warm and r[5] == state]
            a = [r[col] for r in after if r[5] == state]
            if not a:
                continue
            n10 = max(3, len(a) // 10)
            first, last = statistics.median(a[:n10]), statistics.median(a[-n10:])
            res[f"{name}_{state}"] = {"warmup_max": max(w) if w else None, "after_max": max(a),
                                      "after_min": min(a), "first_median": first,
                                      "last_median": last}
            if last > first or (w and min(a) > max(w)):
                res["ok"] = False
    return res


def plot(path):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        notes.append("matplotlib missing: no plot")
        return
    phases = [p for p in ("explorer", "render", "sweep") if any(s[0] == p for s in samples)]
    fig, axes = plt.subplots(1, len(phases), figsize=(6 * len(phases), 3.6), squeeze=False)
    for ax, phase in zip(axes[0], phases):
        rows = [s for s in samples if s[0] == phase]
        ax.plot([r[1] / 60 for r in rows], [r[2] / 1024 for r in rows], lw=0.6, color="0.6")
        for state, color in (("idle", "tab:blue"), ("recording", "tab:red")):
            pts = [r for r in rows if r[5] == state]
            if pts and (state == "idle" or phase == "explorer"):
                ax.plot([r[1] / 60 for r in pts], [r[2] / 1024 for r in pts], ".", ms=2,
                        color=color, label=state + (" (MP4 encoding)" if state != "idle" else ""))
        v = result["phases"][phase]["verdict"]
        ax.axvspan(0, v.get("warmup_s", 0) / 60, color="0.9", label="warm-up")
        ax.set_title(f"{phase}: RSS growth {100 * v.get('rss_growth', float('nan')):+.2f} % "
                     "after warm-up")
        ax.set_xlabel("minutes")
        ax.set_ylabel("resident memory (MB)")
        ax.legend(loc="lower right")
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


# Minutes of the total given to the render and the sweep (they take what they take).
render_reserve = 3.0
if REVERDICT:
    result = json.load(open(os.path.join(out, "soak.json")))
    with open(os.path.join(out, "soak.csv")) as f:
        next(f)
        for line in f:
            ph, t, rss, th, fd, st = line.strip().split(",")
            samples.append((ph, float(t), int(rss), int(th), int(fd), st))
    for ph, info in result["phases"].items():
        info["verdict"] = verdict(ph, info.get("warmup_s", 0) if ph == "explorer" else 0)
    sweep = result["phases"].get("sweep")
    notes = result.get("notes", [])
else:
    explorer_s = max(60.0, 60 * (minutes - render_reserve))
    result = {"minutes": minutes, "period_s": PERIOD, "phases": {}}
    info = explorer_phase(explorer_s)
    result["phases"]["explorer"] = dict(info, verdict=verdict("explorer", info["warmup_s"]))
    info = render_phase()
    result["phases"]["render"] = dict(info, verdict=verdict("render", 0))
    sweep = sweep_phase()
    if sweep:
        result["phases"]["sweep"] = dict(sweep, verdict=verdict("sweep", 0))
    result["notes"] = notes
    with open(os.path.join(out, "soak.csv"), "w") as f:
        f.write("phase,t_s,rss_kb,threads,fds,state\n")
        for s in samples:
            f.write(",".join(map(str, s)) + "\n")
plot(os.path.join(out, "soak-memory.png"))
ok = all(p["verdict"]["ok"] for p in result["phases"].values() if "verdict" in p)
ok = ok and result["phases"]["explorer"]["exit_code"] == 0
ok = ok and result["phases"]["render"]["exit_code"] == 0
ok = ok and result["phases"]["render"]["video_frames"] in (None, 2000)
if sweep:
    ok = ok and sweep["exit_code"] == 0 and sweep["cases_done"] == sweep["cases"]
    ok = ok and sweep["table_rows"] == sweep["cases"]
result["ok"] = ok
with open(os.path.join(out, "soak.json"), "w") as f:
    json.dump(result, f, indent=2)
print(json.dumps(result, indent=2))
print("soak:", "ok" if ok else "FAILED")
sys.exit(0 if ok else 1)
