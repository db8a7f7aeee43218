"""Run by `buoyscope script`: setting wave frequency, clutch torque and initial angle through
the panel API (after some running, so the reset rules are exercised) must give exactly the run
that `buoyscope simulate --set ...` gives: the same timeseries.csv lines (both formatted %.9g)
and the same summary numbers."""
import json
import os
import subprocess
import sys

import buoyscope as bs

exe, root, out = sys.argv[1], sys.argv[2], sys.argv[3]
scenario = root + "/assets/scenarios/default.toml"
os.makedirs(out, exist_ok=True)

sim = bs.Simulation(scenario)
panel = bs.default_panel()
sim.advance_to(2.0)
assert panel.set(sim, "waves.frequency_hz", 0.8) == "reset"
sim.advance_to(1.0)
assert panel.set(sim, "pendulum.initial_angle", 60) == "reset"  # degrees on the panel
assert panel.set(sim, "pto.torque", 0.12) == "live"  # at t = 0: same as a fresh start
summary = sim.run(12.0)
angle = sim.get("pendulum.initial_angle")

sets = ["waves.frequency_hz=0.8", f"pendulum.initial_angle={angle!r}", "pto.torque=0.12"]
cmd = [exe, "simulate", scenario, "--duration", "12", "--out", out]
for s in sets:
    cmd += ["--set", s]
subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)

with open(out + "/timeseries.csv") as f:
    lines = f.read().splitlines()
cols = lines[0].split(",")
ts = sim.timeseries()
mine = [",".join("%.9g" % (ts[c][i] + 0.0) for c in cols) for i in range(len(ts["t"]))]
bad = [i for i, (a, b) in enumerate(zip(mine, lines[1:])) if a != b]
ok = len(mine) == len(lines) - 1 and not bad
print(f"rows: script {len(mine)}, CLI {len(lines) - 1}; differing rows: {len(bad)}")
if bad:
    print("first difference:\n script", mine[bad[0]], "\n CLI   ", lines[1 + bad[0]])
with open(out + "/summary.json") as f:
    cli = json.load(f)
diff = [k for k in cli if cli[k] != summary.get(k)]
print("summary keys differing:", diff)
sys.exit(0 if ok and not diff else 1)
