#!/usr/bin/env bash
# Example 3: a small parameter sweep and its plot: mean absorbed power of the default buoy
# (Case I) over the clutch torque, for two wave frequencies.
#
#   examples/03-sweep-and-plot.sh [OUT_DIR] [--short]
#
# Writes a sweep file (OUT_DIR/torque-frequency.toml: a base scenario and its axes), runs it
# with `buoyscope sweep` into OUT_DIR/sweep/ (one run folder per case under cases/, the table
# sweep.csv and sweep.h5) and draws it with `buoyscope plot` (OUT_DIR/sweep/plots/sweep.png and
# .pdf: each chosen column against the torque, one line per frequency). Last it prints the best
# torque per frequency from sweep.csv.
#
# OUT_DIR defaults to captures/examples/sweep. --short (or BUOYSCOPE_EXAMPLE_SHORT=1, what the
# test suite uses) runs 3 torques x 2 frequencies of 15 s instead of 7 x 2 of 60 s. The program
# is build/buoyscope of this checkout, or $BUOYSCOPE when set.
set -euo pipefail

source "$(dirname "$0")/lib.sh"
example_args sweep "$@"

if [[ "$short" == 1 ]]; then
  duration=15; torques="[0.08, 0.17, 0.30]"
else
  duration=60; torques="[0.05, 0.10, 0.15, 0.20, 0.25, 0.30, 0.35]"
fi
mkdir -p "$out"

# 1. The sweep file. `base` is the scenario every case starts from (a path relative to the sweep
# file, or absolute as here); [set] applies to every case; each [[axis]] is one parameter key
# with its values (or linspace/logspace). combine = "grid" runs every combination; the first
# axis varies slowest (c0000 and c0001 are the first torque at 0.8 and 0.9 Hz, ...), and
# `plot` draws against the first axis, one line per value of the second.
spec="$out/torque-frequency.toml"
cat > "$spec" <<EOF
description = "Case I: mean power vs clutch torque at two wave frequencies"
base = "$root/assets/scenarios/default.toml"
combine = "grid"

[set]
"solver.duration" = $duration.0

[[axis]]
key = "pto.torque"
values = $torques

[[axis]]
key = "waves.frequency_hz"
values = [0.8, 0.9]
EOF

# 2. What it will run (nothing is run with --dry-run): the cases, their values and states.
"$bs" sweep "$spec" --out "$out/sweep" --dry-run

# 3. Run it on 2 worker processes. A rerun skips the cases already done (the sweep is
# resumable: Ctrl-C and run the same line again), so this script can be rerun cheaply.
"$bs" sweep "$spec" --out "$out/sweep" -j 2 --progress plain

# 4. The plot: the chosen summary columns against the first axis (the torque), one line per
# value of the second (the frequency). Without --columns every summary scalar that varies is
# drawn.
"$bs" plot "$out/sweep" --columns mean_power_w,capture_width_ratio,pitch_amplitude_rad,drift_speed_m_s

# 5. The table is a plain CSV (and the same as HDF5 in sweep.h5): the best torque per frequency.
/usr/bin/python3 - "$out/sweep/sweep.csv" <<'EOF'
import csv
import sys

rows = [r for r in csv.DictReader(open(sys.argv[1])) if r["status"] == "done"]
for f in sorted({r["waves.frequency_hz"] for r in rows}, key=float):
    best = max((r for r in rows if r["waves.frequency_hz"] == f), key=lambda r: float(r["mean_power_w"]))
    print(f"{float(f):g} Hz: best clutch torque {float(best['pto.torque']):g} N m, mean power "
          f"{float(best['mean_power_w']):.4g} W (case {best['case']})")
EOF
echo "table: $out/sweep/sweep.csv; figure: $out/sweep/plots/sweep.png"
