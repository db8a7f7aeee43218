#!/usr/bin/env bash
# Example 4: power in an irregular sea. The default buoy (Case I) in a JONSWAP sea of
# significant wave height Hs = 6.4 cm (the regular wave's crest-to-trough height, 2 x 3.2 cm)
# and peak period Tp = 1.1 s, for a few random realisations (seeds) of the same spectrum, beside
# the regular 0.9 Hz wave; then the standard plots of one irregular run. Compare the capture
# width ratios rather than the powers: the sea brings about half the regular wave's power per
# metre. The seeds are the same spectrum with other random phases: their spread is how much
# one realisation of a run this long can differ from another.
#
#   examples/04-irregular-sea.sh [OUT_DIR] [--short]
#
# Writes into OUT_DIR (default captures/examples/irregular):
#   regular/, seed-N/       one run folder each (summary.json, timeseries.csv, run.h5, ...);
#                           seed-N/wave_components.csv is the sea it summed (frequency,
#                           amplitude, phase, direction of each component)
#   seed-1/plots/           motions, PTO, waves (elevation at the hull and its Welch spectrum
#                           against the target JONSWAP), energy balance
#   power.csv               one row per run: mean power, wave power per metre, capture width
# --short (or BUOYSCOPE_EXAMPLE_SHORT=1, what the test suite uses) runs 2 seeds of 40 s with 20
# components instead of 4 seeds of 300 s with 60. The program is build/buoyscope of this
# checkout, or $BUOYSCOPE when set.
set -euo pipefail

source "$(dirname "$0")/lib.sh"
example_args irregular "$@"
scenario="$root/assets/scenarios/default.toml"

if [[ "$short" == 1 ]]; then
  duration=40; components=20; seeds=(1 2)
else
  duration=300; components=60; seeds=(1 2 3 4)
fi
mkdir -p "$out"

# The sea: waves.type = jonswap (peak enhancement waves.gamma, default 3.3; 1 is
# Pierson-Moskowitz) made of `components` linear waves with random phases from `seed`. The
# default discretization (equal-frequency) repeats after 1/df: summary.json's
# sea_state.repeat_period_s, and the mean power is taken over whole repeat periods. A window
# shorter than one repeat period is run but warned about (window_warning in summary.json).
sea=(--set waves.type=jonswap --set waves.hs=0.064 --set waves.tp=1.1
     --set waves.components="$components")

# The regular-wave reference: the scenario as shipped (0.9 Hz, 3.2 cm).
"$bs" simulate "$scenario" --out "$out/regular" --duration "$duration" --progress none
for seed in "${seeds[@]}"; do
  "$bs" simulate "$scenario" --out "$out/seed-$seed" --duration "$duration" "${sea[@]}" \
    --set waves.seed="$seed" --progress none
done

# The standard figures of one run (the waves figure compares the measured spectrum with the
# target); the same for any run folder.
"$bs" plot "$out/seed-1"

# One table from the summaries. Capture width = mean power / wave power per metre of crest
# (J, from the spectrum); the ratio divides it by the hull diameter.
/usr/bin/python3 - "$out" regular "${seeds[@]/#/seed-}" <<'EOF'
import csv
import json
import os
import sys

out, runs = sys.argv[1], sys.argv[2:]
fields = ["run", "mean_power_w", "wave_power_per_metre_w_m", "capture_width_m",
          "capture_width_ratio", "hs_m", "te_s", "window_s"]
with open(os.path.join(out, "power.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(fields)
    for run in runs:
        s = json.load(open(os.path.join(out, run, "summary.json")))
        sea = s.get("sea_state") or {}
        row = [run, s["mean_power_w"], s["wave_power_per_metre_w_m"], s["capture_width_m"],
               s["capture_width_ratio"], sea.get("hs_m", ""), sea.get("te_s", ""),
               s["window"]["t1_s"] - s["window"]["t0_s"]]
        w.writerow(row)
        print(f"{run:8s} mean power {s['mean_power_w']:.4f} W, J {s['wave_power_per_metre_w_m']:.3f} W/m, "
              f"capture width ratio {s['capture_width_ratio']:.3f}"
              + (f"  (Hs {sea['hs_m']:.4f} m, Te {sea['te_s']:.3f} s)" if sea else ""))
print("wrote", os.path.join(out, "power.csv"))
EOF
echo "figures of seed 1: $out/seed-1/plots/"
