"""The explorer in a small window (640x360) under Xvfb: the layout adapts (both panels narrow,
the plots window collapsed, Save PNG and Start MP4 inside the window, most of the scene
uncovered); Start/Stop MP4 records simulated time at 30 frames/s (frame count = simulated span x
30 + 1, checked against the simulation times the script dumps before and after); a key callback
that calls sys.exit(3) closes the explorer with exit code 3 and says so; a per-frame callback that
raises is reported with its error and removed, one that calls sys.exit(5) closes the explorer.
Usage: check_explorer_small.py BUOYSCOPE_EXE SOURCE_DIR OUT_DIR (PYTHONPATH = build/python)."""
import json
import os
import re
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from checklib import Checks  # noqa: E402

exe, root, out = sys.argv[1], sys.argv[2], sys.argv[3]
W, H = 640, 360
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
checks = Checks("check_explorer_small", verbose=True)
check = checks.check


for tool in ("Xvfb", "xdotool"):
    if not shutil.which(tool):
        print(f"{tool} missing (apt-get install xvfb xdotool)")
        sys.exit(1)

hook = out + "/hook.py"
with open(hook, "w") as f:
    f.write('''import json, sys
out = sys.argv[1]
dumps = [0]


@bs.on_key("t", help="dump the time")
def dump(sim):
    with open(out + "/t_%d.json" % dumps[0], "w") as f:
        json.dump({"t": sim.time}, f)
    dumps[0] += 1


@bs.on_key("q", help="quit with code 3")
def quit3(sim):
    sys.exit(3)
''')

r_fd, w_fd = os.pipe()
xvfb = subprocess.Popen(["Xvfb", "-displayfd", str(w_fd), "-screen", "0", f"{W}x{H}x24",
                         "-nolisten", "tcp"], pass_fds=(w_fd,), stderr=subprocess.DEVNULL)
os.close(w_fd)
display = ":" + os.read(r_fd, 16).decode().strip()
env = dict(os.environ, DISPLAY=display)
app = None


def xdo(*args):
    subprocess.run(["xdotool", *map(str, args)], env=env, check=True)


def text():
    return open(out + "/explorer.out").read()


def frames_drawn():
    return sum(1 for l in text().splitlines() if l.startswith("frame "))


def wait_for(pred, timeout, what):
    t0 = time.time()
    while time.time() - t0 < timeout:
        if pred():
            return True
        time.sleep(0.1)
    check(False, "timed out waiting for " + what)
    return False


def wait_frames(n=2):
    start = frames_drawn()
    wait_for(lambda: frames_drawn() >= start + n, 30, f"{n} frames")


def click(rect):
    x0, y0, x1, y1 = rect
    xdo("mousemove", int((x0 + x1) / 2), int((y0 + y1) / 2))
    wait_frames()
    xdo("mousedown", 1)
    wait_frames()
    xdo("mouseup", 1)
    wait_frames()


try:
    log = open(out + "/explorer.out", "w")
    app = subprocess.Popen([exe, "explore", root + "/assets/scenarios/default.toml", "--paused",
                            "--print-layout", "--size", f"{W}x{H}", "--out", out, "--script", hook,
                            "--arg", out], env=env, stdout=log, stderr=subprocess.STDOUT, text=True)
    if not wait_for(lambda: "ready" in text() or app.poll() is not None, 60, "the window"):
        raise SystemExit
    layout = {l.split()[1]: list(map(float, l.split()[2:6]))
              for l in text().splitlines() if l.startswith("layout ")}
    panel, plots = layout["window.panel"], layout["window.plots"]
    print("panel", panel, "plots", plots)
    check(panel[2] <= 0.4 * W, f"controls window narrow: {panel[2]:.0f} px of {W}")
    check(plots[3] - plots[1] <= 40, f"plots window collapsed: {plots[3] - plots[1]:.0f} px high")
    covered = (panel[2] - panel[0]) * (panel[3] - panel[1]) + \
        (plots[2] - plots[0]) * (plots[3] - plots[1])
    check(covered / (W * H) < 0.5, f"scene mostly visible: panels cover {100 * covered / (W * H):.0f} %")
    for b in ("button.save_png", "button.video"):
        x0, y0, x1, y1 = layout[b]
        check(0 <= x0 and x1 <= W and 0 <= y0 and y1 <= H and x1 <= panel[2],
              f"{b} inside the window at {x0:.0f},{y0:.0f}-{x1:.0f},{y1:.0f}")
    click(layout["button.save_png"])
    wait_for(lambda: os.path.exists(out + "/explore_000.png"), 10, "the saved PNG")

    # MP4 in simulated time: dump t, start, play ~2 s of wall time, pause, dump t, stop.
    xdo("mousemove", W - 60, H - 40)
    xdo("key", "t")
    wait_for(lambda: os.path.exists(out + "/t_0.json"), 10, "t before")
    click(layout["button.video"])
    xdo("mousemove", W - 60, H - 40)
    xdo("key", "space")
    time.sleep(2.0)
    xdo("key", "space")
    wait_frames(3)
    xdo("key", "t")
    wait_for(lambda: os.path.exists(out + "/t_1.json"), 10, "t after")
    click(layout["button.video"])
    wait_for(lambda: "video wrote" in text(), 10, "the MP4")
    t0 = json.load(open(out + "/t_0.json"))["t"]
    t1 = json.load(open(out + "/t_1.json"))["t"]
    m = re.search(r"video wrote (\S+) \((\d+) frames, t = ([0-9.]+) - ([0-9.]+) s at 30", text())
    check(m is not None, "the explorer reports the video's frames and span")
    if m:
        path, n, a, b = m.group(1), int(m.group(2)), float(m.group(3)), float(m.group(4))
        check(abs(a - t0) < 1e-3, f"video starts at the recording's start t = {t0:.3f} s")
        check(n >= 3 and abs((n - 1) / 30.0 - (b - a)) < 1e-3 and abs(b - t1) < 1e-3,
              f"{n} frames for {b - a:.3f} s of simulated time (sim went {t0:.3f} -> {t1:.3f} s)")
        check(abs((t1 - t0) * 30 - (n - 1)) <= 1.5,
              f"frames = simulated span x 30 + 1 ({(t1 - t0) * 30 + 1:.1f} expected, {n} written)")
        if shutil.which("ffprobe"):
            p = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams",
                                "v:0", "-show_entries", "stream=nb_read_frames,width,height",
                                "-of", "csv=p=0", path], capture_output=True, text=True)
            check(p.stdout.strip() == f"{W},{H},{n}", f"ffprobe: {p.stdout.strip()}")

    # sys.exit(3) in a key callback closes the explorer with code 3.
    xdo("key", "q")
    try:
        app.wait(15)
    except subprocess.TimeoutExpired:
        pass
    check(app.returncode == 3, f"sys.exit(3) in a callback: explorer exits 3 (rc {app.returncode})")
    check("called sys.exit(3); closing the explorer" in text(), "and says so")

    # Per-frame callbacks: one that raises is removed with its error printed in full (not an
    # empty line after "raised"), the explorer goes on; sys.exit(5) in another closes it.
    with open(out + "/frames.py", "w") as f:
        f.write('''import sys
n = [0, 0]


@bs.on_frame
def bad(sim):
    n[0] += 1
    if n[0] == 3:
        raise ValueError("boom at frame 3")


@bs.on_frame
def stop(sim):
    n[1] += 1
    if n[1] >= 8:
        sys.exit(5)
''')
    with open(out + "/frames.out", "w") as log2:
        app = subprocess.Popen([exe, "explore", root + "/assets/scenarios/default.toml", "--size",
                                f"{W}x{H}", "--out", out, "--script", out + "/frames.py"],
                               env=env, stdout=log2, stderr=subprocess.STDOUT, text=True)
        try:
            app.wait(60)
        except subprocess.TimeoutExpired:
            pass
    said = open(out + "/frames.out").read()
    check(app.returncode == 5, f"sys.exit(5) in an on_frame callback: explorer exits 5 "
          f"(rc {app.returncode})")
    check("a per-frame callback called sys.exit(5); closing the explorer" in said, "and says so")
    check(re.search(r"a per-frame callback raised ValueError:\n(.*\n)*ValueError: boom at frame 3",
                    said) is not None and "callback is removed; the explorer goes on" in said,
          "a raising on_frame callback: its error printed after the colon, then removed")
finally:
    if app and app.poll() is None:
        app.kill()
    xvfb.terminate()
    xvfb.wait()
checks.finish()
