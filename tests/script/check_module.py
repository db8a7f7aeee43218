"""Pytest-free check of the buoyscope Python module (run by ctest with /usr/bin/python3 and
PYTHONPATH=build/python). Independent references: the time grid k / rate, Euler angles
recomputed from the quaternion, the absorbed energy as the integral of the sampled PTO power
(trapezoid rule at 2 kHz), and the TOML round trip of every parameter."""
import math
import os
import sys
import types

import numpy as np

import buoyscope as bs

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from checklib import Checks  # noqa: E402

ROOT = sys.argv[1]
checks = Checks("check_module")
check = checks.check


def raises(fn, needle):
    try:
        fn()
    except bs.InputError as e:
        check(needle in str(e), f"message {str(e)!r} lacks {needle!r}")
        return
    check(False, f"no InputError (expected {needle!r})")


scenario = ROOT + "/assets/scenarios/default.toml"

# Scenarios: same table, same validation, messages carried by the exception.
sc = bs.Scenario(scenario, set=["pto.torque=0.12"])
check(sc["pto.torque"] == 0.12 and sc.origin("pto.torque").startswith("--set"), "--set override")
check(sc["waves.frequency_hz"] == 0.9, "scenario value")
raises(lambda: sc.set("pto.torque", -1.0), "[0, 1000000] N m")
raises(lambda: sc.set("pto.torqe", 1.0), "did you mean 'pto.torque'")
raises(lambda: sc.set("hydro.model", "magic"), "prescribed")
raises(lambda: sc.set("pendulum.enabled", 1), "pendulum.enabled")
raises(lambda: bs.Scenario(ROOT + "/no/such.toml"), "cannot open")
check(issubclass(bs.InputError, ValueError), "InputError is a ValueError")
again = bs.Scenario.from_toml(sc.to_toml(), "round-trip")
check(all(again[k] == sc[k] for k in sc.keys()), "to_toml/from_toml round trip")
bare = sc.to_toml(False)
check("#" not in bare and "#" in sc.to_toml(), "to_toml(False) leaves out the comments")
check(bs.Scenario.from_toml(bare, "values").to_toml(False) == bare, "to_toml(False) round trip")
check(len(bs.parameters()) == len(sc.keys()) and len(sc.keys()) > 40, "parameter table")
sc["initial.euler_deg"] = np.array([0.0, 5.0, 0.0])
check(sc["initial.euler_deg"] == [0.0, 5.0, 0.0], "vector from numpy")

# Simulation: time grid, quaternion/Euler consistency, energy = integral of power.
sim = bs.Simulation(scenario, set=["output.rate_hz=2000"])
sim.advance_to(4.0)
ts = sim.timeseries()
n = len(ts["t"])
check(n == 8001, f"sample count {n}")
check(np.all(ts["t"] == np.arange(n) / 2000.0), "samples at exact k / rate")
q = np.stack([ts["qw"], ts["qx"], ts["qy"], ts["qz"]])
check(np.max(np.abs(np.sum(q * q, axis=0) - 1)) < 1e-12, "unit quaternions")
w, x, y, z = q
pitch = np.arcsin(np.clip(2 * (w * y - z * x), -1, 1))
check(np.max(np.abs(pitch - ts["pitch"])) < 1e-12, "pitch from quaternion")
energy = np.concatenate([[0], np.cumsum(0.5 * (ts["pto_power"][1:] + ts["pto_power"][:-1]) / 2000)])
err = np.max(np.abs(energy - ts["energy_absorbed"]))
check(ts["energy_absorbed"][-1] > 0 and err < 2e-3 * ts["energy_absorbed"][-1],
      f"energy vs integrated power: {err}")
st = sim.state()
check(st["clutch"] in ("free", "locked", "slipping") and st["t"] == sim.time, "state dict")
check(abs(sim.time - 4.0) < sim.dt, "advance_to reaches t")

# step(): one solver step each.
s2 = bs.Simulation(scenario)
s2.step(7)
check(abs(s2.time - 7 * s2.dt) < 1e-12, "step(n)")

# Apply rules.
check(bs.apply_mode("pto.torque") == "live" and bs.apply_mode("waves.amplitude") == "reset",
      "apply modes")
g = sim.generation
check(sim.set("pto.torque", 0.1) == "live" and sim.time > 3.9, "live change keeps time")
check(sim.set("waves.frequency_hz", 0.8) == "reset" and sim.time == 0 and sim.generation == g + 1,
      "reset change restarts")
check(len(sim.timeseries()["t"]) == 0, "reset clears the samples")
check([c["apply"] for c in sim.changes] == ["live", "reset"], "change log")

# Summary equals a fresh run's when run() goes straight to the end.
summary = bs.Simulation(scenario).run(12.0)
check(summary["window_ends"] == "exact" and summary["mean_power_w"] > 0, "summary")

# Panel declarations.
p = bs.Panel()
p.section("Waves")
p.slider("waves.frequency_hz", label="f", unit="Hz", min=0.5, max=1.5, step=0.01, value=0.7)
p.section("Pendulum")
p.slider("pendulum.initial_angle", unit="deg", min=-90, max=90, step=1)
p.checkbox("pendulum.enabled", value=True)
p.combo("pto.type", choices=["hysteresis", "linear"])
raises(lambda: p.slider("nope.key", min=0, max=1), "unknown parameter")
raises(lambda: p.slider("pto.torque", min=2, max=1), "greater than max")
raises(lambda: p.slider("pto.torque", min=-1, max=1), "outside the parameter's declared range")
raises(lambda: p.slider("waves.frequency_hz", min=0.1, max=1), "already has a control")
raises(lambda: p.combo("hydro.model", choices=["warp"]), "'warp'")
check([c["section"] for c in p.controls()] == ["Waves", "Pendulum", "Pendulum", "Pendulum"],
      "sections")
s3 = bs.Simulation(scenario)
p.apply(s3)
check(s3.get("waves.frequency_hz") == 0.7, "initial values applied")
p.set(s3, "pendulum.initial_angle", 30)
check(abs(s3.get("pendulum.initial_angle") - math.pi / 6) < 1e-15, "deg -> rad")
check(abs(p.get(s3, "pendulum.initial_angle") - 30) < 1e-12, "rad -> deg")
raises(lambda: p.set(s3, "pendulum.initial_angle", 120), "slider range")
raises(lambda: p.set(s3, "pto.torque", 0.1), "no control")
# The shipped panel script, run on a fresh Panel, declares exactly the C++ default panel.
shipped = types.SimpleNamespace(panel=bs.Panel())
with open(os.path.join(ROOT, "assets", "scripts", "panel_default.py")) as f:
    exec(f.read(), {"bs": shipped})
check(shipped.panel.controls() == bs.default_panel().controls() and
      shipped.panel.sections() == bs.default_panel().sections(), "default panel = shipped script")
raises(lambda: bs.on_key("space", lambda s: None), "used by the explorer")
for k in ("i", "o", "m"):  # the recorded-run range and export keys
    raises(lambda: bs.on_key(k, lambda s: None), "used by the explorer")
raises(lambda: bs.on_key("ctrl+x", lambda s: None), "letter")
bs.on_key("p", lambda s: None, help="print")
check(bs.explorer() is None, "no explorer headless")

# Rendering (when built with the renderer).
if bs.can_render:
    import shutil
    import subprocess
    import tempfile

    r = bs.Simulation(scenario)
    a = r.render(t=1.0, width=320, height=180, hud=False)
    check(a.shape == (180, 320, 3) and a.dtype == np.uint8 and r.time >= 1.0 - 1e-9, "render(t) array")
    a2 = r.render(t=1.0, width=960, height=540, hud=False)
    b = r.render(t=1.0, width=960, height=540, panel=True)
    # The panel's windows cover the left (370 px) and top-right (330 px) parts; the scene
    # between them is untouched.
    check(np.array_equal(a2[:, 400:600], b[:, 400:600]) and
          not np.array_equal(a2[:, :300], b[:, :300]), "panel drawn over the scene's sides only")
    raises(lambda: r.render(t=0.2), "before the last solver step")
    raises(lambda: r.render(camera={"azimuth": 3}), "unknown key")
    raises(lambda: r.render(camera="fisheye"), "fisheye")
    side = r.render(t=1.0, width=320, height=180, hud=False, camera="side")
    orbit = r.render(t=1.0, width=320, height=180, hud=False,
                     camera=dict(bs.camera_preset("side"), preset="orbit"))
    check(np.array_equal(side, orbit), "orbit camera with the side preset's values = side")
    with tempfile.TemporaryDirectory() as tmp:
        with bs.VideoWriter(tmp + "/v.mp4", 320, 180, fps=10) as v:
            for k in range(12):
                v.add(r.render(t=1.0 + k / 10, width=320, height=180))
        check(v.frames == 12, "video frames")
        if shutil.which("ffprobe"):
            n = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                                "-show_entries", "stream=nb_read_frames,width,height", "-of",
                                "csv=p=0", tmp + "/v.mp4"], capture_output=True, text=True)
            check(n.stdout.strip() == "320,180,12", f"ffprobe: {n.stdout.strip()}")
        bs.write_png(tmp + "/a.png", a)
        check(np.array_equal(bs.read_png(tmp + "/a.png"), a), "PNG round trip")
        raises(lambda: bs.VideoWriter(tmp + "/odd.mp4", 321, 180), "even")

checks.finish()
