"""Section 7 (Figs. 5.15-5.19, 5.24): Case I power against the wave frequency and the initial
pendulum angle, what the pendulum does at 0.9 Hz, Case II beside Case III and the section 7
question (model and run length)."""
import os

import numpy as np

import matplotlib.pyplot as plt

from report.runs import row
from report.stated import value
from report.s5_s6_case3 import case3_sweep


S7_REVOLUTION = 0.5  # revolutions in one wave period that count as rotating (not swinging)
S7_SETTLED = 0.75  # share of the last third's periods that rotate, all one way, for "settled"


def s7_behaviour(ts, period):
    """What the pendulum does in a run (Figs. 5.15-5.18): the net revolutions of eta7 in each
    whole wave period; a period with at least S7_REVOLUTION of them rotates (sign = direction);
    the run settles when at least S7_SETTLED of its last third's periods rotate, all the same
    way. Returns (label, reversals between rotating periods, settled direction or 0, the share
    of periods that rotate)."""
    t, eta = ts["t"], ts["eta7"]
    edges = np.arange(t[0], t[-1] + 1e-9, period)
    turns = np.diff(np.interp(edges, t, eta)) / (2 * np.pi)
    signs = [int(np.sign(n)) for n in turns if abs(n) >= S7_REVOLUTION]
    reversals = int(sum(a != b for a, b in zip(signs, signs[1:])))
    last = [int(np.sign(n)) for n in turns[len(turns) * 2 // 3:] if abs(n) >= S7_REVOLUTION]
    n_last = len(turns) - len(turns) * 2 // 3
    settled = 0
    if n_last and len(last) >= S7_SETTLED * n_last and len(set(last)) == 1:
        settled = last[0]
    way = {1: "+", -1: "-"}.get(settled, "")
    times = "once" if reversals == 1 else f"{reversals} times"
    if not signs:
        label = "swings, no full rotation"
    elif settled and reversals == 0:
        label = f"rotates one way ({way})"
    elif settled:
        label = f"reverses {times}, then rotates one way ({way})"
    else:
        label = f"reverses {times}" if reversals else "rotates at times, one way"
    return label, reversals, settled, len(signs) / max(len(turns), 1)


def s7_timeseries(rep, sw, t, freq):
    """Figs. 5.15-5.18: pendulum rate and clutch torque of up to four runs at freq (one of each
    behaviour first), every run at freq classified; returns (figure, rows, one-way fraction)."""
    at = [i for i in np.argsort(t["pendulum.initial_angle"])
          if abs(t["waves.frequency_hz"][i] - freq) < 1e-6]
    runs, rows = [], []
    for i in at:
        case = str(t["case"][i])
        ts = np.genfromtxt(os.path.join(sw.case_dir(case), "timeseries.csv"), delimiter=",",
                           names=True)
        label, rev, settled, frac = s7_behaviour(ts, 1.0 / freq)
        runs.append((i, case, ts, label, settled))
        rows.append(dict(case=case, initial_angle_rad=float(t["pendulum.initial_angle"][i]),
                         behaviour=label, reversals=rev, settled_direction=settled,
                         rotating_fraction=frac, mean_power_w=float(t["mean_power_w"][i])))
    first, kinds = [], set()
    for n, r in enumerate(runs):  # one of each behaviour (and direction) first, then by angle
        kind = (r[3].split(" ")[0], r[4])
        if kind not in kinds:
            kinds.add(kind)
            first.append(n)
    order = first + [n for n in range(len(runs)) if n not in first]
    shown = [runs[n] for n in sorted(order[:4])]  # runs are in angle order
    fig, ax = plt.subplots(2, len(shown), figsize=(max(3.6 * len(shown) + 1, 7), 5.4),
                           sharex=True, squeeze=False)
    for k, (i, case, ts, label, _) in enumerate(shown):
        ax[0, k].plot(ts["t"], ts["eta7_dot"], lw=0.7, label="pendulum rate")
        ax[0, k].set_title(f"initial angle {float(t['pendulum.initial_angle'][i]):.1f} rad\n"
                           f"{label}", fontsize=9)
        ax[1, k].plot(ts["t"], ts["pto_torque"], lw=0.7, color="tab:red", label="clutch torque")
        ax[1, k].set_xlabel("time (s)")
        for a in ax[:, k]:
            a.grid(alpha=0.3)
            a.legend(fontsize=7, loc="upper right")
    ax[0, 0].set_ylabel("relative rate d(eta7)/dt (rad/s)")
    ax[1, 0].set_ylabel("clutch torque (N m)")
    fig.suptitle(f"Figs. 5.15-5.18: Case I at {freq:.3g} Hz\n(dissertation: of four runs two "
                 "settle to rotation, opposite ways; two reverse repeatedly)", fontsize=10)
    one_way = sum(1 for r in rows if r["settled_direction"] != 0) / len(rows) if rows else None
    return rep.savefig(fig, "s7_timeseries"), rows, one_way


def s7_case2(rep, case3):
    """Case II (0.25 kg, 0.06 N m) in the waves of the Case III sweep (its frequencies in its
    order, so that a --part share holds the same frequencies of both) beside Case III (that
    sweep's table case3): pitch, heave and drift of both; returns (figure, rows, the mean
    pitch amplitude ratio)."""
    c = rep.cfg
    sw, t = rep.sweep("s7-case2-frequency", "case2-pendulum-0.25kg.toml",
                      dict({"waves.amplitude": 0.032, "solver.duration": c["s6_duration"],
                            "hydro.model": c["model"], "pendulum.initial_rate": 0.0},
                           **c.get("s6_set", {})),
                      [("waves.frequency_hz", c["s6_freqs"])],
                      "Case II beside Case III (Sec. 5.9, App. C)")
    rows = []
    for i in np.argsort(t["waves.frequency_hz"]):
        fr = float(t["waves.frequency_hz"][i])
        j = np.nonzero(np.abs(case3["waves.frequency_hz"] - fr) < 1e-6)[0]
        if not len(j):
            continue
        j = j[0]
        rows.append(dict(wave_frequency_hz=fr,
                         pitch_case2_rad=float(t["pitch_amplitude_rad"][i]),
                         pitch_case3_rad=float(case3["pitch_amplitude_rad"][j]),
                         heave_case2_m=float(t["heave_amplitude_m"][i]),
                         heave_case3_m=float(case3["heave_amplitude_m"][j]),
                         drift_case2_m_s=float(t["drift_speed_m_s"][i]),
                         drift_case3_m_s=float(case3["drift_speed_m_s"][j]),
                         power_case2_w=float(t["mean_power_w"][i])))
    fig, ax = plt.subplots(1, 3, figsize=(13, 3.6))
    f = [r["wave_frequency_hz"] for r in rows]
    for a, key, lab in ((ax[0], "pitch", "pitch amplitude (rad)"),
                        (ax[1], "heave", "heave amplitude (m)"),
                        (ax[2], "drift", "drift speed (m/s)")):
        unit = {"pitch": "rad", "heave": "m", "drift": "m_s"}[key]
        a.plot(f, [r[f"{key}_case3_{unit}"] for r in rows], "s-", label="Case III, no pendulum")
        a.plot(f, [r[f"{key}_case2_{unit}"] for r in rows], "o--", label="Case II, 0.25 kg")
        a.set_xlabel("wave frequency (Hz)")
        a.set_ylabel(lab)
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    ax[0].set_title("Sec. 5.9: Case II parallels Case III")
    ratio = [r["pitch_case2_rad"] / r["pitch_case3_rad"] for r in rows if r["pitch_case3_rad"]]
    return rep.savefig(fig, "s7_case2"), rows, float(np.mean(ratio)) if ratio else None


def s7_question(rep, freq):
    """The section 7 question (the tank's ~0.30 capture-width ratio and 2 of 4 runs settling to
    one-way rotation at 0.9 Hz): the Fig. 5.24 grid per model and run length of the tier, its
    highest capture-width ratio, where, and how many of the runs at freq settle one way."""
    c = rep.cfg
    rows = []
    for model, duration in c["s7_question"]:
        main = model == c["model"] and duration == c["s7_duration"]
        name = "s7-case1-power" if main else f"s7-question-{model}-{duration:g}s"
        sw, t = rep.sweep(name, "case1-pendulum-1kg.toml",
                          {"solver.duration": duration, "pendulum.initial_rate": 0.0,
                           "hydro.model": model},
                          [("waves.frequency_hz", c["s7_freqs"]),
                           ("pendulum.initial_angle", c["s7_angles"])],
                          "Case I power vs frequency and initial angle (Fig. 5.24)")
        k = int(np.argmax(t["capture_width_ratio"]))
        at = [i for i in range(len(t)) if abs(t["waves.frequency_hz"][i] - freq) < 1e-6]
        settled = 0
        for i in at:
            ts = np.genfromtxt(os.path.join(sw.case_dir(str(t["case"][i])), "timeseries.csv"),
                               delimiter=",", names=True)
            settled += s7_behaviour(ts, 1.0 / freq)[2] != 0
        rows.append(dict(model=model, duration_s=float(duration),
                         max_capture_width_ratio=float(t["capture_width_ratio"][k]),
                         at_hz=float(t["waves.frequency_hz"][k]),
                         one_way=f"{settled} of {len(at)}"))
    return dict(title=f"The section 7 question: model, run length, highest capture-width ratio, "
                f"runs at {freq:.3g} Hz settling to one-way rotation (the tank: "
                f"~{value('capture_width'):.2f}; 2 of 4)",
                rows=rows,
                columns=[("model", "model", ""), ("duration_s", "run length", "s"),
                         ("max_capture_width_ratio", "highest capture-width ratio", "-"),
                         ("at_hz", "at", "Hz"), ("one_way", "one-way", "")])


def section7(rep):
    c = rep.cfg
    sw, t = rep.sweep("s7-case1-power", "case1-pendulum-1kg.toml",
                      {"solver.duration": c["s7_duration"], "pendulum.initial_rate": 0.0,
                       "hydro.model": c["model"]},
                      [("waves.frequency_hz", c["s7_freqs"]),
                       ("pendulum.initial_angle", c["s7_angles"])],
                      "Case I power vs frequency and initial angle (Fig. 5.24)")
    f, ang, power = t["waves.frequency_hz"], t["pendulum.initial_angle"], t["mean_power_w"]
    # The experiment regressed on the pitch/roll response; the waves run along x, so this code's
    # pitch amplitude (summary.json) is that response here.
    response = t["pitch_amplitude_rad"]
    rows = []
    for fr in sorted(set(float(x) for x in f)):
        pw = power[f == fr]
        rows.append(dict(wave_frequency_hz=fr, runs=int(len(pw)), min_power_w=float(pw.min()),
                         mean_power_w=float(pw.mean()), max_power_w=float(pw.max())))
    r2 = None
    if len(power) >= 3 and np.ptp(response) > 0:
        fit = np.polyfit(response, power, 1)
        resid = power - np.polyval(fit, response)
        r2 = float(1 - np.sum(resid ** 2) / np.sum((power - power.mean()) ** 2))
    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    sc = ax[0].scatter(f, power, c=ang, cmap="viridis", label="buoyscope, one run per angle")
    fig.colorbar(sc, ax=ax[0], label="initial pendulum angle (rad)")
    ax[0].set_xlabel("wave frequency (Hz)")
    ax[0].set_ylabel("mean power (W)")
    ax[0].set_title("Fig. 5.24: power vs frequency")
    ax[1].plot(response, power, "o", label="buoyscope" + ("" if r2 is None else
                                                           f" (R^2 = {r2:.2f})"))
    if r2 is not None:
        xs = np.linspace(response.min(), response.max(), 2)
        ax[1].plot(xs, np.polyval(fit, xs), "k-", lw=0.8, label="linear regression")
    ax[1].plot([], [], " ",
               label=f"dissertation: experiment R^2 = {value('power_r2'):g} (Fig. 5.19)")
    ax[1].set_xlabel("pitch amplitude (rad)")
    ax[1].set_ylabel("mean power (W)")
    ax[1].set_title("Fig. 5.19: power vs pitch/roll response")
    for a in ax:
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    plot = rep.savefig(fig, "s7_power")
    fs = sorted(set(float(x) for x in f))
    f09 = min(fs, key=lambda x: abs(x - 0.9))
    ts_plot, behaviour, one_way = s7_timeseries(rep, sw, t, f09)
    case2_plot, case2_rows, pitch_ratio = s7_case2(rep, case3_sweep(rep)[1])
    k = int(np.argmax(power))
    case = str(t["case"][k])
    frame, tf = rep.frame(sw, case, "s7_peak_power")
    video = rep.video(sw, case, "s7_peak_power", column="pto_power")
    return dict(model=c["model"],
                compare=[row("R^2 of mean power on the pitch amplitude", "power_r2", r2,
                             "-"),
                         row("highest capture-width ratio (mean power / wave power through "
                             "the hull diameter)", "capture_width",
                             float(np.max(t["capture_width_ratio"])), "-"),
                         row(f"fraction of the {f09:.3g} Hz runs that settle to rotation in "
                             "one direction", "one_way_090", one_way, "-"),
                         row("Case II / Case III pitch amplitude, mean over the frequencies",
                             "case2_parallel", pitch_ratio, "-")],
                columns=[("wave_frequency_hz", "wave frequency", "Hz"), ("runs", "runs", ""),
                         ("min_power_w", "lowest mean power", "W"),
                         ("mean_power_w", "mean over the angles", "W"),
                         ("max_power_w", "highest mean power", "W")],
                rows=rows,
                figures=[dict(src=plot, caption="Left: one point per run; the dissertation "
                              "finds power consistently low at low frequency and extremely "
                              "variable with the initial angle at the same frequency elsewhere "
                              "(Sec. 5.9). Right: power against the pitch amplitude with "
                              "its least-squares line."),
                         dict(src=ts_plot, caption=f"Pendulum rate and clutch torque of up to "
                              f"four {f09:.3g} Hz runs (one of each behaviour first; every "
                              f"{f09:.3g} Hz run is classified in the table below): a run "
                              "rotates in a wave period when eta7 turns at least half a "
                              "revolution in it, settles when three quarters of the periods of "
                              "its last third rotate, all the same way. The clutch torque is "
                              "+-0.17 N m while it slips and smaller while it sticks."),
                         dict(src=case2_plot, caption="Case II (0.25 kg pendulum, 0.06 N m "
                              "clutch) and Case III (no pendulum) in the same waves: the "
                              "dissertation finds the Case II hull motions close to Case III's "
                              "(App. C).")],
                tables=[dict(title=f"Case I runs at {f09:.3g} Hz: what the pendulum does",
                             rows=behaviour,
                             columns=[("initial_angle_rad", "initial angle", "rad"),
                                      ("behaviour", "behaviour", ""),
                                      ("reversals", "direction reversals", ""),
                                      ("rotating_fraction", "wave periods rotating", "-"),
                                      ("mean_power_w", "mean power", "W"), ("case", "case", "")]),
                        dict(title="Case II beside Case III", rows=case2_rows,
                             columns=[("wave_frequency_hz", "wave frequency", "Hz"),
                                      ("pitch_case2_rad", "pitch, Case II", "rad"),
                                      ("pitch_case3_rad", "pitch, Case III", "rad"),
                                      ("heave_case2_m", "heave, Case II", "m"),
                                      ("heave_case3_m", "heave, Case III", "m"),
                                      ("drift_case2_m_s", "drift, Case II", "m/s"),
                                      ("drift_case3_m_s", "drift, Case III", "m/s"),
                                      ("power_case2_w", "mean power, Case II", "W")]),
                        s7_question(rep, f09)],
                frames=[dict(src=frame, t=tf, caption=f"The run with the most power "
                             f"({float(f[k]):.3g} Hz, initial angle {float(ang[k]):.3g} rad, "
                             f"{case}) at its peak pitch, t = {tf:.2f} s.")],
                videos=[dict(video, caption=f"The run with the most power ({float(f[k]):.3g} Hz, "
                             f"initial angle {float(ang[k]):.3g} rad, {case}), t = "
                             f"{video['t0']:.2f}-{video['t1']:.2f} s around its peak PTO power, "
                             "follow camera: the pendulum against the clutch.")])
