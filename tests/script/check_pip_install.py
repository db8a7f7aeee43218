"""`pip install --no-build-isolation` of the source tree into a fresh venv (pyproject.toml,
setup.py), as README "Python package" says, reusing this build tree (BUOYSCOPE_CMAKE_BUILD_DIR:
CMake only checks that the module is current), nothing downloaded (--no-index). Then from a
folder outside the source and build trees, with no PYTHONPATH: `import buoyscope` comes from the
venv, has the build tree's module's names, finds its shipped files in the package
(data_dir()) and simulates a shipped scenario from there (summary values finite, the run's
length). The install writes nothing tracked or unignored into the source tree (git status is the
same before and after). The type stubs (mypy's stubgen, Debian's mypy): installed with py.typed,
their names equal the module's (functions, classes, every public class member), and mypy accepts
a correct use and flags a wrong one.
Usage: check_pip_install.py SOURCE_DIR BUILD_DIR OUT_DIR (run with the build tree's Python)."""
import ast
import json
import os
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from checklib import Checks  # noqa: E402

root, build, out = (os.path.abspath(a) for a in sys.argv[1:4])
shutil.rmtree(out, ignore_errors=True)
work = os.path.join(out, "work")  # outside the source tree (the build tree may lie inside it)
os.makedirs(work)
venv = os.path.join(out, "venv")
checks = Checks("check_pip_install", verbose=True)
check = checks.check
started = time.monotonic()
# No module or data from the build tree, no wheel folder: only what pip builds here.
env = {k: v for k, v in os.environ.items()
       if k not in ("PYTHONPATH", "BUOYSCOPE_DATA_DIR", "PIP_FIND_LINKS", "PIP_INDEX_URL",
                    "PIP_EXTRA_INDEX_URL")}


def run(cmd, quiet=False, **kw):
    """The command's result; its output printed when it fails (unless quiet: failing expected)."""
    r = subprocess.run(cmd, capture_output=True, text=True, cwd=kw.pop("cwd", work),
                       env=kw.pop("env", env), **kw)
    if r.returncode != 0 and not quiet:
        print("$ " + " ".join(cmd), r.stdout[-3000:], r.stderr[-3000:], sep="\n")
    return r


def git_status():
    if shutil.which("git") is None or not os.path.exists(os.path.join(root, ".git")):
        return None
    return run(["git", "-C", root, "status", "--porcelain"]).stdout


before = git_status()
r = run([sys.executable, "-m", "venv", "--system-site-packages", venv])
check(r.returncode == 0, "python3 -m venv --system-site-packages")
py = os.path.join(venv, "bin", "python")
r = run([os.path.join(venv, "bin", "pip"), "install", "--no-build-isolation", "--no-deps",
         "--no-index", "-v", root], env=dict(env, BUOYSCOPE_CMAKE_BUILD_DIR=build))
check(r.returncode == 0, "pip install --no-build-isolation --no-deps --no-index SOURCE")
log = r.stdout + r.stderr
check("--target buoyscope_python" in log, "the build ran CMake for the module's target only")
stubs_made = "setup.py: type stubs" in log
print(f"pip install: {time.monotonic() - started:.1f} s", flush=True)
if before is not None:
    after = git_status()
    check(after == before, "the install leaves git status of the source tree as it was",
          f"before:\n{before}\nafter:\n{after}")

# The installed package, from outside both trees.
script = r"""
import json, math, os, sys
import buoyscope as bs
d = bs.data_dir()
sim = bs.Simulation(os.path.join(d, "scenarios", "default.toml"))
s = sim.run(4.0)
ts = sim.timeseries()
print(json.dumps({
    "file": bs.__file__, "data_dir": d, "version": bs.__version__,
    "names": sorted(n for n in dir(bs) if not n.startswith("_")
                    and type(getattr(bs, n)).__name__ != "module"),
    "module_of_Simulation": bs.Simulation.__module__,
    "files": sorted(os.listdir(os.path.dirname(bs.__file__))),
    "duration_s": s["duration_s"], "mean_power_w": s["mean_power_w"],
    "finite": all(math.isfinite(v) for v in s.values() if isinstance(v, float)),
    "floats": sum(isinstance(v, float) for v in s.values()),
    "samples": len(ts["t"]), "energy": float(ts["energy_absorbed"][-1]),
}))
"""
r = run([py, "-c", script])
check(r.returncode == 0, "import buoyscope and a simulation in the venv")
got = json.loads(r.stdout.splitlines()[-1]) if r.returncode == 0 else {}
site = os.path.join(venv, "lib")
pkg = os.path.dirname(got.get("file", ""))
check(got.get("file", "").startswith(site) and got["file"].endswith("buoyscope/__init__.py"),
      f"the package comes from the venv: {got.get('file')}")
check(got.get("data_dir") == os.path.join(pkg, "share", "buoyscope"),
      f"the module finds its shipped files in the package: {got.get('data_dir')}")
for rel in ("scenarios/default.toml", "databases/case3-hull.h5", "sweeps/case3-frequency.toml",
            "scripts/plot_run.py", "shaders/water.frag", "data/hulme-1982-hemisphere-heave.csv"):
    check(os.path.isfile(os.path.join(pkg, "share", "buoyscope", rel)), f"installed {rel}")
check(any(f.startswith("buoyscope.") and f.endswith(".so") for f in got.get("files", [])),
      f"the extension module in the package: {got.get('files')}")
check(got.get("duration_s") == 4 and got.get("samples", 0) > 10 and got.get("energy", 0) > 0,
      f"a 4 s run of the shipped default scenario: {got.get('duration_s')} s, "
      f"{got.get('samples')} samples, {got.get('energy')} J absorbed")
check(got.get("finite") and got.get("floats", 0) > 10 and got.get("mean_power_w", 0) > 0,
      f"summary values finite, mean power {got.get('mean_power_w')} W")
check(got.get("module_of_Simulation") == "buoyscope", "classes report buoyscope.X")

# The same names as the build tree's module (PYTHONPATH=BUILD/python, as today).
r = run([sys.executable, "-c", "import buoyscope as bs, json; print(json.dumps(sorted("
         "n for n in dir(bs) if not n.startswith('_'))))"],
        env=dict(env, PYTHONPATH=os.path.join(build, "python")))
tree_names = json.loads(r.stdout) if r.returncode == 0 else None
check(tree_names is not None and tree_names == got.get("names"),
      "the package has the build tree module's names",
      f"tree {tree_names}\npackage {got.get('names')}")

# Type stubs.
have_mypy = run([py, "-c", "import mypy.stubgenc"], quiet=True).returncode == 0
pyi = os.path.join(pkg, "__init__.pyi")
if not have_mypy:
    print("no mypy (Debian's mypy): type stubs not checked", flush=True)
else:
    check(stubs_made and os.path.isfile(pyi) and os.path.isfile(os.path.join(pkg, "py.typed")),
          "type stubs installed: buoyscope/__init__.pyi and py.typed")
if have_mypy and os.path.isfile(pyi):
    with open(pyi) as f:
        tree = ast.parse(f.read(), pyi)
    stub = {}
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            stub[node.name] = sorted(
                {n.name for n in node.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))} |
                {n.target.id for n in node.body if isinstance(n, ast.AnnAssign)})
        elif isinstance(node, ast.FunctionDef):
            stub[node.name] = None
        elif isinstance(node, ast.AnnAssign):
            stub[node.target.id] = None
    r = run([py, "-c", r"""
import json, buoyscope as bs
names = {}
for n in dir(bs):
    o = getattr(bs, n)
    if n.startswith("_") or type(o).__name__ == "module":
        continue
    names[n] = sorted(m for m in vars(o) if not m.startswith("_") or m in (
        "__init__", "__getitem__", "__setitem__", "__contains__", "__len__", "__enter__",
        "__exit__")) if isinstance(o, type) else None
print(json.dumps(names))
"""])
    runtime = json.loads(r.stdout) if r.returncode == 0 else {}
    check(sorted(stub) == sorted(runtime), "the stub's top-level names are the module's",
          f"only in the stub: {sorted(set(stub) - set(runtime))}, "
          f"only in the module: {sorted(set(runtime) - set(stub))}")
    for name in sorted(set(stub) & set(runtime)):
        if runtime[name] is None:
            continue
        # stubgen leaves out an __init__ pybind11 does not define (RecordedExplorer's is Python's).
        want = [m for m in runtime[name] if m != "__init__"]
        have = [m for m in (stub[name] or []) if m != "__init__"]
        if want or have:
            check(have == want, f"stub members of {name}",
                  f"only in the stub: {sorted(set(have) - set(want))}, "
                  f"only in the module: {sorted(set(want) - set(have))}")
    # mypy reads the installed stubs (py.typed): a correct use passes, a wrong one is flagged.
    good, bad = os.path.join(work, "use_ok.py"), os.path.join(work, "use_bad.py")
    with open(good, "w") as f:
        f.write("import buoyscope as bs\n"
                "sc = bs.Scenario.from_toml('[pto]\\ntorque = 0.1\\n')\n"
                "sim = bs.Simulation(sc, set=['solver.duration=1'])\n"
                "t: float = sim.time + sim.dt\n"
                "keys: list[str] = sc.keys('pto.')\n"
                "where: str = bs.data_dir()\n")
    with open(bad, "w") as f:
        f.write("import buoyscope as bs\n"
                "sim = bs.Simulation()\n"
                "sim.time.upper()\n"           # line 3: a float has no upper
                "bs.Scenario.from_toml(1)\n")  # line 4: text is a str
    cache = ["--cache-dir", os.path.join(out, "mypy-cache")]
    r = run([py, "-m", "mypy"] + cache + [good])
    check(r.returncode == 0, "mypy accepts a correct use of the stubs", r.stdout[-1500:])
    r = run([py, "-m", "mypy"] + cache + [bad], quiet=True)
    check(r.returncode == 1 and "use_bad.py:3:" in r.stdout and "use_bad.py:4:" in r.stdout,
          "mypy flags a wrong use through the stubs", r.stdout[-1500:])
print(f"check_pip_install: {time.monotonic() - started:.1f} s", flush=True)
checks.finish()
