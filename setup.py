"""setuptools steps of the buoyscope package (pyproject.toml; README "Python package").

build_ext: CMake configures and builds only the extension module (target buoyscope_python, which
  writes BUILD/python/buoyscope<EXT_SUFFIX>) and copies it into the package as
  buoyscope/buoyscope<EXT_SUFFIX>; python/buoyscope/__init__.py re-exports it. BUILD is
  $BUOYSCOPE_CMAKE_BUILD_DIR when set (an already configured tree, e.g. the test suite's: its
  configuration is kept and CMake builds only what is out of date, nothing when it is current),
  else build/pip/cmake, configured here (Release, no tests or benchmarks) with
  -DPYTHON_EXECUTABLE=<this interpreter>. Then python/make_stubs.py writes the type stubs
  (buoyscope/__init__.pyi, py.typed) with mypy's stubgen when Debian's mypy is installed.
build_py: the shipped files the module reads at run time go into buoyscope/share/buoyscope/ (the
  layout of an installed PREFIX/share/buoyscope, the top CMakeLists.txt's install rules), where
  the module finds them beside itself (engine/core/resources.cpp).
Everything setuptools writes stays under build/pip/ (git-ignored)."""
import os
import re
import shutil
import subprocess
import sys
import sysconfig
import tempfile

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext
from setuptools.command.build_py import build_py

ROOT = os.path.dirname(os.path.abspath(__file__))
PIP_BUILD = os.path.join(ROOT, "build", "pip")

# The shipped files, as the top CMakeLists.txt installs them into PREFIX/share/buoyscope:
# (folder in share/buoyscope, source folder or files).
SHIPPED_DIRS = [("scenarios", "assets/scenarios"), ("scripts", "assets/scripts"),
                ("sweeps", "assets/sweeps"), ("databases", "assets/databases"),
                ("shaders", "shaders")]
SHIPPED_FILES = [("data", "tests/data/hulme-1982-hemisphere-heave.csv"),
                 ("data", "tests/data/hulme-1982-hemisphere-surge.csv")]


def version():
    with open(os.path.join(ROOT, "CMakeLists.txt")) as f:
        m = re.search(r"project\(\s*buoyscope\s+VERSION\s+([0-9.]+)", f.read())
    if not m:
        sys.exit("setup.py: no project(buoyscope VERSION ...) in CMakeLists.txt")
    return m.group(1)


def run(cmd, **kw):
    print("+ " + " ".join(cmd), flush=True)
    subprocess.run(cmd, check=True, **kw)


class CMakeBuildExt(build_ext):
    def build_extension(self, ext):
        given = os.environ.get("BUOYSCOPE_CMAKE_BUILD_DIR")
        build = os.path.abspath(given) if given else os.path.join(PIP_BUILD, "cmake")
        cache = os.path.join(build, "CMakeCache.txt")
        if given and not os.path.exists(cache):
            sys.exit(f"setup.py: BUOYSCOPE_CMAKE_BUILD_DIR={given} is not a configured CMake "
                     "build tree (no CMakeCache.txt); configure it, or unset the variable for a "
                     "fresh build in build/pip/cmake")
        if not os.path.exists(cache):
            os.makedirs(build, exist_ok=True)
            run(["cmake", "-S", ROOT, "-B", build, "-DCMAKE_BUILD_TYPE=Release",
                 f"-DPYTHON_EXECUTABLE={sys.executable}", "-DBUOYSCOPE_BUILD_TESTS=OFF",
                 "-DBUOYSCOPE_BUILD_BENCH=OFF"])
        else:
            with open(cache) as f:
                home = re.search(r"^CMAKE_HOME_DIRECTORY:INTERNAL=(.*)$", f.read(), re.M)
            if home and os.path.realpath(home.group(1)) != os.path.realpath(ROOT):
                print(f"setup.py: {build} builds the sources of {home.group(1)}", flush=True)
        # Jobs: CMAKE_BUILD_PARALLEL_LEVEL when set, else every core for a fresh build and the
        # native tool's default (make: one) for a given tree, which is expected to be current.
        jobs = [] if os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL") or given else \
            ["--parallel", str(os.cpu_count() or 1)]
        try:
            run(["cmake", "--build", build, "--target", "buoyscope_python"] + jobs)
        except subprocess.CalledProcessError:
            sys.exit(f"setup.py: building the extension module in {build} failed; it needs "
                     "pybind11-dev and python3-dev (every Debian package the project needs: "
                     "scripts/lib/common.sh)")
        suffix = sysconfig.get_config_var("EXT_SUFFIX")
        built = os.path.join(build, "python", "buoyscope" + suffix)
        if not os.path.exists(built):
            there = sorted(os.listdir(os.path.dirname(built))) \
                if os.path.isdir(os.path.dirname(built)) else []
            sys.exit(f"setup.py: {built} is missing (found {there}): {build} was configured for "
                     f"another Python than {sys.executable}; use that one's pip, or another "
                     "build folder")
        dest = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(dest), exist_ok=True)
        shutil.copy2(built, dest)
        self.make_stubs(os.path.dirname(built), os.path.dirname(dest))

    def make_stubs(self, module_dir, package_dir):
        """buoyscope/__init__.pyi and py.typed (PEP 561) when mypy's stubgen is there."""
        pyi = os.path.join(package_dir, "__init__.pyi")
        with tempfile.TemporaryDirectory() as tmp:  # not the source root: no ./buoyscope there
            r = subprocess.run([sys.executable, os.path.join(ROOT, "python", "make_stubs.py"),
                                module_dir, os.path.join(tmp, "buoyscope.pyi")],
                               cwd=tmp, capture_output=True, text=True)
            if r.returncode == 0:
                shutil.copyfile(os.path.join(tmp, "buoyscope.pyi"), pyi)
                with open(os.path.join(package_dir, "py.typed"), "w"):
                    pass
                print(f"setup.py: type stubs {pyi}", flush=True)
                return
        reason = "mypy is not installed (Debian's mypy makes them)" if r.returncode == 3 \
            else (r.stdout + r.stderr).strip()[-2000:]
        print(f"setup.py: no type stubs: {reason}", flush=True)
        for stale in (pyi, os.path.join(package_dir, "py.typed")):
            if os.path.exists(stale):
                os.remove(stale)


class BuildPyWithData(build_py):
    def run(self):
        super().run()
        share = os.path.join(self.build_lib, "buoyscope", "share", "buoyscope")
        shutil.rmtree(share, ignore_errors=True)
        skip = shutil.ignore_patterns("__pycache__", "*.pyc")
        for name, src in SHIPPED_DIRS:
            if os.path.isdir(os.path.join(ROOT, src)):
                shutil.copytree(os.path.join(ROOT, src), os.path.join(share, name), ignore=skip)
        for name, src in SHIPPED_FILES:
            os.makedirs(os.path.join(share, name), exist_ok=True)
            shutil.copy2(os.path.join(ROOT, src), os.path.join(share, name))


os.makedirs(PIP_BUILD, exist_ok=True)
setup(
    version=version(),
    ext_modules=[Extension("buoyscope.buoyscope", sources=[])],
    cmdclass={"build_ext": CMakeBuildExt, "build_py": BuildPyWithData},
    options={"build": {"build_base": os.path.join(PIP_BUILD, "setuptools")},
             "egg_info": {"egg_base": PIP_BUILD}},
)
