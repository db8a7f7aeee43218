#!/usr/bin/python3
"""Explorer frame rate (issue 15): `buoyscope explore` on the default scenario in a 1280x720
window under Xvfb (software GL, like the headless renderer), playing, the panel shown; frames
counted by a per-frame script callback over a few seconds after a warm-up. Prints one line per
case: still camera, and the camera dragged (xdotool holds the left button and moves the mouse).
usage: bench_explorer BUOYSCOPE SOURCE_DIR [seconds (default 6)]"""
import os
import shutil
import subprocess
import sys
import tempfile
import time

exe, root = sys.argv[1], sys.argv[2]
seconds = float(sys.argv[3]) if len(sys.argv) > 3 and sys.argv[3].replace(".", "").isdigit() else 6
for tool in ("Xvfb", "xdotool"):
    if not shutil.which(tool):
        print(f"explorer frames/s: skipped ({tool} missing: apt-get install xvfb xdotool)")
        sys.exit(0)
out = tempfile.mkdtemp(prefix="bench_explorer_")
hook = os.path.join(out, "count.py")
with open(hook, "w") as f:
    f.write("import sys, time\n"
            "out = sys.argv[1]\n"
            "n = [0]\n"
            "@bs.on_frame\n"
            "def count(sim):\n"
            "    n[0] += 1\n"
            "    with open(out + '/frames.txt', 'a') as f:\n"
            "        f.write('%d %.6f\\n' % (n[0], time.monotonic()))\n")

r_fd, w_fd = os.pipe()
xvfb = subprocess.Popen(["Xvfb", "-displayfd", str(w_fd), "-screen", "0", "1280x720x24",
                         "-nolisten", "tcp"], pass_fds=(w_fd,), stderr=subprocess.DEVNULL)
os.close(w_fd)
env = dict(os.environ, DISPLAY=":" + os.read(r_fd, 16).decode().strip())
log = open(os.path.join(out, "explorer.out"), "w")
app = subprocess.Popen([exe, "explore", root + "/assets/scenarios/default.toml", "--size",
                        "1280x720", "--out", out, "--script", hook, "--arg", out],
                       env=env, stdout=log, stderr=subprocess.STDOUT)


def frames():
    try:
        with open(os.path.join(out, "frames.txt")) as f:
            return [tuple(map(float, l.split())) for l in f if l.strip()]
    except FileNotFoundError:
        return []


def rate(label, t0, t1):
    fr = [(n, t) for n, t in frames() if t0 <= t <= t1]
    if len(fr) < 2:
        print(f"explorer frames/s 1280x720 ({label}): fewer than 2 frames in {t1 - t0:.1f} s")
        return
    print(f"explorer frames/s 1280x720 ({label}): {(len(fr) - 1) / (fr[-1][1] - fr[0][1]):.1f}")


try:
    t_start = time.monotonic()
    while len(frames()) < 5 and time.monotonic() - t_start < 60 and app.poll() is None:
        time.sleep(0.1)
    if app.poll() is not None:
        print("explorer frames/s: the explorer exited early; see " + out + "/explorer.out")
        sys.exit(1)
    a = time.monotonic()
    time.sleep(seconds)
    rate("still camera", a, time.monotonic())
    xdo = lambda *args: subprocess.run(["xdotool", *map(str, args)], env=env, check=True)
    xdo("mousemove", 900, 400)
    xdo("mousedown", 1)
    a = time.monotonic()
    x = 900
    while time.monotonic() - a < seconds:
        x = 700 if x >= 1100 else x + 20
        xdo("mousemove", x, 400)
        time.sleep(0.02)
    rate("camera dragged", a, time.monotonic())
    xdo("mouseup", 1)
finally:
    app.terminate()
    try:
        app.wait(20)
    except subprocess.TimeoutExpired:
        app.kill()
    xvfb.terminate()
    xvfb.wait()
    shutil.rmtree(out, ignore_errors=True)
