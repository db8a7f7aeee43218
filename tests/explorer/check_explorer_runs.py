"""Recorded runs in the explorer under Xvfb (`buoyscope explore RUN_DIR [RUN_DIR]`).
Two short runs are recorded (`simulate --record`, initial pendulum angle 1.5 vs 1.2 rad) and:
  - bad input is refused before any window opens (exit 2): a folder that is no run, a physics
    --set, --time with a scenario, --script with runs, five runs;
  - one run: --time starts the timeline on that frame; a click on the timeline slider (xdotool)
    moves the time cursor to a recorded frame near the click; right/left arrows step one frame;
    with the panel hidden the window shows the same pixels as `buoyscope render RUN_DIR` of
    that frame (the explorer's follow camera) (golden tolerance: RMS <= 2.0, at most 0.2 % of the pixels off by > 32 levels);
    Save MP4 of a marked range (keys i, o, m) equals `render --start --duration` byte for byte;
    space plays (the time advances) and pauses;
  - two runs: each half of the window equals `render` of its own run at half width, and the
    halves differ from each other (two different hulls/pendulums are drawn, not one twice).
Usage: check_explorer_runs.py BUOYSCOPE_EXE SOURCE_DIR OUT_DIR (PYTHONPATH = build/python)."""
import json
import os
import shutil
import subprocess
import sys
import time

import numpy as np

import buoyscope as bs
from xwd import read_xwd

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from checklib import Checks  # noqa: E402

exe, root, out = sys.argv[1], sys.argv[2], sys.argv[3]
here = os.path.dirname(os.path.abspath(__file__))
W, H = 1280, 720
FPS, T_END = 10, 2.0
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out + "/fb")
checks = Checks("check_explorer_runs", verbose=True)
check = checks.check


def run(*args, **kw):
    return subprocess.run([exe, *map(str, args)], capture_output=True, text=True, **kw)


scenario = root + "/assets/scenarios/default.toml"
runs = {}
for name, angle in (("run_a", 1.5), ("run_b", 1.2)):
    d = f"{out}/{name}"
    p = run("simulate", scenario, "--set", f"solver.duration={T_END}", "--set",
            f"render.fps={FPS}", "--set", f"pendulum.initial_angle={angle}", "--record",
            "--out", d, "--progress", "none")
    check(p.returncode == 0, f"simulate --record {name}" +
          ("" if p.returncode == 0 else f" (rc {p.returncode}) {p.stderr[-300:]}"))
    runs[name] = d


def reference(name, t, width):
    """`buoyscope render RUN_DIR` of the frame at t, width x H."""
    d = f"{out}/ref_{name}_{width}"
    k = round(t * FPS)
    p = run("render", runs[name], "--out", d, "--no-video", "--png-every", 1, "--width", width,
            "--height", H, "--camera", "follow", "--start", t, "--duration", 0.5 / FPS, "--progress", "none")
    check(p.returncode == 0, f"render {name} t={t}" +
          ("" if p.returncode == 0 else f" (rc {p.returncode}) {p.stderr[-300:]}"))
    return bs.read_png(f"{d}/frame_{k:06d}.png")


# Bad input: refused before a window is needed (no DISPLAY here).
no_display = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
os.makedirs(out + "/not_a_run", exist_ok=True)
for args, expect in (
        ([out + "/not_a_run"], "scenario.resolved.toml"),
        ([runs["run_a"], "--set", "pendulum.mass=2"], "only render.* keys"),
        ([scenario, "--time", "1"], "recorded runs"),
        ([runs["run_a"], "--script", root + "/assets/scripts/panel_default.py"], "--script"),
        ([runs["run_a"]] * 5, "1 to 4"),
        ([runs["run_a"], "--speed", "20"], "--speed"),
        ([runs["run_a"], "--ahead", "5"], "--ahead"),
        ([scenario, "--overlay"], "--overlay")):
    p = run("explore", *args, env=no_display)
    check(p.returncode == 2 and expect in p.stderr,
          f"explore {' '.join(a.replace(out, 'OUT') for a in args)}: exit 2 naming '{expect}' "
          f"(rc {p.returncode}: {p.stderr.strip()[:160]})")

r_fd, w_fd = os.pipe()
xvfb = subprocess.Popen(["Xvfb", "-displayfd", str(w_fd), "-screen", "0", f"{W}x{H}x24",
                         "-fbdir", out + "/fb", "-nolisten", "tcp"], pass_fds=(w_fd,),
                        stderr=subprocess.DEVNULL)
os.close(w_fd)
env = dict(os.environ, DISPLAY=":" + os.read(r_fd, 16).decode().strip())
app = None
log_path = None


def xdo(*args):
    subprocess.run(["xdotool", *map(str, args)], env=env, check=True)


def text():
    return open(log_path).read()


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


def timeline():
    """(t, frame, state) of the last frame drawn."""
    last = [l for l in text().splitlines() if l.startswith("time t=")][-1].split()
    return float(last[1][2:]), int(last[2][6:]), last[3]


def start(name, *args):
    global app, log_path
    log_path = f"{out}/{name}.out"
    app = subprocess.Popen([exe, "explore", *args, "--paused", "--print-layout", "--size",
                            f"{W}x{H}", "--out", f"{out}/{name}"], env=env,
                           stdout=open(log_path, "w"), stderr=subprocess.STDOUT, text=True)
    if not wait_for(lambda: "ready" in text() or app.poll() is not None, 60, "the window"):
        raise SystemExit
    check(app.poll() is None, f"explorer running ({name})")
    return {l.split()[1]: list(map(float, l.split()[2:6]))
            for l in text().splitlines() if l.startswith("layout ")}


def screen():
    wait_frames(3)
    return read_xwd(out + "/fb/Xvfb_screen0")


def stop():
    xdo("key", "Escape")
    try:
        app.wait(10)
    except subprocess.TimeoutExpired:
        app.kill()
    check(app.returncode == 0, f"explorer exits 0 on Esc (rc {app.returncode})")


def same(a, b, what):
    res = bs.compare_images(np.ascontiguousarray(a), np.ascontiguousarray(b))
    print(f"{what}: {res['summary']}")
    return res


try:
    # One run: start time, scrub, step, pixels, play.
    layout = start("one", runs["run_a"], "--time", "1.04")
    t, k, state = timeline()
    check(abs(t - 1.0) < 1e-9 and k == 10 and state == "paused",
          f"--time 1.04 starts paused on frame 10 (t = {t}, frame {k}, {state})")
    x0, y0, x1, y1 = layout["timeline"]
    xdo("mousemove", int(x0 + 0.75 * (x1 - x0)), int((y0 + y1) / 2))
    wait_frames()
    xdo("mousedown", 1)
    wait_frames()
    xdo("mouseup", 1)
    wait_frames(3)
    t, k, _ = timeline()
    check(0.6 * T_END < t < 0.9 * T_END and abs(t * FPS - k) < 1e-6,
          f"a click at 3/4 of the timeline moves the cursor to a frame near it (t = {t})")
    xdo("mousemove", 700, 600)  # off the panel
    xdo("key", "Right")
    wait_frames()
    check(timeline()[1] == k + 1, f"right arrow: next frame ({timeline()[1]})")
    xdo("key", "Left")
    xdo("key", "Left")
    wait_frames()
    k = timeline()[1]
    t = k / FPS
    check(timeline()[1] == k and abs(timeline()[0] - t) < 1e-9, f"left arrow twice: frame {k}")
    xdo("key", "h")
    shot = screen()
    bs.write_png(out + "/one_window.png", shot)
    ref = reference("run_a", t, W)
    check(same(shot, ref, "window vs render RUN_DIR")["passed"],
          f"the window at t = {t} shows `render RUN_DIR`'s frame {k}")
    # Save MP4 of [1.4, 1.7] s (keys i, o, m): made by `buoyscope render`, so byte-identical.
    xdo("key", "i")
    for _ in range(3):
        xdo("key", "Right")
    xdo("key", "o")
    wait_frames()
    xdo("key", "m")
    wait_for(lambda: "status wrote" in text() or "status Save MP4 failed" in text(), 90,
             "Save MP4")
    video = f"{out}/one/run_a_{t:.3f}-{t + 0.3:.3f}s/video.mp4"
    p = run("render", runs["run_a"], "--out", out + "/ref_mp4", "--camera", "follow", "--start",
            t, "--duration", 0.3, "--progress", "none")
    check(p.returncode == 0 and os.path.exists(video) and
          open(video, "rb").read() == open(out + "/ref_mp4/video.mp4", "rb").read(),
          f"Save MP4 of [{t}, {t + 0.3:.1f}] s equals `render --start --duration` byte for byte")
    xdo("key", "r")
    xdo("key", "space")
    time.sleep(1.0)
    wait_frames()
    t_play, _, state = timeline()
    check(state == "playing" and 0 < t_play <= T_END, f"space plays from the start (t = {t_play})")
    xdo("key", "space")
    wait_frames()
    t1 = timeline()[0]
    wait_frames(4)
    check(timeline()[2] == "paused" and timeline()[0] == t1, "space pauses")
    stop()

    # Two runs side by side.
    start("two", runs["run_a"], runs["run_b"], "--time", "1.5")
    check(abs(timeline()[0] - 1.5) < 1e-9, "two runs start at --time 1.5")
    xdo("mousemove", 640, 600)
    bs.write_png(out + "/two_panel.png", screen())  # the README's screenshot
    xdo("key", "h")
    shot = screen()
    bs.write_png(out + "/two_window.png", shot)
    left, right = shot[:, : W // 2], shot[:, W // 2:]
    check(same(left, reference("run_a", 1.5, W // 2), "left vs render run_a")["passed"],
          "left half = render of the first run at half width")
    check(same(right, reference("run_b", 1.5, W // 2), "right vs render run_b")["passed"],
          "right half = render of the second run at half width")
    check(not same(left, right, "left vs right")["passed"],
          "the two halves differ (two runs drawn, not one twice)")
    stop()

    # Two runs overlaid in one scene (--overlay), each body in its run's colour; the panel's
    # "side by side" choice splits them again.
    layout = start("overlay", runs["run_a"], runs["run_b"], "--time", "1.5", "--overlay")
    xdo("mousemove", 640, 600)
    bs.write_png(out + "/overlay_panel.png", screen())
    xdo("key", "h")
    shot = screen()
    bs.write_png(out + "/overlay_window.png", shot)
    px = shot.reshape(-1, 3).astype(int)
    orange = int(np.sum((px[:, 0] > 150) & (px[:, 0] > px[:, 2] + 80) & (px[:, 1] > px[:, 2] + 30)))
    check(orange > 500, f"the first run's hull in its orange ({orange} pixels)")
    check(not same(shot, reference("run_a", 1.5, W), "overlay vs render run_a")["passed"],
          "the overlay is not the first run alone")
    xdo("key", "h")
    wait_frames(2)
    bx0, by0, bx1, by1 = layout["layout.side_by_side"]
    xdo("mousemove", int((bx0 + bx1) / 2), int((by0 + by1) / 2))
    wait_frames()
    xdo("mousedown", 1)
    wait_frames()
    xdo("mouseup", 1)
    wait_frames()
    xdo("mousemove", 640, 600)
    xdo("key", "h")
    shot = screen()
    check(same(shot[:, : W // 2], reference("run_a", 1.5, W // 2), "left after switching")["passed"],
          "choosing side by side in the panel splits the runs again")
    stop()

    # A script (buoyscope.explorer(): the recorded-run explorer) chooses the runs drawn, the
    # layout and the time.
    start("scripted", runs["run_a"], runs["run_b"], "--script", here + "/replay_hook.py",
          "--arg", out)
    wait_for(lambda: abs(timeline()[0] - 1.2) < 1e-9, 10, "the script's seek")
    xdo("key", "c")
    wait_for(lambda: os.path.exists(out + "/replay_state.json"), 10, "the state dump")
    time.sleep(0.2)
    rs = json.load(open(out + "/replay_state.json"))
    check(rs["runs"] == ["run_a", "run_b"] and rs["shown"] == [1] and not rs["overlay"] and
          abs(rs["time"] - 1.2) < 1e-9 and abs(rs["end"] - 2.0) < 1e-9 and not rs["playing"],
          f"the script sees and sets the explorer: {rs}")
    xdo("mousemove", 640, 600)
    xdo("key", "h")
    shot = screen()
    check(same(shot, reference("run_b", 1.2, W), "scripted: run_b alone")["passed"],
          "shown = [1]: the window is the second run alone, as `render` draws it")
    xdo("key", "v")
    shot = screen()
    px = shot.reshape(-1, 3).astype(int)
    orange = int(np.sum((px[:, 0] > 150) & (px[:, 0] > px[:, 2] + 80) & (px[:, 1] > px[:, 2] + 30)))
    check(orange > 500, f"key v (shown = [0, 1], overlay): the first run's orange ({orange})")
    os.remove(out + "/replay_state.json")
    xdo("key", "u")  # open run_a once more (and a folder that is no run: refused)
    wait_frames(3)
    xdo("key", "c")
    wait_for(lambda: os.path.exists(out + "/replay_state.json"), 10, "the state dump")
    time.sleep(0.2)
    rs = json.load(open(out + "/replay_state.json"))
    err = open(out + "/open_error.txt").read() if os.path.exists(out + "/open_error.txt") else ""
    check(rs["runs"] == ["run_a", "run_b", "run_a"] and rs["shown"] == [0, 1, 2] and
          abs(rs["time"] - 1.2) < 1e-9 and "no_such_run" in err,
          f"explorer.open adds a run at the same time; a bad folder is refused: {rs['runs']}, "
          f"{rs['shown']}, {err[:80]}")
    shot = screen()
    check(app.poll() is None, "the window goes on with three runs")
    stop()
finally:
    if app and app.poll() is None:
        app.kill()
    xvfb.terminate()
    xvfb.wait()
checks.finish()
