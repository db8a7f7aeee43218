"""`buoyscope explore` without a display: a clear message naming the headless commands, exit
code 2, no crash (no core dump, no "internal error")."""
import os
import subprocess
import sys

exe, root = sys.argv[1], sys.argv[2]
env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
r = subprocess.run([exe, "explore", root + "/assets/scenarios/default.toml"], env=env,
                   capture_output=True, text=True, timeout=60)
print(r.stderr.strip())
ok = (r.returncode == 2 and "no display" in r.stderr and "buoyscope render" in r.stderr
      and "buoyscope script" in r.stderr and "internal error" not in r.stderr)
print("check_no_display:", "ok" if ok else f"FAILED (rc {r.returncode})")
sys.exit(0 if ok else 1)
