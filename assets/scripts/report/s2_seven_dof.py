"""Section 2 (Sec. 3.5): the 7-DOF check under F5 = cos(5.2 t) in vacuum, buoyscope against
the independent Lagrange formulation of report/lagrange.py (its run cached in
DIR/sweeps/s2-lagrange.npz)."""
import hashlib
import json
import os
import time

import numpy as np

import matplotlib.pyplot as plt

import buoyscope as bs

from report import lagrange
from report.lagrange import LagrangeOracle, rot
from report.runs import SCENARIOS, render_once, row
from report.stated import STATED, value


def code_hash():
    """The SHA-1 of the independent formulation's code (report/lagrange.py) and of this file."""
    h = hashlib.sha1()
    for path in (lagrange.__file__, __file__):
        with open(path, "rb") as f:
            h.update(f.read())
    return h.hexdigest()


def section2(rep):
    c = rep.cfg
    sc = bs.Scenario(os.path.join(SCENARIOS, "vacuum-pitch-moment.toml"))
    sc["pendulum.initial_angle"] = 0.3  # off the symmetry plane: all seven DOF couple
    sc["solver.duration"] = c["s2_duration"]
    for key in ("external.force", "initial.velocity", "initial.angular_velocity"):
        if np.any(np.asarray(sc[key], float)):
            raise bs.InputError(f"s2: the independent formulation assumes {key} = 0")
    sim = bs.Simulation(sc)
    sim.advance_to(c["s2_duration"])
    ts = sim.timeseries()
    inertia = np.asarray(sc["hull.inertia"], float).reshape(3, 3)
    if not np.any(inertia):  # zero: from the gyration radii, as engine/physics/model.cpp
        inertia = np.diag(sc["hull.mass"] * np.asarray(sc["hull.gyration_radii"]) ** 2)
    oracle = LagrangeOracle(sc["hull.mass"], sc["pendulum.mass"], sc["environment.gravity"],
                            sc["hull.cg"], sc["pendulum.pivot"], inertia,
                            rot(0, np.radians(sc["pendulum.plane_angle_deg"])),
                            sc["pendulum.arm_length"], sc["external.moment"],
                            sc["external.frequency_rad_s"])
    h = c["s2_step"]
    every = max(1, int(round(1 / (sc["output.rate_hz"] * h))))
    q0 = np.zeros(7)
    q0[6] = sc["pendulum.initial_angle"]
    # The independent run is stamped with the scenario, its step and the text of the oracle and
    # of this section's code, so a rerun reuses it.
    cache = os.path.join(rep.out, "sweeps", "s2-lagrange.npz")
    stamp = json.dumps(dict(scenario=sc.to_toml(False), step=h, every=every,
                            code=code_hash()),
                       sort_keys=True)
    old = np.load(cache) if os.path.exists(cache) else None
    if old is not None and str(old["stamp"]) == stamp:
        to, qo, oracle_s = old["t"], old["q"], float(old["seconds"])
    else:
        t0 = time.time()
        to, qo = oracle.run(q0, c["s2_duration"], h, every)
        oracle_s = time.time() - t0
        np.savez(cache + ".tmp.npz", t=to, q=qo, seconds=oracle_s, stamp=stamp)
        os.replace(cache + ".tmp.npz", cache)
    t = ts["t"]
    ref = {name: np.interp(t, to, qo[:, k]) for k, name in
           ((3, "roll"), (4, "pitch"), (5, "yaw"), (6, "eta7"))}
    diff = {name: np.abs(np.remainder(ts[name] - ref[name] + np.pi, 2 * np.pi) - np.pi)
            for name in ref}
    d_eta = float(diff["eta7"].max())
    d_euler = float(max(diff[n].max() for n in ("roll", "pitch", "yaw")))
    rows = [dict(coordinate=n, largest_excursion_rad=float(np.max(np.abs(ref[n] - ref[n][0]))),
                 largest_difference_rad=float(diff[n].max())) for n in ("eta7", "roll", "pitch",
                                                                        "yaw")]
    fig, ax = plt.subplots(1, 3, figsize=(15, 4))
    ax[0].plot(t, ts["eta7"], lw=1.5, label="buoyscope")
    ax[0].plot(t, ref["eta7"], "k--", lw=0.8, label="independent Lagrange formulation")
    ax[0].set_ylabel("pendulum angle eta7 (rad)")
    ax[0].set_title("Fig. 3.3: pendulum angle")
    for n, col in (("roll", "tab:blue"), ("pitch", "tab:orange"), ("yaw", "tab:green")):
        ax[1].plot(t, ts[n], color=col, lw=1.5, label=f"{n}, buoyscope")
        ax[1].plot(t, ref[n], "k--", lw=0.6)
    ax[1].plot([], [], "k--", lw=0.6, label="independent Lagrange formulation")
    ax[1].set_ylabel("3-2-1 Euler angle (rad)")
    ax[1].set_title("hull orientation")
    for n in ("eta7", "roll", "pitch", "yaw"):
        ax[2].semilogy(t[1:], np.maximum(diff[n][1:], 1e-16), lw=0.8, label=f"|d {n}|")
    ax[2].axhline(STATED["sec35_difference"]["value"], color="tab:red", ls="--", lw=0.8,
                  label=f"dissertation: {value('sec35_difference'):g} rad vs Adams View (Sec. 3.5)")
    ax[2].set_ylabel("|buoyscope - independent| (rad)")
    ax[2].set_title("differences")
    for a in ax:
        a.set_xlabel("time (s)")
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    plot = rep.savefig(fig, "s2_seven_dof")
    k = int(np.argmax(np.abs(ts["pitch"])))
    tf = float(t[k])
    # The hull falls freely (no water): a side camera aimed at where it is then.
    camera = dict(preset="side", target=[float(ts[a][k]) for a in ("x", "y", "z")])
    rel = render_once(rep, "s2_peak_pitch", sc, tf, camera)
    return dict(model=f"none (vacuum: gravity and the body-frame moment F5 = cos(5.2 t) N m only; "
                      f"buoyscope's {sc['solver.integrator']} at dt = {sim.dt:g} s) against "
                      f"Lagrange's equations in inertial coordinates (X, 3-2-1 Euler angles, "
                      f"eta7) written in numpy in this script, RK4 at {h:g} s "
                      f"({oracle_s:.1f} s)",
                compare=[row("largest pendulum-angle difference to the independent formulation",
                             "sec35_difference", d_eta, "rad"),
                         row("largest Euler-angle difference to the independent formulation",
                             "sec35_difference", d_euler, "rad")],
                columns=[("coordinate", "coordinate", ""),
                         ("largest_excursion_rad", "largest excursion from the start", "rad"),
                         ("largest_difference_rad", "largest difference", "rad")],
                rows=rows,
                figures=[dict(src=plot, caption=f"The Case I hull and 1 kg pendulum in vacuum "
                              f"for {c['s2_duration']:g} s from eta7 = 0.3 rad, driven by a "
                              "body-frame pitch moment cos(5.2 t): buoyscope (solid) and the "
                              "independent formulation (dashed) on top of each other; right, "
                              "their differences against the dissertation's "
                              f"{value('sec35_difference'):g} rad against "
                              "Adams View.")],
                frames=[dict(src=rel, t=tf, caption=f"The falling hull (seen from the side, "
                             f"{-float(ts['z'][k]):.0f} m below its start) at its peak pitch, t = "
                             f"{tf:.2f} s, with the pendulum.")])
