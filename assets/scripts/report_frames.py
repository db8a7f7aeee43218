"""Report frames: the scene at given times from three cameras, plus a labelled contact sheet.
   buoyscope script assets/scripts/report_frames.py [SCENARIO] [--times 5,10,20]
        [--cameras three-quarter,side,top] [--size 640x360] [--out captures/report] [--hud]
Frame files: OUT/t{time}_{camera}.png, each showing the state at exactly that time (the same
picture `buoyscope render` gives for that time); OUT/contact_sheet.png lays them out with one
row per time and one column per camera. Output is byte-identical from run to run."""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import buoyscope as bs  # noqa: E402  (pre-imported under `buoyscope script`; plain python too)

here = os.path.dirname(os.path.abspath(__file__))
ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
ap.add_argument("scenario", nargs="?", default=os.path.join(here, "../scenarios/default.toml"))
ap.add_argument("--times", default="5,10,20", help="comma-separated times in seconds")
ap.add_argument("--cameras", default="three-quarter,side,top")
ap.add_argument("--size", default="640x360", help="WxH of each frame")
ap.add_argument("--out", default="captures/report")
ap.add_argument("--set", action="append", default=[], help="parameter override, as --set")
ap.add_argument("--hud", action="store_true", help="draw the overlay (time, wave, torque, power)")
a = ap.parse_args()

if not bs.can_render:
    raise SystemExit("report_frames.py: this buoyscope build has no renderer "
                     "(configured with BUOYSCOPE_BUILD_RENDER=OFF or without OSMesa)")
times = sorted(float(t) for t in a.times.split(","))
cameras = a.cameras.split(",")
for c in cameras:
    if c not in bs.camera_presets():
        ap.error(f"unknown camera {c!r}; presets: {', '.join(bs.camera_presets())}")
w, h = (int(x) for x in a.size.lower().split("x"))
os.makedirs(a.out, exist_ok=True)

sim = bs.Simulation(a.scenario, set=a.set)
frames = {}
for t in times:
    sim.advance_to(t)
    for c in cameras:
        path = os.path.join(a.out, f"t{t:07.2f}_{c}.png")
        frames[t, c] = sim.render(path, t=t, width=w, height=h, camera=c, hud=a.hud)
        print("wrote", path)

fig, axes = plt.subplots(len(times), len(cameras), squeeze=False,
                         figsize=(3.2 * len(cameras), (3.2 * h / w + 0.35) * len(times) + 0.4), dpi=150)
for i, t in enumerate(times):
    for j, c in enumerate(cameras):
        ax = axes[i][j]
        ax.imshow(frames[t, c])
        ax.set_xticks([])
        ax.set_yticks([])
        ax.set_title(f"t = {t:g} s, {c}", fontsize=8)
fig.suptitle(f"{os.path.basename(a.scenario)}: f = {sim.get('waves.frequency_hz'):g} Hz, "
             f"clutch {sim.get('pto.torque'):g} N m", fontsize=9)
fig.tight_layout()
sheet = os.path.join(a.out, "contact_sheet.png")
fig.savefig(sheet, metadata={"Software": None})
print("wrote", sheet)
