"""The shipped example scripts. report_frames.py: two runs give byte-identical PNGs, and each
frame equals the PNG `buoyscope render` writes for the same time and camera (independent
path: the CLI's frame loop). torque_sweep.py: every CSV row equals the summary.json of
`buoyscope simulate --set pto.torque=T --duration D`; the plot PNG exists."""
import csv
import filecmp
import json
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from checklib import Checks  # noqa: E402

exe, root, out = sys.argv[1], sys.argv[2], sys.argv[3]
scripts = root + "/assets/scripts"
scenario = root + "/assets/scenarios/default.toml"
shutil.rmtree(out, ignore_errors=True)
checks = Checks("check_shipped_scripts", verbose=True)
check = checks.check


def run(*args):
    subprocess.run([exe, *args], check=True, stdout=subprocess.DEVNULL)


for d in ("a", "b"):
    run("script", scripts + "/report_frames.py", scenario, "--times", "1.5,3", "--size",
        "320x180", "--out", f"{out}/{d}")
names = sorted(os.listdir(out + "/a"))
check(len(names) == 7 and "contact_sheet.png" in names, f"7 PNGs: {names}")
same = [n for n in names if filecmp.cmp(f"{out}/a/{n}", f"{out}/b/{n}", shallow=False)]
check(same == names, "two runs give byte-identical PNGs")
run("render", scenario, "--no-video", "--no-hud", "--png-every", "1", "--fps", "2", "--start",
    "3", "--duration", "0.25", "--width", "320", "--height", "180", "--camera", "top",
    "--out", out + "/cli")
check(filecmp.cmp(out + "/cli/frame_000006.png", out + "/a/t0003.00_top.png", shallow=False),
      "report frame at t = 3 s (top) equals `buoyscope render` frame 6 at 2 fps")

torques, duration = ["0.1", "0.17"], "12"
run("script", scripts + "/torque_sweep.py", scenario, "--torques", ",".join(torques),
    "--duration", duration, "--out", out + "/sweep")
rows = list(csv.DictReader(open(out + "/sweep/sweep.csv")))
check(len(rows) == 2 and os.path.getsize(out + "/sweep/sweep.png") > 10000, "CSV rows and plot")
for T, row in zip(torques, rows):
    run("simulate", scenario, "--duration", duration, "--set", "pto.torque=" + T, "--out",
        f"{out}/sim{T}")
    s = json.load(open(f"{out}/sim{T}/summary.json"))
    check(row["mean_power_w"] == "%.9g" % s["mean_power_w"] and
          row["capture_width_ratio"] == "%.9g" % s["capture_width_ratio"],
          f"torque {T}: sweep {row['mean_power_w']} W = simulate {s['mean_power_w']:.9g} W")
checks.finish()
