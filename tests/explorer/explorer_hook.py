"""Explorer script used by check_explorer_xvfb.py: key 'c' writes the explorer's parameters and
time (the state on screen) so the test can render the same state headless; a per-frame
callback counts frames."""
import json
import sys

out = sys.argv[1]
frames = [0]


@bs.on_frame
def count(sim):
    frames[0] += 1


@bs.on_key("c", help="dump state for the test")
def dump(sim):
    sim.params.write(out + "/explorer_params.toml")
    with open(out + "/explorer_state.json", "w") as f:
        json.dump({"t": sim.time, "frames": frames[0], "generation": sim.generation,
                   "frequency": sim.get("waves.frequency_hz"), "changes": sim.changes}, f)


# The default panel, declared explicitly (as assets/scripts/panel_default.py does).
exec(open(sys.argv[2]).read())


@bs.on_key("v", help="side camera through the parameters")
def side(sim):
    sim.set("render.camera.preset", "side")


@bs.on_key("t", help="live clutch-torque change")
def torque(sim):
    sim.set("pto.torque", 0.3)
