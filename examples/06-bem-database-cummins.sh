#!/usr/bin/env bash
# Example 6: build a hydrodynamic database of the hull with `buoyscope bem`, then run the buoy
# with `hydro.model = "cummins"` from it, beside the same run from the shipped database.
#
#   examples/06-bem-database-cummins.sh [OUT_DIR] [--short]
#
# `bem` computes, per wave frequency, the hull's added mass A(w) and radiation damping B(w)
# (forced-motion runs of the project's weak-scatterer BIM in calm water, one per mode), the
# wave exciting force X(w) (the hull held in waves) and the mean drift force (the hull moving
# with its response in waves), plus the hydrostatic stiffness and the radiation impulse
# response K(t), into a BEMIO .h5 file (WEC-Sim's layout). The cummins model then integrates
# Cummins' equation with those coefficients. Writes into OUT_DIR (default
# captures/examples/bem-cummins):
#   hull.h5                 the database (`buoyscope database hull.h5` prints what it holds)
#   hull.json               that printout
#   own-db/, shipped-db/    the default scenario (Case I) run from hull.h5 and from the shipped
#                           assets/databases/case3-hull.h5 (made by `bem` with its default
#                           grid at 12 frequencies, 3-11.25 rad/s)
#   compare.json            coefficients at the new frequencies against the shipped database,
#                           and the two runs' mean power and motions
# --short (or BUOYSCOPE_EXAMPLE_SHORT=1, what the test suite uses) computes 2 frequencies on a
# deliberately coarse grid (about 10-20 s on 2 cores) instead of 8 on a medium one (about 7
# minutes on 2 cores). The program is build/buoyscope of this checkout, or $BUOYSCOPE when set.
set -euo pipefail

source "$(dirname "$0")/lib.sh"
example_args bem-cummins "$@"
hull="$root/assets/scenarios/case3-no-pendulum.toml"  # the 0.5 m wide hull alone: its [hull]
scenario="$root/assets/scenarios/default.toml"        # the same hull, pendulum and clutch

# The BIM's discretization ([hydro.bim], [hull] panels) and the forced runs' length set the cost.
# Coarse (--short): fewer hull panels and free-surface nodes per wavelength, a narrower grid and
# beach, shorter runs; A, B and X stay within about 6 % of the shipped database, the mean
# drift force (a second-order quantity) much less so.
if [[ "$short" == 1 ]]; then
  omega="5,6.5"                                        # rad/s: 0.80 and 1.03 Hz
  grid=(--set hull.radial_sections=12 --set hull.vertical_sections=6
        --set hydro.bim.nodes_per_wavelength=8 --set hydro.bim.inner_radius=0.5
        --set hydro.bim.beach_width=1.0 --set hydro.bim.near_spacing=0.5)
  runs=(--periods 5 --fit-periods 2 --steps-per-period 40)
  duration=30
else
  omega="4:7.5:8"                                      # 8 values, 0.64 to 1.19 Hz
  grid=(--set hydro.bim.nodes_per_wavelength=12)
  runs=(--periods 6)
  duration=60
fi
mkdir -p "$out"

# 1. The database. --axisymmetric: the hull is a body of revolution, so surge, heave and pitch
# are forced and sway, roll and yaw follow by symmetry (half the runs). -j 2: the frequencies in
# two worker processes. Each finished frequency is kept in hull.h5.parts/ until hull.h5 is
# written, so an interrupted run resumes (parts made with other settings are not reused); the
# end line says how well K(t) reproduces B(w). An existing hull.h5 is replaced (--resume would
# keep its frequencies).
"$bs" bem "$hull" --out "$out/hull.h5" --omega "$omega" --axisymmetric -j 2 \
  "${grid[@]}" "${runs[@]}"
"$bs" database "$out/hull.h5" > "$out/hull.json"

# 2. Cummins' equation from it. The wave frequency (0.9 Hz = 5.65 rad/s) must lie inside the
# database's frequencies, and its hull (radius, freeboard, mass) must be the scenario's: a
# mismatch is refused with the `bem` command that makes the right one.
"$bs" simulate "$scenario" --out "$out/own-db" --duration "$duration" --progress none \
  --set hydro.model=cummins --set hydro.database="\"$out/hull.h5\""
"$bs" simulate "$scenario" --out "$out/shipped-db" --duration "$duration" --progress none \
  --set hydro.model=cummins --set hydro.database="\"$root/assets/databases/case3-hull.h5\""

# 3. Side by side: the surge and heave coefficients, then the two runs. The mean drift force is
# the part a coarse grid gets least right (a second-order quantity, large near the pitch
# resonance at about 5 rad/s): with --short the buoy drifts about four times faster on its own
# database, which shifts the encounter frequency and with it the power. On the full example's
# medium grid the coefficients agree within about 1 % and the drift within about 25 %; the
# mean power still differs more, since the pendulum's motion (rotating one way, reversing or
# swinging) changes with small differences. `--set hydro.cummins.drift=none` leaves the drift
# force out of a run.
"$bs" database "$root/assets/databases/case3-hull.h5" > "$out/shipped.json"
/usr/bin/python3 - "$out" <<'EOF'
import json
import os
import sys

import numpy as np

out = sys.argv[1]
own, ref = (json.load(open(os.path.join(out, n))) for n in ("hull.json", "shipped.json"))
w = np.array(own["omega_rad_s"])


def coefficients(db, at):
    """Surge and heave added mass A11, A33 (kg), damping B11, B33 (kg/s) and exciting force
    |X1|, |X3| (N per metre of wave amplitude), interpolated to the frequencies `at`. (Pitch
    about the centre of a hemisphere is nearly free of them: its small values are mostly
    discretization, so they are left out here.)"""
    om, A, B = np.array(db["omega_rad_s"]), np.array(db["added_mass"]), np.array(db["damping"])
    X = np.array(db["excitation_re"]) + 1j * np.array(db["excitation_im"])  # (beta, w, dof)
    series = {"A11_kg": A[:, 0, 0], "A33_kg": A[:, 2, 2], "B11_kg_s": B[:, 0, 0],
              "B33_kg_s": B[:, 2, 2], "X1_abs_n_m": np.abs(X[0, :, 0]),
              "X3_abs_n_m": np.abs(X[0, :, 2])}
    return {k: np.interp(at, om, v).tolist() for k, v in series.items()}


mine, shipped = coefficients(own, w), coefficients(ref, w)
print(f"{'':12s}" + "".join(f"   w = {x:<5g}     " for x in w))
for k in mine:
    print(f"{k:12s}" + "".join(f"{a:8.4g} ({b:7.4g})  " for a, b in zip(mine[k], shipped[k])))
print("            (this database, the shipped one in brackets)")
runs = {}
for name in ("own-db", "shipped-db"):
    s = json.load(open(os.path.join(out, name, "summary.json")))
    runs[name] = {k: s[k] for k in ("hydro_model", "mean_power_w", "pitch_amplitude_rad",
                                    "heave_amplitude_m", "drift_speed_m_s")}
    print(f"{name:11s} mean power {s['mean_power_w']:.4f} W, pitch {s['pitch_amplitude_rad']:.3f} rad, "
          f"heave {s['heave_amplitude_m']:.4f} m, drift {s['drift_speed_m_s']:.4f} m/s")
json.dump({"omega_rad_s": w.tolist(), "this": mine, "shipped": shipped,
           "irf_back_transform_error": own["irf_back_transform_error"], "runs": runs},
          open(os.path.join(out, "compare.json"), "w"), indent=1)
print("wrote", os.path.join(out, "compare.json"))
EOF
