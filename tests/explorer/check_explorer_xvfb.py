"""Real-window test of `buoyscope explore` under Xvfb: drag the wave-frequency slider with
xdotool, check the simulation picked up the new value (change log and the explorer's own
parameters), then capture the screen (Xvfb -fbdir) and compare the scene between the panels
with the headless frame of the same state, using the golden-image comparison and tolerance of
`buoyscope golden` (RMS <= 2.0, at most 0.2 % of the pixels off by more than 32 levels). Also:
a mouse drag orbits the camera and preset key 1 restores it; Save PNG and Start/Stop MP4; the
live run's timeline (the worker ahead of the display, a frame back, a live change at the shown
frame, a click on the bar scrubs back).
Usage: check_explorer_xvfb.py BUOYSCOPE_EXE SOURCE_DIR OUT_DIR (PYTHONPATH = build/python)."""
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
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out + "/fb")
for tool in ("Xvfb", "xdotool"):
    if not shutil.which(tool):
        print(f"{tool} missing (apt-get install xvfb xdotool)")
        sys.exit(1)

r_fd, w_fd = os.pipe()
xvfb = subprocess.Popen(["Xvfb", "-displayfd", str(w_fd), "-screen", "0", f"{W}x{H}x24",
                         "-fbdir", out + "/fb", "-nolisten", "tcp"], pass_fds=(w_fd,),
                        stderr=subprocess.DEVNULL)
os.close(w_fd)
display = ":" + os.read(r_fd, 16).decode().strip()
env = dict(os.environ, DISPLAY=display)
app = None
checks = Checks("check_explorer_xvfb", verbose=True)
check = checks.check


def xdo(*args):
    subprocess.run(["xdotool", *map(str, args)], env=env, check=True)


def frames_drawn():
    return sum(1 for l in open(out + "/explorer.out") if l.startswith("frame "))


def wait_frames(n=2, timeout=30):
    """Wait until the explorer has drawn n more frames (so each input event lands in a frame
    of its own, however slow the machine is)."""
    start = frames_drawn()
    wait_for(lambda: frames_drawn() >= start + n, timeout, f"{n} frames")


def wait_for(pred, timeout, what):
    t0 = time.time()
    while time.time() - t0 < timeout:
        if pred():
            return True
        time.sleep(0.1)
    check(False, "timed out waiting for " + what)
    return False


try:
    log = open(out + "/explorer.out", "w")
    app = subprocess.Popen([exe, "explore", root + "/assets/scenarios/default.toml", "--paused",
                            "--print-layout", "--out", out, "--script", here + "/explorer_hook.py",
                            "--arg", out, "--arg", root + "/assets/scripts/panel_default.py"],
                           env=env, stdout=log, stderr=subprocess.STDOUT, text=True)
    text = lambda: open(out + "/explorer.out").read()
    if not wait_for(lambda: "ready" in text() or app.poll() is not None, 60, "the window"):
        raise SystemExit
    check(app.poll() is None, "explorer running")
    layout = {l.split()[1]: list(map(float, l.split()[2:6]))
              for l in text().splitlines() if l.startswith("layout ")}
    x0, y0, x1, y1 = layout["waves.frequency_hz"]
    yc = int((y0 + y1) / 2)
    # Drag the slider grab from its left part to 3/4 of the track.
    xdo("mousemove", int(x0 + 0.2 * (x1 - x0)), yc)
    wait_frames()
    xdo("mousedown", 1)
    wait_frames()
    for f in (0.3, 0.45, 0.6, 0.75):
        xdo("mousemove", int(x0 + f * (x1 - x0)), yc)
        wait_frames()
    xdo("mouseup", 1)
    wait_frames()
    wait_for(lambda: "change" in text() and "waves.frequency_hz" in text(), 10, "the change")
    line = [l for l in text().splitlines() if "waves.frequency_hz=" in l][-1]
    f_new = float(line.split("waves.frequency_hz=")[1].split()[0])
    check("(reset)" in line, f"the change resets the run: {line}")
    check(1.4 < f_new < 1.8 and abs(f_new - 0.3 - round((f_new - 0.3) / 0.01) * 0.01) < 1e-9,
          f"new frequency {f_new} Hz near 3/4 of [0.3, 2.0] and on the 0.01 Hz step")
    # Run a little, pause, dump the state, park the pointer on the panel, capture.
    xdo("mousemove", 180, 680)
    xdo("key", "space")
    time.sleep(1.5)
    xdo("key", "space")
    wait_frames()
    xdo("key", "c")
    wait_for(lambda: os.path.exists(out + "/explorer_state.json"), 10, "the state dump")
    time.sleep(0.2)
    state = json.load(open(out + "/explorer_state.json"))
    check(state["frequency"] == f_new, f"simulation uses {state['frequency']} Hz")
    check(state["t"] > 0 and state["frames"] > 3, f"ran to t = {state['t']:.3f} s, "
          f"{state['frames']} frames (per-frame callback)")
    wait_frames(3)  # a few more identical frames on screen
    screen = read_xwd(out + "/fb/Xvfb_screen0")
    bs.write_png(out + "/window.png", screen)

    sim = bs.Simulation(out + "/explorer_params.toml")
    # The window shows the worker's frame at exactly t = k / render.fps (as `render` does).
    check(abs(state["t"] * 30 - round(state["t"] * 30)) < 1e-9,
          f"the window shows a frame time k / fps: {state['t']!r}")
    head = sim.render(out + "/headless.png", t=state["t"], width=W, height=H, hud=False)
    check(abs(sim.time - state["t"]) <= sim.dt, f"headless run reaches the same time {sim.time!r}")
    xa, xb = 380, W - 340  # between the panels
    res = bs.compare_images(np.ascontiguousarray(screen[:, xa:xb]),
                            np.ascontiguousarray(head[:, xa:xb]))
    print("window vs headless:", res["summary"])
    check(res["passed"], "window matches the headless frame within the golden tolerance")
    if not res["passed"]:
        bs.write_png(out + "/diff.png", res["diff"])
    # Mouse orbit: a drag in the scene turns the camera; preset key 4 (follow, the explorer's
    # starting camera) brings the view back.
    def middle_vs_headless():
        wait_frames(3)
        scr = read_xwd(out + "/fb/Xvfb_screen0")
        return bs.compare_images(np.ascontiguousarray(scr[:, xa:xb]),
                                 np.ascontiguousarray(head[:, xa:xb]))
    xdo("mousemove", 600, 560)
    wait_frames()
    xdo("mousedown", 1)
    wait_frames()
    for dx in (20, 40, 60, 80):
        xdo("mousemove", 600 + dx, 560 - dx // 4)
        wait_frames(1)
    xdo("mouseup", 1)
    wait_frames()
    xdo("mousemove", 180, 680)
    turned = middle_vs_headless()
    check(not turned["passed"] and turned["rms"] > 5, f"orbit drag turns the view ({turned['summary']})")
    xdo("key", "4")
    back = middle_vs_headless()
    check(back["passed"], f"preset key 4 restores the view ({back['summary']})")

    # A script changing render.camera.* moves the window's camera.
    xdo("key", "v")
    side_head = sim.render(t=state["t"], width=W, height=H, hud=False, camera="side")
    wait_frames(3)
    scr = read_xwd(out + "/fb/Xvfb_screen0")
    res_side = bs.compare_images(np.ascontiguousarray(scr[:, xa:xb]),
                                 np.ascontiguousarray(side_head[:, xa:xb]))
    check(res_side["passed"], f"script camera change shows in the window ({res_side['summary']})")
    xdo("key", "4")
    check(middle_vs_headless()["passed"], "preset key 4 after the script camera")

    # Save PNG and a short MP4 with the panel's buttons.
    def click(name):
        bx0, by0, bx1, by1 = layout[name]
        xdo("mousemove", int((bx0 + bx1) / 2), int((by0 + by1) / 2))
        wait_frames()
        xdo("mousedown", 1)
        wait_frames()
        xdo("mouseup", 1)
        wait_frames()
    click("button.save_png")
    wait_for(lambda: os.path.exists(out + "/explore_000.png"), 10, "the saved PNG")
    saved = bs.read_png(out + "/explore_000.png")
    res = bs.compare_images(np.ascontiguousarray(saved[:, xa:xb]),
                            np.ascontiguousarray(head[:, xa:xb]))
    check(saved.shape == (H, W, 3) and res["passed"],
          f"Save PNG writes the window ({res['summary']})")
    click("button.video")
    xdo("key", "space")  # play while recording
    time.sleep(2.0)
    click("button.video")
    wait_for(lambda: "wrote " in open(out + "/explorer.out").read() or
             os.path.exists(out + "/explore_001.mp4"), 10, "the MP4")
    time.sleep(0.5)
    if shutil.which("ffprobe") and os.path.exists(out + "/explore_001.mp4"):
        p = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                            "-show_entries", "stream=nb_read_frames,width,height", "-of",
                            "csv=p=0", out + "/explore_001.mp4"], capture_output=True, text=True)
        fields = p.stdout.strip().split(",")
        check(len(fields) == 3 and fields[:2] == [str(W), str(H)] and int(fields[2]) >= 2,
              f"Start/Stop MP4 writes a decodable video ({p.stdout.strip()})")
    else:
        check(os.path.exists(out + "/explore_001.mp4"), "MP4 written")
    # The live run's timeline: the worker is ahead of the display; left steps a frame back; a
    # live change (script key t: pto.torque) applies at the shown frame; a click on the
    # timeline's bar scrubs back.
    def last_live():
        l = [x.split() for x in text().splitlines() if x.startswith("live ")][-1]
        return float(l[1][2:]), float(l[2][9:]), l[3]
    xdo("key", "space")
    wait_frames(3)
    t_a, c_a, mode = last_live()
    if mode == "playing":
        xdo("key", "space")
        wait_frames(3)
        t_a, c_a, mode = last_live()
    check(mode == "paused" and c_a > t_a, f"paused at t = {t_a}, the worker computed to {c_a}")
    xdo("key", "Left")
    wait_frames(3)
    t_b, _, _ = last_live()
    check(abs(t_b - (t_a - 1 / 30)) < 2e-6, f"left steps one frame back: {t_a} -> {t_b}")
    xdo("key", "t")
    wait_for(lambda: "pto.torque=" in text(), 10, "the live change")
    line = [l for l in text().splitlines() if "pto.torque=" in l][-1]
    t_ch = float(line.split("t=")[1].split()[0])
    check("(live)" in line and abs(t_ch - t_b) <= sim.dt + 2e-6,
          f"a live change applies at the shown frame t = {t_b}: {line}")
    wait_frames(3)
    t_c, c_c, _ = last_live()
    check(t_c == t_b and c_c >= t_b, f"the display stays at {t_c}; computed again to {c_c}")
    bx0, by0, bx1, by1 = layout["timeline.live"]
    xdo("mousemove", int(bx0 + 2), int((by0 + by1) / 2))
    wait_frames()
    xdo("mousedown", 1)
    wait_frames()
    xdo("mouseup", 1)
    wait_frames(3)
    t_d, _, _ = last_live()
    check(t_d < t_c and t_d < 0.5, f"a click at the timeline's start scrubs back to {t_d}")
    # Save recording: what the worker computed, as a run folder `render` opens.
    click("button.save_recording")
    wait_for(lambda: "status saved the run to" in text(), 20, "Save recording")
    run_dir = out + "/run_000"
    check(os.path.exists(run_dir + "/frames.bsrec") and os.path.exists(run_dir + "/run.manifest"),
          "Save recording writes frames.bsrec and run.manifest")
    summary = json.load(open(run_dir + "/summary.json"))
    check([c["key"] for c in summary.get("explorer_changes", [])] == ["pto.torque"],
          f"the saved summary lists the live change: {summary.get('explorer_changes')}")
    p = subprocess.run([exe, "render", run_dir, "--out", out + "/saved_render", "--duration",
                        "0.05", "--set", "render.width=160", "--set", "render.height=96"],
                       capture_output=True, text=True)
    check(p.returncode == 0 and os.path.exists(out + "/saved_render/video.mp4"),
          f"render RUN_DIR opens the saved run (exit {p.returncode}) {p.stderr[-300:]}")
    xdo("key", "Escape")
    try:
        app.wait(10)
    except subprocess.TimeoutExpired:
        pass
    check(app.returncode == 0, f"explorer exits 0 on Esc (rc {app.returncode})")
finally:
    if app and app.poll() is None:
        app.kill()
    xvfb.terminate()
    xvfb.wait()
checks.finish()
