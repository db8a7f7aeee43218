# Shared by scripts/demo, scripts/test, scripts/validate, scripts/bench: install missing Debian
# packages (idempotent, quiet when nothing is missing) and configure + build (Release).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
BUILD="${BUOYSCOPE_BUILD_DIR:-$ROOT/build}"

# Every Debian package the project needs, by layer.
BUOYSCOPE_PACKAGES=(
  # build + core physics + tests
  cmake g++ make pkg-config libeigen3-dev libtomlplusplus-dev libgtest-dev libassimp-dev
  # dense linear algebra baseline (BIM benchmark)
  liblapacke-dev libopenblas-dev
  # renderer and capture
  libosmesa6-dev libegl-dev libegl-mesa0 libglfw3-dev libimgui-dev libstb-dev python3-glad libpng-dev
  libavcodec-dev libavformat-dev libswscale-dev libavutil-dev ffmpeg
  # scripting and plots
  pybind11-dev python3-dev python3-numpy python3-matplotlib
  # the Python package (pip install --no-build-isolation .) and its type stubs (mypy's stubgen)
  python3-setuptools python3-wheel python3-pip python3-venv mypy
  # real-window explorer test
  xvfb xdotool
  # HDF5 run files and sweep tables (h5py reads them in the tests); sweeps over MPI ranks; the
  # validate tier's single-node Slurm
  libhdf5-dev python3-h5py libopenmpi-dev openmpi-bin slurm-wlm munge
  # JSON files (nlohmann: summary.json, the sweep's markers, `database --json`); the database
  # import test writes Capytaine's NetCDF layout with xarray
  nlohmann-json3-dev python3-xarray python3-netcdf4 python3-h5netcdf
  # ParaView export test (VTK's reader), docs screenshot; Debian package (cpack: dpkg-shlibdeps)
  python3-vtk9 dpkg-dev
  # the dissertation report's test (headless page load and screenshot)
  chromium
)
# Reliability tools, installed by the scripts that use them (install_deps "${BUOYSCOPE_FUZZ_PACKAGES[@]}"):
# libFuzzer with clang 14 (scripts/fuzz), Valgrind and heaptrack (scripts/sanitize).
BUOYSCOPE_FUZZ_PACKAGES=(clang libclang-rt-14-dev)
BUOYSCOPE_SANITIZE_PACKAGES=(valgrind heaptrack)

# install_deps [EXTRA_PACKAGE...]: the project's packages and the extra ones, when missing.
install_deps() {
  local missing=()
  for p in "${BUOYSCOPE_PACKAGES[@]}" "$@"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  if [ ${#missing[@]} -eq 0 ]; then return 0; fi
  echo "installing missing Debian packages: ${missing[*]}"
  local SUDO=""
  if [ "$(id -u)" != 0 ]; then SUDO="sudo"; fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

build_project() {
  mkdir -p "$BUILD"
  cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3 >"$BUILD/configure.log" 2>&1 \
    || { cat "$BUILD/configure.log"; echo "configure failed" >&2; exit 1; }
  cmake --build "$BUILD" -j"$(nproc)"
}
