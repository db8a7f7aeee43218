"""Ctrl-C (SIGINT) and SIGTERM during `buoyscope script`: the script's long buoyscope call stops
at its next sample with KeyboardInterrupt, the script's own `finally` runs (and sees what was
computed: the simulation time reached and its samples), and the command exits 130 with a line
naming the script's line; a script that catches KeyboardInterrupt itself goes on and exits 0.
    check_script_interrupt.py BUOYSCOPE WORK_DIR"""
import os
import shutil
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from checklib import Checks  # noqa: E402

exe, work = sys.argv[1:3]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
checks = Checks("check_script_interrupt")
check = checks.check

LONG = """import buoyscope, os
sim = buoyscope.Simulation(os.path.join(buoyscope.data_dir(), "scenarios/default.toml"))
print("start", flush=True)
try:
    sim.run(100000.0)
finally:
    print("reached", sim.time, len(sim.timeseries()["t"]), flush=True)
"""
CAUGHT = """import buoyscope, os
sim = buoyscope.Simulation(os.path.join(buoyscope.data_dir(), "scenarios/default.toml"))
print("start", flush=True)
try:
    sim.run(100000.0)
except KeyboardInterrupt:
    print("caught at", sim.time, flush=True)
"""


def interrupted(source, name, sig):
    path = os.path.join(work, name + ".py")
    with open(path, "w") as f:
        f.write(source)
    # The default disposition (a background job of a non-interactive shell would ignore SIGINT).
    p = subprocess.Popen([exe, "script", path], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True, preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    line = p.stdout.readline()  # "start": the run has begun
    time.sleep(0.5)
    p.send_signal(sig)
    out, err = p.communicate(timeout=60)
    return p.returncode, line + out, err


for sig in (signal.SIGINT, signal.SIGTERM):
    rc, out, err = interrupted(LONG, "long", sig)
    check(rc == 130, f"{sig.name}: exit 130 (got {rc})", err)
    reached = [ln.split() for ln in out.splitlines() if ln.startswith("reached")]
    check(len(reached) == 1 and 0 < float(reached[0][1]) < 100000.0 and int(reached[0][2]) > 1,
          f"{sig.name}: the script's finally saw the time reached and its samples", out)
    check("script: interrupted at" in err and "long.py:5" in err,
          f"{sig.name}: the message names the script's line", err)
rc, out, err = interrupted(CAUGHT, "caught", signal.SIGINT)
check(rc == 0 and "caught at" in out, f"a script that catches KeyboardInterrupt goes on (rc {rc})",
      out + err)
checks.finish()
