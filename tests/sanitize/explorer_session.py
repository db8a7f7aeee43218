"""One explorer session under Xvfb run through a checker (scripts/sanitize leaks: Valgrind):
start, play, change camera preset, save a PNG, record a short MP4, reset, quit with Esc. Exits
with the explorer's exit code (the checker's error exit code when it found something).
Usage: explorer_session.py BUOYSCOPE_EXE SOURCE_DIR OUT_DIR CHECKER_ARGV..."""
import os
import shutil
import subprocess
import sys
import time

exe, root, out, checker = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
r_fd, w_fd = os.pipe()
xvfb = subprocess.Popen(["Xvfb", "-displayfd", str(w_fd), "-screen", "0", "800x600x24",
                         "-nolisten", "tcp"], pass_fds=(w_fd,), stderr=subprocess.DEVNULL)
os.close(w_fd)
env = dict(os.environ, DISPLAY=":" + os.read(r_fd, 16).decode().strip())
log_path = os.path.join(out, "explorer.out")
log = open(log_path, "w")
app = subprocess.Popen(checker + [exe, "explore", os.path.join(root, "assets/scenarios/default.toml"),
                                  "--size", "640x360", "--print-layout", "--out", out],
                       env=env, stdout=log, stderr=subprocess.STDOUT, text=True)
text = lambda: open(log_path).read()


def frames():
    return sum(1 for l in text().splitlines() if l.startswith("frame "))


def wait_frames(n, timeout=900):
    start, t0 = frames(), time.time()
    while frames() < start + n and app.poll() is None and time.time() - t0 < timeout:
        time.sleep(0.5)


def xdo(*args):
    subprocess.run(["xdotool", *map(str, args)], env=env, check=True)


try:
    t0 = time.time()
    while "ready" not in text() and app.poll() is None and time.time() - t0 < 1800:
        time.sleep(1)
    layout = {l.split()[1]: list(map(float, l.split()[2:6]))
              for l in text().splitlines() if l.startswith("layout ")}

    def click(name):
        x0, y0, x1, y1 = layout[name]
        xdo("mousemove", int((x0 + x1) / 2), int((y0 + y1) / 2))
        wait_frames(1)
        xdo("mousedown", 1)
        wait_frames(1)
        xdo("mouseup", 1)
        wait_frames(1)

    for step in ("space", "2", "png", "video", "wait", "video", "r", "Escape"):
        if step == "png":
            click("button.save_png")
        elif step == "video":
            click("button.video")
        elif step == "wait":
            wait_frames(3)
        else:
            xdo("key", step)
            wait_frames(2)
    app.wait(1800)
finally:
    if app.poll() is None:
        app.kill()
    xvfb.terminate()
    xvfb.wait()
print("explorer session: exit", app.returncode, "frames", frames())
sys.exit(app.returncode)
