"""`buoyscope script` error handling (the exit codes of core/error.hpp): a Python exception
prints the traceback with the file and line and exits 1, files written before it are kept; an
out-of-range parameter (bad input, an InputError) exits 2 with the parameter's message after the
script's file and line (FILE:LINE: error: ...) and no traceback; a buoyscope.ModelError (a model
that cannot go on) exits 3 as `simulate` does (FILE:LINE: model error: ...); sys.exit(N) exits
N; arguments reach sys.argv."""
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from checklib import Checks  # noqa: E402

exe, here = sys.argv[1], os.path.dirname(os.path.abspath(__file__))
checks = Checks("check_script_cli")
check = checks.check


def run(*args):
    return subprocess.run([exe, "script", *args], capture_output=True, text=True)


with tempfile.TemporaryDirectory() as tmp:
    out = os.path.join(tmp, "kept.txt")
    r = run(os.path.join(here, "bad_script.py"), out)
    check(r.returncode == 1, f"exit code {r.returncode}", r.stderr)
    check('bad_script.py", line 6' in r.stderr and "KeyError" in r.stderr, "traceback", r.stderr)
    check(os.path.exists(out), "file written before the error kept")

    p = os.path.join(tmp, "range.py")
    with open(p, "w") as f:
        f.write("sim = bs.Simulation()\n\nsim.set('pto.torque', -2.0)\n")
    r = run(p)
    check(r.returncode == 2 and "range.py:3: error: " in r.stderr and "[0, 1000000]" in r.stderr
          and "Traceback" not in r.stderr, "InputError exit 2", r.stderr)

    p = os.path.join(tmp, "model.py")
    with open(p, "w") as f:
        f.write("x = 1\nraise bs.ModelError('at t = 2 s: diverged; lower solver.dt')\n")
    r = run(p)
    check(r.returncode == 3 and "model.py:2: model error: at t = 2 s: diverged" in r.stderr
          and "Traceback" not in r.stderr, f"ModelError exit 3 (got {r.returncode})", r)

    p = os.path.join(tmp, "exit.py")
    with open(p, "w") as f:
        f.write("import sys\nassert sys.argv[1:] == ['a', 'b'], sys.argv\nsys.exit(7)\n")
    r = run(p, "a", "b")
    check(r.returncode == 7, f"sys.exit code {r.returncode}", r.stderr)

    p = os.path.join(tmp, "syntax.py")
    with open(p, "w") as f:
        f.write("x = 1\ny = (\n")
    r = run(p)
    check(r.returncode == 1 and "SyntaxError" in r.stderr and "syntax.py" in r.stderr, "syntax",
          r.stderr)

    r = run(os.path.join(tmp, "missing.py"))
    check(r.returncode == 2 and "cannot open script" in r.stderr, "missing script", r.stderr)

checks.finish()
