#!/usr/bin/env bash
# Example 5: export a run for ParaView (VTK files, an animation) and one moment for Blender
# (glTF).
#
#   examples/05-paraview-export.sh [OUT_DIR] [--short]
#
# Writes into OUT_DIR (default captures/examples/paraview):
#   run/vtk/run.pvd        the collection ParaView opens as an animation (File > Open, then
#                          Apply; the time control steps through it), one dataset per piece and
#                          time: hull_NNNNNN.vtp, wetted_* (the wetted panels with `pressure`,
#                          Pa), pendulum_*, surface_* (the sea around the hull with `elevation`)
#   run/export/tT.gltf     the scene at t = T as named meshes (hull, wetted, pendulum_arm,
#                          pendulum_bob, free_surface) for Blender (File > Import > glTF 2.0)
#   paraview-style.png     (when xvfb-run and Debian's python3-vtk9 are installed) a ParaView-like
#                          picture of t = T drawn with VTK from the exported files
#   ws/vtk/run.pvd         (not with --short) a 1.5 s weak-scatterer run: its own free-surface
#                          mesh and `source_strength` on the source points
# --short (or BUOYSCOPE_EXAMPLE_SHORT=1, what the test suite uses) exports 4 s at 2 frames/s
# instead of 20 s at 4 frames/s and skips the weak-scatterer run. The program is
# build/buoyscope of this checkout, or $BUOYSCOPE when set.
set -euo pipefail

source "$(dirname "$0")/lib.sh"
example_args paraview "$@"
scenario="$root/assets/scenarios/default.toml"

if [[ "$short" == 1 ]]; then
  duration=4; rate=2; moment=3
else
  duration=20; rate=4; moment=15
fi
mkdir -p "$out"

# 1. Simulate with --export vtk: besides the usual run files, the scene every 1/rate seconds
# (--export-rate must divide output.rate_hz, 20 Hz in the shipped scenarios). With the shipped
# cummins model the surface is a grid on the incident sea.
"$bs" simulate "$scenario" --out "$out/run" --duration "$duration" \
  --export vtk --export-rate "$rate" --progress none

# 2. One moment as glTF for Blender (also glb, obj, ply). T is not a recorded frame here, so
# `export` simulates the run again from run/scenario.resolved.toml up to T (the same run).
"$bs" export "$out/run" --time "$moment" --format gltf

# 3. Optional: a ParaView-style picture from the exported files (pvpython is not packaged in
# Debian; this draws with VTK's own pipeline, inside a virtual display).
if command -v xvfb-run > /dev/null && /usr/bin/python3 -c "import vtk" 2> /dev/null; then
  xvfb-run -a /usr/bin/python3 "$root/scripts/plot/vtk_screenshot.py" "$out/run" \
    --time "$moment" --out "$out/paraview-style.png" --size 1280x720
else
  echo "(no xvfb-run or python3-vtk9: skipping the ParaView-style picture)"
fi

# 4. Not in the short run: the weak-scatterer model (the dissertation's BIM, a few hundred
# times slower per step than cummins) for 1.5 s. Its surface is the model's own free-surface mesh with the computed
# elevation, and its source points carry `source_strength`.
if [[ "$short" != 1 ]]; then
  "$bs" simulate "$scenario" --out "$out/ws" --duration 1.5 --set hydro.model=weak-scatterer \
    --export vtk --export-rate 2 --progress plain
fi

echo
echo "ParaView: open $out/run/vtk/run.pvd; Blender: import $out/run/export/t$moment.gltf"
