"""The examples as tests (ctest label `examples`): runs one example at its short setting
(BUOYSCOPE_EXAMPLE_SHORT=1, the program given) into WORK_DIR and checks the files it writes:
present, of the right kind and size, and with plausible contents.
    check_examples.py NAME BUOYSCOPE SOURCE_DIR WORK_DIR
NAME is an example's file name without its suffix (01-render-video, 02-panel-capture, ...)."""
import csv
import json
import math
import os
import shutil
import struct
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

import numpy as np

name, exe, src, work = sys.argv[1:5]
sys.path.insert(0, os.path.join(src, "tests", "common"))
from checklib import Checks  # noqa: E402

checks = Checks(f"examples.{name}", verbose=True)
check = checks.check
shutil.rmtree(work, ignore_errors=True)
os.makedirs(os.path.dirname(os.path.abspath(work)), exist_ok=True)


def run_example():
    """Run the example as a user would (a shell script with bash, a Python one through
    `buoyscope script`), short; its output goes to the test log."""
    script = os.path.join(src, "examples", name + (".py" if os.path.exists(
        os.path.join(src, "examples", name + ".py")) else ".sh"))
    cmd = ([exe, "script", script, work] if script.endswith(".py") else ["bash", script, work])
    env = dict(os.environ, BUOYSCOPE_EXAMPLE_SHORT="1", BUOYSCOPE=exe)
    t0 = time.monotonic()
    r = subprocess.run(cmd, env=env, capture_output=True, text=True)
    print(r.stdout + r.stderr)
    print(f"{name}: ran in {time.monotonic() - t0:.1f} s, exit {r.returncode}")
    if not check(r.returncode == 0, f"{os.path.basename(script)} exits 0 (got {r.returncode})"):
        checks.finish()


def path(*parts):
    return os.path.join(work, *parts)


def nonempty(p, min_bytes=1):
    ok = os.path.isfile(p) and os.path.getsize(p) >= min_bytes
    check(ok, f"{os.path.relpath(p, work)} exists, >= {min_bytes} bytes"
          + (f" ({os.path.getsize(p)})" if os.path.isfile(p) else " (missing)"))
    return ok


def png_size(p):
    """(width, height) from the PNG header, None when not a PNG."""
    with open(p, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        return None
    return struct.unpack(">II", head[16:24])


def check_png(p, size=None, min_bytes=2000):
    if not nonempty(p, min_bytes):
        return
    got = png_size(p)
    check(got is not None, f"{os.path.basename(p)} is a PNG")
    if size and got:
        check(tuple(got) == tuple(size), f"{os.path.basename(p)} is {size[0]}x{size[1]} (got {got})")


def check_mp4(p, frames=None, size=None):
    if not nonempty(p, 10000):
        return
    with open(p, "rb") as f:
        check(f.read(8)[4:8] == b"ftyp", f"{os.path.basename(p)} starts with an MP4 ftyp box")
    if shutil.which("ffprobe") and (frames or size):
        r = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                            "-show_entries", "stream=codec_name,width,height,nb_read_frames",
                            "-of", "json", p], capture_output=True, text=True)
        s = json.loads(r.stdout or "{}").get("streams", [{}])[0]
        check(s.get("codec_name") == "h264", f"{os.path.basename(p)}: H.264 ({s.get('codec_name')})")
        if frames:
            check(int(s.get("nb_read_frames", -1)) == frames,
                  f"{os.path.basename(p)}: {frames} frames (got {s.get('nb_read_frames')})")
        if size:
            check((s.get("width"), s.get("height")) == tuple(size),
                  f"{os.path.basename(p)}: {size[0]}x{size[1]} (got {s.get('width')}x{s.get('height')})")


def summary(*parts):
    p = path(*parts, "summary.json")
    if not nonempty(p):
        return {}
    return json.load(open(p))


def finite_positive(x):
    return isinstance(x, (int, float)) and math.isfinite(x) and x > 0


def rgb(p):
    import matplotlib.image as mpimg
    return (mpimg.imread(p)[:, :, :3] * 255.0).astype(float)


# ----------------------------------------------------------------------------------------------
def render_video():
    # 4 s at 30 frames/s: frames 0 ... 120, a PNG every 30th.
    check_mp4(path("direct", "video.mp4"), frames=121, size=(640, 360))
    pngs = [path("direct", f"frame_{k:06d}.png") for k in range(0, 121, 30)]
    for p in pngs:
        check_png(p, (640, 360))
    if all(os.path.isfile(p) for p in pngs):
        diff = np.abs(rgb(pngs[0]) - rgb(pngs[-1])).mean()
        check(diff > 1.0, f"the frames at t = 0 and 4 s differ (mean |difference| {diff:.2f})")
    nonempty(path("direct", "render.manifest"))
    nonempty(path("run", "frames.bsrec"), 100000)
    check_mp4(path("side", "side.mp4"), frames=121, size=(640, 360))
    res = path("side", "render.resolved.toml")
    if nonempty(res):
        check('preset = "side"' in open(res).read(), "the re-render used the side camera")


def panel_capture():
    files = ["before.png", "before_scene.png", "after.png"]
    for f in files:
        check_png(path(f), (1280, 720), 50000)
    if all(os.path.isfile(path(f)) for f in files):
        a, b = rgb(path("before.png")), rgb(path("before_scene.png"))
        panel = np.abs(a[:, :300] - b[:, :300]).mean()   # the panel's column at the left
        scene = np.abs(a[450:, 500:900] - b[450:, 500:900]).mean()  # the scene below the plots
        check(panel > 10.0,
              f"before.png has the panel drawn over the scene (left strip differs by {panel:.1f})")
        check(scene < 1.0, f"the scene itself is the same with and without the panel ({scene:.2f})")
    if nonempty(path("captures.json")):
        c = json.load(open(path("captures.json")))
        caps = {x["file"]: x for x in c["captures"]}
        check(set(caps) == set(files), f"captures.json lists the three frames ({sorted(caps)})")
        check(c["controls"] == ["waves.frequency_hz", "waves.amplitude", "pto.torque",
                                "pendulum.initial_angle"], f"the declared controls: {c['controls']}")
        if set(caps) == set(files):
            before, after = caps["before.png"], caps["after.png"]
            check(abs(before["torque_n_m"] - 0.17) < 1e-12 and abs(after["torque_n_m"] - 0.10) < 1e-12,
                  f"torque 0.17 N m before, 0.10 after ({before['torque_n_m']}, {after['torque_n_m']})")
            check(after["change"]["rule"] == "live",
                  f"the torque change is live ({after['change']['rule']})")
            check(abs(before["time_s"] - 6) < 1e-9 and abs(after["time_s"] - 10) < 1e-9,
                  f"frames at 6 and 10 s ({before['time_s']}, {after['time_s']})")
            check(finite_positive(before["mean_power_w"]) and finite_positive(after["mean_power_w"]),
                  f"the panel's mean power is positive ({before['mean_power_w']}, {after['mean_power_w']})")


def sweep_and_plot():
    nonempty(path("torque-frequency.toml"))
    table = path("sweep", "sweep.csv")
    if nonempty(table):
        rows = list(csv.DictReader(open(table)))
        check(len(rows) == 6, f"sweep.csv has 6 cases ({len(rows)})")
        check(all(r["status"] == "done" for r in rows), f"every case done ({[r['status'] for r in rows]})")
        combos = {(float(r["pto.torque"]), float(r["waves.frequency_hz"])) for r in rows}
        check(combos == {(t, f) for t in (0.08, 0.17, 0.30) for f in (0.8, 0.9)},
              f"the grid of 3 torques x 2 frequencies ({sorted(combos)})")
        powers = [float(r["mean_power_w"]) for r in rows]
        check(all(finite_positive(p) for p in powers), f"mean power > 0 in every case ({powers})")
        check(len({round(p, 9) for p in powers}) == len(powers), "the cases differ in mean power")
        for r in rows:
            nonempty(path("sweep", "cases", r["case"], "summary.json"))
    nonempty(path("sweep", "sweep.h5"), 1000)
    check_png(path("sweep", "plots", "sweep.png"), min_bytes=20000)
    nonempty(path("sweep", "plots", "sweep.pdf"), 5000)


def irregular_sea():
    table = path("power.csv")
    if nonempty(table):
        rows = {r["run"]: r for r in csv.DictReader(open(table))}
        check(sorted(rows) == ["regular", "seed-1", "seed-2"], f"power.csv rows {sorted(rows)}")
        for run, r in rows.items():
            check(finite_positive(float(r["mean_power_w"]))
                  and finite_positive(float(r["capture_width_ratio"])),
                  f"{run}: mean power {r['mean_power_w']} W and capture width ratio > 0")
        if "seed-1" in rows and "seed-2" in rows:
            check(rows["seed-1"]["mean_power_w"] != rows["seed-2"]["mean_power_w"],
                  "the two seeds are different seas (different mean power)")
    for seed in (1, 2):
        s = summary(f"seed-{seed}")
        sea = s.get("sea_state") or {}
        check(sea.get("type") == "jonswap" and sea.get("seed") == seed and sea.get("components") == 20,
              f"seed-{seed}: a 20-component JONSWAP sea of seed {seed} ({sea.get('type')}, "
              f"{sea.get('seed')}, {sea.get('components')})")
        check(abs(sea.get("hs_m", 0) / 0.064 - 1) < 0.05,
              f"seed-{seed}: Hs {sea.get('hs_m')} m near the 0.064 m asked")
        comps = path(f"seed-{seed}", "wave_components.csv")
        if nonempty(comps):
            lines = [ln for ln in open(comps) if ln.strip() and not ln.startswith("#")]
            check(len(lines) == 21,
                  f"seed-{seed}: wave_components.csv has a header and 20 rows ({len(lines)})")
    check(summary("regular").get("sea_state") is None, "the regular run has no sea_state")
    for fig in ("motions", "surge", "pendulum", "pto", "waves", "energy"):
        check_png(path("seed-1", "plots", fig + ".png"), min_bytes=20000)


def paraview_export():
    pvd = path("run", "vtk", "run.pvd")
    if nonempty(pvd):
        sets = [(float(d.get("timestep")), d.get("name"), d.get("file"))
                for d in ET.parse(pvd).getroot().iter("DataSet")]
        times = sorted({t for t, _, _ in sets})
        check(times == [0.5 * k for k in range(9)], f"run.pvd: times 0, 0.5, ... 4 s ({times})")
        check(sorted({n for _, n, _ in sets}) == ["hull", "pendulum", "surface", "wetted"],
              f"run.pvd: the pieces hull, wetted, pendulum, surface ({sorted({n for _, n, _ in sets})})")
        check(len(sets) == 36, f"run.pvd: 4 pieces x 9 times ({len(sets)})")
        missing = [f for _, _, f in sets if not (os.path.isfile(path("run", "vtk", f))
                                                and os.path.getsize(path("run", "vtk", f)) > 200)]
        check(not missing, f"every file of run.pvd is there and not empty (missing: {missing[:4]})")
        try:
            import vtk
            from vtk.util.numpy_support import vtk_to_numpy
        except ImportError:
            vtk = None
            print("note: no python3-vtk9: the .vtp files are not read back")
        if vtk is not None and not missing:
            last = {n: f for t, n, f in sets if t == times[-1]}
            polys = {}
            for n, f in last.items():
                r = vtk.vtkXMLPolyDataReader()
                r.SetFileName(path("run", "vtk", f))
                r.Update()
                polys[n] = r.GetOutput()
                check(r.GetErrorCode() == 0 and polys[n].GetNumberOfPoints() > 0,
                      f"{f} reads with VTK ({polys[n].GetNumberOfPoints()} points)")
            elev = polys["surface"].GetPointData().GetArray("elevation")
            if check(elev is not None, "the surface has an `elevation` array"):
                e = np.abs(vtk_to_numpy(elev)).max()
                check(0.02 < e < 0.05,
                      f"the surface's largest |elevation| {e:.4f} m is about the 3.2 cm wave")
            pres = polys["wetted"].GetCellData().GetArray("pressure")
            if pres is None:
                pres = polys["wetted"].GetPointData().GetArray("pressure")
            if check(pres is not None, "the wetted panels have a `pressure` array"):
                p = vtk_to_numpy(pres)
                check(p.max() > 1000.0, f"hydrostatic pressure on the wetted panels (max {p.max():.0f} Pa)")
    gltf = path("run", "export", "t3.gltf")
    if nonempty(gltf):
        g = json.load(open(gltf))
        names = sorted(m.get("name") for m in g.get("meshes", []))
        check(names == sorted(["hull", "wetted", "pendulum_arm", "pendulum_bob", "free_surface"]),
              f"t3.gltf has the five named meshes ({names})")
        for b in g.get("buffers", []):
            bin_path = path("run", "export", b["uri"])
            check(os.path.isfile(bin_path) and os.path.getsize(bin_path) == b["byteLength"],
                  f"{b['uri']} holds the {b['byteLength']} bytes the glTF names")
    has_vtk = subprocess.run(["/usr/bin/python3", "-c", "import vtk"], capture_output=True).returncode == 0
    if shutil.which("xvfb-run") and has_vtk:
        check_png(path("paraview-style.png"), (1280, 720), 50000)
    else:
        print("note: no xvfb-run or python3-vtk9: the ParaView-style picture is not made")


def bem_database_cummins():
    db = path("hull.h5")
    if not nonempty(db, 10000):
        return
    check(not os.path.exists(db + ".parts"), "hull.h5.parts/ removed once hull.h5 is written")
    r = subprocess.run([exe, "database", db], capture_output=True, text=True)
    s = subprocess.run([exe, "database", os.path.join(src, "assets/databases/case3-hull.h5")],
                       capture_output=True, text=True)
    if not check(r.returncode == 0 and s.returncode == 0, "`buoyscope database` reads both files"):
        return
    own, ref = json.loads(r.stdout), json.loads(s.stdout)
    w = np.array(own["omega_rad_s"])
    check(w.tolist() == [5.0, 6.5], f"the database's frequencies 5, 6.5 rad/s ({w.tolist()})")
    check(own["irf_back_transform_error"] < 0.05,
          f"K(t) back to B(w) within 5 % ({100 * own['irf_back_transform_error']:.2f} %)")
    check(abs(own["displaced_volume_m3"] / ref["displaced_volume_m3"] - 1) < 1e-6,
          f"the same hull as the shipped database (volume {own['displaced_volume_m3']:.6f} m^3)")
    om = np.array(ref["omega_rad_s"])

    def at_w(db, get):
        return np.array([get(db, i) for i in range(len(db["omega_rad_s"]))])

    parts = {"A33": lambda d, i: d["added_mass"][i][2][2], "B33": lambda d, i: d["damping"][i][2][2],
             "A11": lambda d, i: d["added_mass"][i][0][0], "B11": lambda d, i: d["damping"][i][0][0],
             "|X3|": lambda d, i: abs(complex(d["excitation_re"][0][i][2], d["excitation_im"][0][i][2]))}
    for key, get in parts.items():
        mine, shipped = at_w(own, get), np.interp(w, om, at_w(ref, get))
        err = np.abs(mine / shipped - 1).max()
        check(err < 0.15, f"{key} of the coarse database within 15 % of the shipped one "
              f"({np.round(mine, 2).tolist()} against {np.round(shipped, 2).tolist()}, {100 * err:.1f} %)")
    runs = {}
    for run in ("own-db", "shipped-db"):
        runs[run] = summary(run)
        check(runs[run].get("hydro_model") == "cummins", f"{run}: hydro model cummins")
        check(finite_positive(runs[run].get("mean_power_w")),
              f"{run}: mean power {runs[run].get('mean_power_w')} W > 0")
    res = path("own-db", "scenario.resolved.toml")
    if nonempty(res):
        check(db in open(res).read(), "own-db ran from hull.h5 (its resolved scenario names it)")
    if runs["own-db"] and runs["shipped-db"]:
        h, h0 = runs["own-db"]["heave_amplitude_m"], runs["shipped-db"]["heave_amplitude_m"]
        check(abs(h / h0 - 1) < 0.4,
              f"heave amplitude {h:.4f} m within 40 % of the shipped database's {h0:.4f} m")
    if nonempty(path("compare.json")):
        c = json.load(open(path("compare.json")))
        check(c["omega_rad_s"] == [5.0, 6.5] and set(c["runs"]) == {"own-db", "shipped-db"},
              "compare.json has the frequencies and both runs")


EXAMPLES = {"01-render-video": render_video, "02-panel-capture": panel_capture,
            "03-sweep-and-plot": sweep_and_plot, "04-irregular-sea": irregular_sea,
            "05-paraview-export": paraview_export, "06-bem-database-cummins": bem_database_cummins}
if name not in EXAMPLES:
    raise SystemExit(f"check_examples.py: unknown example {name!r}; examples: {', '.join(EXAMPLES)}")
run_example()
EXAMPLES[name]()
checks.finish()
