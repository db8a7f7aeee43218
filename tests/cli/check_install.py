"""The installed program: `cmake --install BUILD --prefix P` into a temporary prefix, then from a
folder outside the source and build trees: P/bin/buoyscope simulate (a shipped scenario from
P/share/buoyscope), render, ch2-map (its default scenario found beside the program, no path
compiled in), sweep --dry-run of a shipped sweep and plot (the shipped plot script), and
`import buoyscope` with
P/lib/python3/dist-packages on the path (the module comes from P). Then `cpack -G DEB`: the
package holds the same tree under /usr and depends on the shared libraries' packages
(dpkg-shlibdeps) and on python3-numpy and python3-matplotlib.
Usage: check_install.py BUILD_DIR OUT_DIR."""
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from checklib import Checks  # noqa: E402

build, out = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
prefix, work = out + "/prefix", out + "/work"
os.makedirs(work)
checks = Checks("check_install", verbose=True)
check = checks.check


def run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, cwd=work, **kw)
    if r.returncode != 0:
        print(r.stdout[-2000:], r.stderr[-2000:])
    return r


env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "BUOYSCOPE_DATA_DIR")}
r = run(["cmake", "--install", build, "--prefix", prefix])
check(r.returncode == 0, "cmake --install into a temporary prefix")
exe = prefix + "/bin/buoyscope"
share = prefix + "/share/buoyscope"
py = prefix + "/lib/python3/dist-packages"
for f in (exe, share + "/scenarios/default.toml", share + "/scenarios/prescribed-ch2.toml",
          share + "/scripts/plot_run.py", share + "/scripts/panel_default.py",
          share + "/shaders/water.frag", share + "/sweeps/case3-frequency.toml",
          share + "/data/hulme-1982-hemisphere-heave.csv",
          share + "/scripts/report_dissertation.py", share + "/scripts/report/__init__.py",
          share + "/scripts/report/stated.py", share + "/scripts/report/cli.py"):
    check(os.path.exists(f), f"installed {os.path.relpath(f, prefix)}")
mods = [f for f in os.listdir(py) if f.startswith("buoyscope") and f.endswith(".so")] \
    if os.path.isdir(py) else []
check(len(mods) == 1, f"Python module in lib/python3/dist-packages: {mods}")
caches = [d for d, _, _ in os.walk(share) if os.path.basename(d) == "__pycache__"]
check(not caches, f"no __pycache__ installed: {caches}")

r = run([exe, "simulate", share + "/scenarios/default.toml", "--out", work + "/run",
         "--duration", "2", "--progress", "none"], env=env)
check(r.returncode == 0 and os.path.exists(work + "/run/summary.json"), "installed simulate")
r = run([exe, "render", share + "/scenarios/default.toml", "--out", work + "/render",
         "--duration", "0.1", "--no-video", "--png-every", "1", "--width", "160", "--height",
         "90"], env=env)
check(r.returncode == 0 and os.path.exists(work + "/render/frame_000000.png"), "installed render")
r = run([exe, "ch2-map", "--out", work + "/ch2", "--lags-deg", "0:0:1", "--freqs-hz",
         "0.9:0.9:0.1", "--periods", "2", "--steps-per-period", "50", "--bif-freqs-hz",
         "0.9:0.9:0.1", "--bif-angles", "1.5", "--bif-periods", "3", "--bif-transient", "1"],
        env=env)
check(r.returncode == 0 and os.path.exists(work + "/ch2/power_map.csv"),
      "installed ch2-map finds its default scenario beside the program")
r = run([exe, "sweep", share + "/sweeps/case3-frequency.toml", "--out", work + "/sweep",
         "--dry-run"], env=env)
check(r.returncode == 0 and "c0007" in r.stdout and not os.path.exists(work + "/sweep/sweep.csv"),
      "installed sweep file (its base scenario relative to it) lists its 8 cases")
r = run([exe, "plot", work + "/run"], env=env)
check(r.returncode == 0 and os.path.exists(work + "/run/plots/motions.png"),
      "installed plot finds its script")
# The report's package imports under the installed program (a wrong --sections is refused after
# every module is loaded) and its table of stated numbers under plain python3 (drift_figure.py).
r = run([exe, "script", share + "/scripts/report_dissertation.py", "--out", work + "/report",
         "--sections", "s9"], env=env)
check(r.returncode == 2 and "s9 not a section" in r.stderr and "Traceback" not in r.stderr,
      f"installed report script loads its package: exit {r.returncode} {r.stderr[-300:]}")
r = run(["/usr/bin/python3", share + "/scripts/drift_figure.py"], env=env)
check(r.returncode == 1 and "usage:" in r.stderr and "Traceback" not in r.stderr,
      f"installed drift_figure.py imports report/stated.py: exit {r.returncode} {r.stderr[-300:]}")
r = run(["/usr/bin/python3", "-c", "import buoyscope, sys; print(buoyscope.__file__); "
         "print(buoyscope.Simulation(sys.argv[1]).run(1.0)['duration_s'])",
         share + "/scenarios/default.toml"], env=dict(env, PYTHONPATH=py))
lines = r.stdout.split()
check(r.returncode == 0 and lines and lines[0].startswith(py) and lines[-1] == "1",
      f"import buoyscope from the prefix: {lines[:1]}")
# Moved elsewhere, the installed tree still finds its files (nothing absolute in it).
moved = out + "/moved"
shutil.copytree(prefix, moved, symlinks=True)
r = run([moved + "/bin/buoyscope", "ch2-map", "--out", work + "/ch2b", "--lags-deg", "0:0:1",
         "--freqs-hz", "0.9:0.9:0.1", "--periods", "2", "--steps-per-period", "50",
         "--bif-freqs-hz", "0.9:0.9:0.1", "--bif-angles", "1.5", "--bif-periods", "3",
         "--bif-transient", "1"], env=env)
check(r.returncode == 0, "a moved prefix still works")

# The Debian package.
pkg = out + "/pkg"
# cpack is a system program: it must not inherit a sanitizer runtime that the python3 wrapper of
# scripts/sanitize preloads (under it cpack's compression threads hung).
system_env = {k: v for k, v in os.environ.items() if k != "LD_PRELOAD"}
r = run(["cpack", "-G", "DEB", "--config", build + "/CPackConfig.cmake", "-B", pkg],
        env=system_env)
debs = [f for f in os.listdir(pkg) if f.endswith(".deb")] if os.path.isdir(pkg) else []
check(r.returncode == 0 and len(debs) == 1, f"cpack -G DEB: {debs}")
if debs:
    deb = pkg + "/" + debs[0]
    info = run(["dpkg-deb", "-f", deb, "Depends"]).stdout
    print("Depends:", info.strip())
    for dep in ("libosmesa6", "libglfw3", "libassimp5", "libpython3.11", "libavcodec",
                "libpng16-16", "libopenblas", "libhdf5", "python3-numpy", "python3-matplotlib"):
        check(dep in info, f"depends on {dep}")
    files = run(["dpkg-deb", "-c", deb]).stdout
    for f in ("./usr/bin/buoyscope", "./usr/share/buoyscope/scenarios/default.toml",
              "./usr/share/buoyscope/scripts/plot_run.py", "./usr/share/buoyscope/sweeps/ch2-map.toml",
              "./usr/lib/python3/dist-packages/buoyscope"):
        check(f in files, f"package has {f}")

checks.finish()
