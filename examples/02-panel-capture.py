"""Example 2: a scripted panel capture: frames of the scene with the explorer's panel drawn in,
before and after a change made through the panel, without a window.

    build/buoyscope script examples/02-panel-capture.py [OUT_DIR] [--short]

`buoyscope script` runs this file in its embedded Python with the `buoyscope` module already
imported (as `buoyscope` and `bs`). The script declares its own panel (the controls the
explorer window would show), runs the default scenario headless, moves the clutch-torque
slider at t = 20 s exactly as a user dragging it in the window would, and writes into OUT_DIR
(default captures/examples/panel-capture):
  before.png            the scene at t = 20 s with the panel (before the change)
  before_scene.png      the same moment without the panel (what `buoyscope render` draws)
  after.png             the scene at t = 40 s, the panel showing the new torque
  captures.json         for each frame: time, clutch torque, the panel's mean power over the
                        last whole wave periods and the apply rule of the change ("live")
--short (or BUOYSCOPE_EXAMPLE_SHORT=1, what the test suite uses) takes 1280x720 frames at 6 and
10 s instead of 1600x900 at 20 and 40 s. The same panel opens in the window with
    build/buoyscope explore assets/scenarios/default.toml --script examples/02-panel-capture.py
(in the window only the panel declaration matters: the capture part runs headless only)."""
import argparse
import json
import os

import buoyscope as bs  # already imported under `buoyscope script`; plain python3 works too

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(here)

# --- 1. The panel: sections and controls, each bound to a parameter of the scenario table.
# min/max/step/value are in the control's display unit (unit="deg" shows a radian parameter
# in degrees). A declaration that does not fit its parameter (unknown key, range outside the
# parameter's, slider on a choice) raises bs.InputError naming the problem.
panel = bs.panel
panel.section("Waves")
panel.slider("waves.frequency_hz", label="wave frequency", unit="Hz", min=0.5, max=1.5, step=0.01)
panel.slider("waves.amplitude", label="wave amplitude", unit="cm", min=0.0, max=6.0, step=0.1)
panel.section("Power take-off")
panel.slider("pto.torque", label="clutch torque", unit="N m", min=0.0, max=0.5, step=0.005)
panel.section("Pendulum")
panel.slider("pendulum.initial_angle", label="initial angle", unit="deg",
             min=-180.0, max=180.0, step=1.0)


def main():
    """The headless capture (`buoyscope script`, or plain python3 with build/python on
    PYTHONPATH)."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out", nargs="?",
                    default=os.path.join(root, "captures/examples/panel-capture"))
    ap.add_argument("--short", action="store_true",
                    default=os.environ.get("BUOYSCOPE_EXAMPLE_SHORT") == "1",
                    help="small frames, short run (the test suite's setting)")
    ap.add_argument("--scenario", default=os.path.join(root, "assets/scenarios/default.toml"))
    a = ap.parse_args()
    if not bs.can_render:
        raise SystemExit("02-panel-capture.py: this buoyscope build has no renderer (OSMesa)")
    os.makedirs(a.out, exist_ok=True)

    # --- 2. The settings: the short run still passes the wave ramp (3 periods, 3.3 s at 0.9 Hz).
    # Below 1000 x 600 pixels the panel is drawn compact, its sections folded up.
    width, height = (1280, 720) if a.short else (1600, 900)
    t_change = 6.0 if a.short else 20.0                      # when the slider is moved
    t_after = 10.0 if a.short else 40.0                      # when the second frame is taken
    new_torque = 0.10                                        # N m (the scenario has 0.17)

    # --- 3. The run: the simulation the panel controls.
    sim = bs.Simulation(a.scenario)
    panel.apply(sim)          # the controls' declared initial values (none given here: no change)
    camera = "follow"         # keeps the drifting hull in the frame

    records = []

    def capture(name, with_panel=True, **extra):
        """Render the state at sim.time into OUT/name.png and note what the panel shows."""
        path = os.path.join(a.out, name + ".png")
        sim.render(path, width=width, height=height, camera=camera, hud=False, panel=with_panel)
        live = sim.live_summary()  # the panel's numbers: last whole wave periods since a change
        records.append(dict(file=os.path.basename(path), time_s=sim.time, panel=with_panel,
                            torque_n_m=sim.get("pto.torque"), mean_power_w=live["mean_power_w"],
                            periods=live["periods"], **extra))
        print(f"wrote {path}  (t = {sim.time:g} s, torque {sim.get('pto.torque'):g} N m, "
              f"mean power {live['mean_power_w']:.4g} W over {live['periods']} periods)")

    sim.advance_to(t_change)
    capture("before")
    capture("before_scene", with_panel=False)

    # --- 4. Move the clutch-torque slider. panel.set checks the value against the control's
    # range and applies it by the parameter's rule: the torque is "live" (the run goes on from
    # the current state); a "reset" parameter (wave frequency, initial angle) restarts at t = 0.
    rule = panel.set(sim, "pto.torque", new_torque)
    print(f"pto.torque -> {new_torque} N m at t = {sim.time:g} s: {rule}")

    sim.advance_to(t_after)
    capture("after", change=dict(param="pto.torque", value=new_torque, at_s=t_change, rule=rule))

    with open(os.path.join(a.out, "captures.json"), "w") as f:
        json.dump(dict(scenario=os.path.relpath(a.scenario, root), size=[width, height],
                       camera=camera, controls=[c["param"] for c in panel.controls()],
                       captures=records), f, indent=1)
    print("wrote", os.path.join(a.out, "captures.json"))


# Inside the explorer window (`explore --script`) the window drives the simulation: this file
# only declares the panel there.
if bs.explorer() is None:
    main()
