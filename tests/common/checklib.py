"""What the Python checks of the test suite share: a list of failed checks that ends the script
with the closing line ctest's log shows ("N passed, M failed"), and running the program with its
output captured. Import it with
    sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))"""
import subprocess
import sys


class Checks:
    def __init__(self):
        self.failures = []
        self.count = 0

    def check(self, cond, what):
        """Record one check; a failed one is printed at once and counted."""
        self.count += 1
        if not cond:
            self.failures.append(what)
            print("FAIL:", what, flush=True)

    def finish(self):
        """Print the closing line and exit 1 when anything failed."""
        print(f"{self.count - len(self.failures)} passed, {len(self.failures)} failed")
        sys.exit(1 if self.failures else 0)


def run(exe, *args, allowed=(0,)):
    """Run the program; an exit status outside `allowed` stops the script with its output."""
    r = subprocess.run([exe, *args], capture_output=True, text=True)
    if r.returncode not in allowed:
        print(r.stdout, r.stderr)
        raise SystemExit(f"buoyscope {' '.join(args)} exited {r.returncode}")
    return r
