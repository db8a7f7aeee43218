"""Section 1 (Ch. 2, Figs. 2.2-2.3): the prescribed-motion power map and bifurcation diagram
from `buoyscope ch2-map`, the pendulum at the map's peak and whether its power is the steady
state."""
import os

import numpy as np

import matplotlib.pyplot as plt

import buoyscope as bs

from report.runs import FRAME_CAMERA, SCENARIOS, render_once, row, run_cached


def section1(rep):
    c = rep.cfg
    scenario = os.path.join(SCENARIOS, "prescribed-ch2.toml")
    out = os.path.join(rep.out, "sweeps", "s1-ch2-map")
    args = ["ch2-map", scenario, "--out", out]
    for opt, key in (("--lags-deg", "s1_lags"), ("--freqs-hz", "s1_freqs"),
                     ("--bif-freqs-hz", "s1_bif_freqs"), ("--bif-angles", "s1_bif_angles"),
                     ("--bif-periods", "s1_bif_periods"), ("--bif-transient", "s1_bif_transient")):
        if c[key] is not None:  # None: the command's default (Ch. 2's grid)
            args += [opt, str(c[key])]
    pm_path, bif_path = os.path.join(out, "power_map.csv"), os.path.join(out, "bifurcation.csv")
    run_cached(rep, "s1-ch2-map", args, [pm_path, bif_path])
    pm = np.genfromtxt(pm_path, delimiter=",", names=True)
    bif = np.genfromtxt(bif_path, delimiter=",", names=True)
    lags, freqs = np.unique(pm["lag_deg"]), np.unique(pm["frequency_hz"])
    P = np.full((len(lags), len(freqs)), np.nan)
    for r in pm:
        P[np.searchsorted(lags, r["lag_deg"]), np.searchsorted(freqs, r["frequency_hz"])] = \
            r["mean_power_w"]
    i, j = np.unravel_index(np.nanargmax(P), P.shape)
    lag_pk, f_pk, p_pk = float(lags[i]), float(freqs[j]), float(P[i, j])
    best = np.nanmax(P, axis=0)
    zero = P[0] if lags[0] == 0 else None
    zero_ratio = None if zero is None else float(np.max(zero[best > 0] / best[best > 0]))
    # The pendulum at the map's peak: the same prescribed run, its mean rate over the second
    # half against the forcing frequency.
    base = bs.Scenario(scenario)
    periods = 10  # ch2-map's default --periods, as in Ch. 2
    sets = [f"hydro.pitch_phase_lag_deg={lag_pk!r}", f"waves.frequency_hz={f_pk!r}",
            f"solver.duration={periods / f_pk!r}"]
    sim = bs.Simulation(base, set=sets)
    sim.advance_to(periods / f_pk)
    ts = sim.timeseries()
    half = ts["t"] >= ts["t"][-1] / 2
    th, eh = ts["t"][half], ts["eta7"][half]
    rate = (eh[-1] - eh[0]) / (th[-1] - th[0])
    rotation = float(abs(rate) / (2 * np.pi * f_pk))
    last = ts["t"] >= ts["t"][-1] - 1 / f_pk
    t_frame = float(ts["t"][last][np.argmax(np.abs(ts["pitch"][last]))])
    # Is the map's power the steady state? The same run continued to 6 x the map's periods:
    # the rms pendulum rate over the map's periods and over the last of them.
    long = bs.Simulation(base, set=sets[:2] + [f"solver.duration={6 * periods / f_pk!r}"])
    long.advance_to(6 * periods / f_pk)
    tl = long.timeseries()
    rms_map = float(np.sqrt(np.mean(tl["eta7_dot"][tl["t"] <= periods / f_pk] ** 2)))
    rms_late = float(np.sqrt(np.mean(tl["eta7_dot"][tl["t"] >= 5 * periods / f_pk] ** 2)))
    bif_lag = float(base["hydro.pitch_phase_lag_deg"])
    rows = [dict(frequency_hz=float(f), best_lag_deg=float(lags[np.nanargmax(P[:, k])]),
                 max_power_w=float(best[k]),
                 zero_lag_power_w=None if zero is None else float(zero[k]))
            for k, f in enumerate(freqs)]

    fig, ax = plt.subplots(1, 2, figsize=(13, 4.3))
    df = (freqs[1] - freqs[0]) / 2 if len(freqs) > 1 else 0.05
    dl = (lags[1] - lags[0]) / 2 if len(lags) > 1 else 15
    im = ax[0].imshow(P, origin="lower", aspect="auto", cmap="viridis",
                      extent=[freqs[0] - df, freqs[-1] + df, lags[0] - dl, lags[-1] + dl])
    fig.colorbar(im, ax=ax[0], label="mean power (W)")
    ax[0].plot([f_pk], [lag_pk], "r*", ms=12, label=f"buoyscope peak {p_pk:.3g} W")
    if zero is not None:
        ax[0].axhline(0, color="w", lw=3, ls="--",
                      label="dissertation: no excitation at zero lag (eq. 2.5)")
    ax[0].set_xlabel("wave frequency (Hz)")
    ax[0].set_ylabel("pitch phase lag (deg)")
    ax[0].set_title("Fig. 2.2: mean power, 1 kg, r = 0.25 m")
    ax[0].legend(fontsize=7, loc="upper right")
    for a0 in sorted(set(bif["initial_angle"])):
        sel = bif["initial_angle"] == a0
        ax[1].plot(bif["frequency_hz"][sel], bif["eta7_dot"][sel], ".", ms=3,
                   label=f"buoyscope, initial angle {a0:g} rad")
    fb = np.array([bif["frequency_hz"].min(), bif["frequency_hz"].max()])
    ax[1].plot(fb, 2 * np.pi * fb, "r--", lw=0.8,
               label="dissertation: rotation at the forcing frequency, +-2 pi f (Sec. 2.2)")
    ax[1].plot(fb, -2 * np.pi * fb, "r--", lw=0.8)
    ax[1].set_xlabel("wave frequency (Hz)")
    ax[1].set_ylabel("pendulum rate, once per period (rad/s)")
    ax[1].set_title(f"Fig. 2.3: bifurcation diagram, lag {bif_lag:g} deg")
    if bif_lag in lags:
        tw = ax[1].twinx()
        tw.plot(freqs, P[np.searchsorted(lags, bif_lag)], "k-", lw=0.8,
                label=f"mean power at {bif_lag:g} deg (map)")
        tw.set_ylabel("mean power (W)")
        tw.legend(fontsize=7, loc="lower right")
    ax[1].legend(fontsize=7, loc="upper left")
    for a in ax:
        a.grid(alpha=0.3)
    plot = rep.savefig(fig, "s1_power_map")

    frame_sc = bs.Scenario(scenario, set=sets)
    rel = render_once(rep, "s1_peak_power", frame_sc, t_frame, FRAME_CAMERA)
    return dict(model="prescribed (hull motion imposed: surge and heave RAO 1, pitch k a lagging "
                      "the wave slope; linear-damper PTO c = 0.02 N m s; `buoyscope ch2-map`)",
                compare=[row("power at zero lag / the best lag's, largest over the frequencies",
                             "ch2_zero_lag", zero_ratio, "-", relative=False),
                         row(f"mean pendulum rate / forcing frequency at the map's peak "
                             f"({f_pk:.3g} Hz, {lag_pk:g} deg)", "ch2_rotation", rotation, "-")],
                columns=[("frequency_hz", "wave frequency", "Hz"),
                         ("best_lag_deg", "lag of the most power", "deg"),
                         ("max_power_w", "most power", "W"),
                         ("zero_lag_power_w", "power at zero lag", "W")],
                rows=rows,
                figures=[dict(src=plot, caption="Left: mean PTO power over the simulated "
                              "periods for each pitch phase lag and wave frequency (10 periods at "
                              "T/1000 as in Ch. 2); the zero-lag row is where eq. 2.5 cancels the "
                              "first-order excitation. Right: the pendulum rate sampled once per "
                              "wave period after the transient, one colour per initial angle: a "
                              "single point per frequency is a periodic response, a vertical "
                              "smear quasi-periodic or chaotic motion; points near the dashed "
                              "lines are rotation at the forcing frequency, where the black "
                              "power curve should be high. At the map's peak the rms pendulum "
                              f"rate is {rms_map:.3g} rad/s over the map's {periods} periods "
                              f"and {rms_late:.3g} rad/s over periods {5 * periods}-"
                              f"{6 * periods} of a longer run: a rate that falls this way "
                              "means the map's power is the release transient of the initial "
                              "angle, not a steady response.")],
                frames=[dict(src=rel, t=t_frame, caption=f"The map's peak ({f_pk:.3g} Hz, lag "
                             f"{lag_pk:g} deg) at peak pitch in the last period, t = "
                             f"{t_frame:.2f} s.")])
