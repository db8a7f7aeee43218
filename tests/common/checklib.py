"""What the Python checks of the test suite share: a list of failed checks that ends the script
with the closing line ctest's log shows ("NAME: N passed, M failed", then the failed ones again),
and running the program with its output captured. Import it with
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
    from checklib import Checks
    checks = Checks("check_x", verbose=True)
    check = checks.check
    ...
    checks.finish()"""
import subprocess
import sys


class Checks:
    def __init__(self, name=None, verbose=False):
        """name: the closing line's prefix; verbose: print every check ("ok   WHAT" or
        "FAIL WHAT") instead of the failed ones only ("FAIL: WHAT")."""
        self.name = name
        self.verbose = verbose
        self.failures = []
        self.count = 0

    def check(self, cond, what, detail=""):
        """Record one check; a failed one is printed at once (with detail, when given) and
        counted. Returns whether it passed."""
        self.count += 1
        ok = bool(cond)
        if self.verbose:
            print(("ok   " if ok else "FAIL ") + what, flush=True)
        elif not ok:
            print("FAIL:", what, flush=True)
        if not ok:
            self.failures.append(what)
            if detail:
                print(detail, flush=True)
        return ok

    def finish(self):
        """Print the closing line (and the failed checks again) and exit 1 when anything
        failed."""
        prefix = f"{self.name}: " if self.name else ""
        print(f"{prefix}{self.count - len(self.failures)} passed, {len(self.failures)} failed")
        for what in self.failures:
            print("  failed:", what)
        sys.exit(1 if self.failures else 0)


def run(exe, *args, allowed=(0,)):
    """Run the program; an exit status outside `allowed` stops the script with its output."""
    r = subprocess.run([exe, *args], capture_output=True, text=True)
    if r.returncode not in allowed:
        print(r.stdout, r.stderr)
        raise SystemExit(f"buoyscope {' '.join(args)} exited {r.returncode}")
    return r
