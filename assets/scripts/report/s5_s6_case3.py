"""Sections 5 and 6: Case III in regular waves (one sweep for both). Section 5 (Table 5.2,
Figs. 5.7-5.14): the free motions per wave frequency with their time series; section 6
(Figs. 5.20-5.23): drift and encounter frequency against the wave frequency, with the wave-group
and amplitude studies of the drift question."""
import json
import os
import sys

import numpy as np

import matplotlib.pyplot as plt

from report.runs import row
from report.stated import STATED, value

# The dissertation's time-series figure of each wave frequency (Figs. 5.8-5.14).
S5_FIGURES = {0.65: "5.8", 0.75: "5.9", 0.80: "5.10", 0.85: "5.11", 0.90: "5.12", 0.95: "5.13",
              1.0: "5.14"}


def case3_sweep(rep):
    """Case III in 3.2 cm regular waves over the s6 frequencies (the numerical runs of Sec. 5.9):
    the sweep of sections 5 and 6 (the second to ask finds its cases done)."""
    c = rep.cfg
    return rep.sweep("s6-case3-frequency", "case3-no-pendulum.toml",
                     dict({"waves.amplitude": 0.032, "solver.duration": c["s6_duration"],
                           "hydro.model": c["model"]}, **c.get("s6_set", {})),
                     [("waves.frequency_hz", c["s6_freqs"])],
                     "Case III drift vs wave frequency (Figs. 5.22, 5.23)")


def s5_timeseries(rep, sw, case, freq):
    """Figs. 5.8-5.14 from one run: heave, roll and pitch (top), surge (bottom), the analysis
    window of summary.json dashed."""
    d = sw.case_dir(case)
    ts = np.genfromtxt(os.path.join(d, "timeseries.csv"), delimiter=",", names=True)
    win = json.load(open(os.path.join(d, "summary.json")))["window"]
    fig_no = next((n for fr, n in S5_FIGURES.items() if abs(fr - freq) < 1e-6), None)
    fig, ax = plt.subplots(2, 1, figsize=(9, 5.2), sharex=True)
    ax[0].plot(ts["t"], ts["pitch"], lw=0.9, label="pitch")
    ax[0].plot(ts["t"], ts["roll"], lw=0.9, label="roll")
    ax[0].set_ylabel("angle (rad)")
    hv = ax[0].twinx()
    hv.plot(ts["t"], ts["z"], color="tab:green", lw=0.9, label="heave")
    hv.set_ylabel("heave z (m)")
    ax[1].plot(ts["t"], ts["x"], lw=0.9, color="tab:purple", label="surge x")
    ax[1].set_ylabel("surge x (m)")
    ax[1].set_xlabel("time (s)")
    for a in ax:
        for tw in (win["t0_s"], win["t1_s"]):
            a.axvline(tw, color="k", ls="--", lw=0.8)
        a.grid(alpha=0.3)
    ax[1].plot([], [], "k--", lw=0.8, label="analysis window (summary.json)")
    h0, l0 = ax[0].get_legend_handles_labels()
    h1, l1 = hv.get_legend_handles_labels()
    ax[0].legend(h0 + h1, l0 + l1, fontsize=7, loc="upper right")
    ax[1].legend(fontsize=7, loc="upper left")
    ax[0].set_title(f"{freq:.3g} Hz" + (f" (the dissertation's Fig. {fig_no})" if fig_no else ""))
    name = "s5_timeseries_%03d" % round(freq * 100)
    caption = (f"{freq:.3g} Hz ({case}): heave, roll and pitch above, surge below; the dashed "
               "lines bracket the analysis window of the numbers in the table"
               + (f", as in the dissertation's Fig. {fig_no}." if fig_no else "."))
    return dict(src=rep.savefig(fig, name), caption=caption)


def case3_columns(t):
    """The quantities sections 5 and 6 take from finished Case III cases t (in t's order): wave
    frequency, drift, Stokes drift, encounter frequency, pitch amplitude, drift / Stokes."""
    u, us = t["drift_speed_m_s"], t["stokes_drift_m_s"]
    return (t["waves.frequency_hz"], u, us, t["encounter_frequency_hz"],
            t["pitch_amplitude_rad"], u / us)


def value_at(f, freq, values, tol=1e-6):
    """values at the wave frequency freq of f (within tol), or None when no case has it."""
    near = np.nonzero(np.abs(f - freq) < tol)[0]
    return float(values[near[0]]) if len(near) else None


def section5(rep):
    c = rep.cfg
    sw, t = case3_sweep(rep)
    f_all = t["waves.frequency_hz"]
    want = np.array(c["s5_freqs"])
    keep = [i for i in np.argsort(f_all) if np.min(np.abs(want - f_all[i])) < 1e-6]
    if not keep:
        sys.exit("report_dissertation: s5: none of the s5 frequencies is a done case of the "
                 "s6 sweep")
    t = t[keep]
    f, u, us, fe, pitch, ratio = case3_columns(t)
    rao = t["pitch_rao_rad_per_rad"]
    k = int(np.argmax(ratio))

    def at(freq, values):
        return value_at(f, freq, values)

    rows = [dict(wave_frequency_hz=float(t["waves.frequency_hz"][i]),
                 wave_amplitude_m=float(sw.scenario(str(t["case"][i]))["waves.amplitude"]),
                 pitch_amplitude_rad=float(pitch[i]), pitch_rao=float(rao[i]),
                 heave_amplitude_m=float(t["heave_amplitude_m"][i]),
                 drift_speed_m_s=float(u[i]), encounter_frequency_hz=float(fe[i]),
                 stokes_drift_m_s=float(us[i]), drift_over_stokes=float(ratio[i]))
            for i in range(len(f))]
    fig, ax = plt.subplots(1, 4, figsize=(16, 4))
    ax[0].plot(f, rao, "o-", label="buoyscope")
    ax[0].axvline(STATED["pitch_exp"]["value"], color="grey", lw=0.8, ls=":",
                  label=f"measured pitch natural frequency {value('pitch_exp'):g} Hz (Sec. 5.4)")
    ax[0].set_xlabel("wave frequency (Hz)")
    ax[0].set_ylabel("pitch RAO: pitch amplitude / (k a) (-)")
    ax[0].set_title("Table 5.2: pitch RAO")
    ax[1].plot(f, u * 1000, "o-", label="buoyscope drift")
    ax[1].plot(f, us * 1000, "s:", color="grey", label="Stokes drift w k a^2 (eq. 5.1)")
    ax[1].set_xlabel("wave frequency (Hz)")
    ax[1].set_ylabel("drift speed (mm/s)")
    ax[1].set_title("Table 5.2: drift speed")
    ax[2].plot(f, fe, "o-", label="buoyscope")
    ax[2].plot(f, f, color="grey", lw=0.8, ls=":", label="no drift (f_e = f)")
    for key, fr in (("fe_065", 0.65), ("fe_080", 0.80), ("fe_085", 0.85)):
        ax[2].plot([fr], [STATED[key]["value"]], "r^", label=None if key != "fe_065" else
                   "dissertation (Sec. 5.7, Figs. 5.8, 5.10, 5.11)")
    ax[2].set_xlabel("wave frequency (Hz)")
    ax[2].set_ylabel("encounter frequency (Hz)")
    ax[2].set_title("Table 5.2: encounter frequency")
    ax[3].plot(fe, ratio, "o", label="buoyscope")
    ax[3].axvline(STATED["lockin_fe"]["value"], color="tab:red", lw=0.8, ls="--",
                  label=f"dissertation: peak at f_e ~{value('lockin_fe'):g} Hz (Sec. 5.7)")
    ax[3].axhline(STATED["fast_ratio"]["value"], color="tab:red", lw=0.8, ls=":",
                  label=f"dissertation: ~{value('fast_ratio'):g}x Stokes near resonance")
    ax[3].plot([STATED["fe_065"]["value"]], [STATED["ratio_065"]["value"]], "r^",
               label=f"dissertation: ~{value('ratio_065'):g}x at 0.65 Hz, "
                     f"f_e ~{value('fe_065'):g} Hz (Fig. 5.8)")
    ax[3].set_xlabel("encounter frequency (Hz)")
    ax[3].set_ylabel("drift speed / Stokes drift (-)")
    ax[3].set_title("Fig. 5.7: nondimensional drift")
    for a in ax:
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    plot = rep.savefig(fig, "s5_table52")
    series = [s5_timeseries(rep, sw, str(t["case"][i]), float(f[i])) for i in range(len(f))]
    j = int(np.argmax(rao))
    case = str(t["case"][j])
    frame, tf = rep.frame(sw, case, "s5_peak_rao")
    video = rep.video(sw, case, "s5_peak_rao")
    return dict(model=c["model"] + " (3.2 cm waves as the dissertation's numerical runs, Sec. "
                "5.9; the experiment of Table 5.2 had 3.1 cm in the steady part of its wave "
                "groups; the cases are those of section 6)",
                compare=[row("encounter frequency in 0.80 Hz waves", "fe_080", at(0.80, fe), "Hz"),
                         row("encounter frequency in 0.85 Hz waves", "fe_085", at(0.85, fe), "Hz"),
                         row("encounter frequency in 0.65 Hz waves", "fe_065", at(0.65, fe), "Hz"),
                         row("drift / Stokes drift at 0.65 Hz", "ratio_065", at(0.65, ratio), "-"),
                         row("encounter frequency at the largest drift / Stokes", "lockin_fe",
                             float(fe[k]), "Hz"),
                         row("pitch amplitude at the largest drift / Stokes", "fast_pitch",
                             float(pitch[k]), "rad"),
                         row("largest drift / Stokes drift", "fast_ratio", float(ratio[k]), "-")],
                columns=[("wave_frequency_hz", "wave frequency", "Hz"),
                         ("wave_amplitude_m", "wave amplitude", "m"),
                         ("pitch_amplitude_rad", "pitch amplitude", "rad"),
                         ("pitch_rao", "pitch RAO", "-"),
                         ("heave_amplitude_m", "heave amplitude", "m"),
                         ("drift_speed_m_s", "drift speed", "m/s"),
                         ("encounter_frequency_hz", "encounter frequency", "Hz"),
                         ("stokes_drift_m_s", "Stokes drift", "m/s"),
                         ("drift_over_stokes", "drift / Stokes", "-")],
                rows=rows,
                figures=[dict(src=plot, caption="Table 5.2 as plots: the pitch RAO (pitch "
                              "amplitude over the wave slope k a), the drift beside the Stokes "
                              "drift, the encounter frequency (red: the dissertation's stated "
                              "values) and, right, Fig. 5.7: the drift over the Stokes drift "
                              "against the encounter frequency, whose experimental peak lies "
                              f"just below the {value('pitch_exp'):g} Hz pitch resonance.")]
                + series,
                frames=[dict(src=frame, t=tf, caption=f"The case with the largest pitch RAO "
                             f"({float(f[j]):.3g} Hz, {case}) at its peak pitch, t = {tf:.2f} s.")],
                videos=[dict(video, caption=f"The case with the largest pitch RAO "
                             f"({float(f[j]):.3g} Hz, {case}), t = {video['t0']:.2f}-"
                             f"{video['t1']:.2f} s around its peak pitch, follow camera.")])


def s6_groups(rep, regular):
    """The tank's wave groups (Sec. 5.7: leading and trailing waves 10-20 % higher than the steady
    part) against the regular waves with a ramp: does the transient start a drift that the steady
    waves keep? One row per frequency of both sweeps."""
    c = rep.cfg
    _, g = rep.sweep("s6-case3-group", "case3-no-pendulum.toml",
                     dict({"waves.amplitude": 0.032, "solver.duration": c["s6_duration"],
                           "hydro.model": c["model"], "waves.type": "group"}, **c.get("s6_set", {})),
                     [("waves.frequency_hz", c["s6_group_freqs"])],
                     "Case III in wave groups (Sec. 5.7)")
    rows = []
    for f in sorted(g["waves.frequency_hz"]):
        i = np.nonzero(np.abs(regular["waves.frequency_hz"] - f) < 1e-6)[0]
        j = np.nonzero(np.abs(g["waves.frequency_hz"] - f) < 1e-6)[0]
        if len(i) == 0 or len(j) == 0:
            continue
        r, q = regular[i[0]], g[j[0]]
        rows.append(dict(wave_frequency_hz=float(f),
                         regular_over_stokes=float(r["drift_speed_m_s"] / r["stokes_drift_m_s"]),
                         group_over_stokes=float(q["drift_speed_m_s"] / q["stokes_drift_m_s"]),
                         regular_fe_hz=float(r["encounter_frequency_hz"]),
                         group_fe_hz=float(q["encounter_frequency_hz"])))
    return dict(title="Wave groups (leading waves 15 % high for 2 periods) against regular "
                "waves with a ramp", rows=rows,
                columns=[("wave_frequency_hz", "wave frequency", "Hz"),
                         ("regular_over_stokes", "drift / Stokes, regular", "-"),
                         ("group_over_stokes", "drift / Stokes, group", "-"),
                         ("regular_fe_hz", "encounter, regular", "Hz"),
                         ("group_fe_hz", "encounter, group", "Hz")])


def s6_amplitude(rep):
    """The drift question's amplitude study: Case III soft-moored (20 N/m, 20 N s/m, so the mean
    force is measured rather than a drift) at several wave amplitudes; the mean wave force along
    the waves over A^2 and its largest parts. Linear theory makes force / A^2 independent of A."""
    c = rep.cfg
    _, t = rep.sweep("s6-case3-amplitude", "case3-no-pendulum.toml",
                     dict({"solver.duration": c["s6_amp_duration"], "hydro.model": c["model"],
                           "external.mooring_stiffness": 20.0,
                           "external.mooring_damping": 20.0}, **c.get("s6_set", {})),
                     [("waves.frequency_hz", c["s6_amp_freqs"]), ("waves.amplitude", c["s6_amps"])],
                     "Case III mean wave force against wave amplitude (the drift question)")
    names = [n for n in t.dtype.names if n.startswith("load_means.parts.")
             and n.endswith(".along_waves_n") and ".external." not in n and ".gravity." not in n]
    rows = []
    for r in sorted(t, key=lambda r: (r["waves.frequency_hz"], r["waves.amplitude"])):
        A2 = float(r["waves.amplitude"]) ** 2
        parts = {n.split(".")[2]: float(r[n]) for n in names if np.isfinite(r[n])}
        total = sum(parts.values())
        big = sorted(parts.items(), key=lambda kv: -abs(kv[1]))[:3]
        rows.append(dict(wave_frequency_hz=float(r["waves.frequency_hz"]),
                         amplitude_m=float(r["waves.amplitude"]),
                         pitch_amplitude_rad=float(r["pitch_amplitude_rad"]),
                         mean_wave_force_n=total, force_over_a2=total / A2,
                         largest_parts=", ".join(f"{k} {v / A2:.0f}" for k, v in big)))
    return dict(title="Mean wave force along the waves against amplitude, soft-moored "
                "(N / m^2 = force / A^2; largest parts / A^2)", rows=rows,
                columns=[("wave_frequency_hz", "wave frequency", "Hz"),
                         ("amplitude_m", "wave amplitude", "m"),
                         ("pitch_amplitude_rad", "pitch amplitude", "rad"),
                         ("mean_wave_force_n", "mean wave force", "N"),
                         ("force_over_a2", "force / A^2", "N/m^2"),
                         ("largest_parts", "largest parts / A^2", "")])


S6_NOTE = ("The drift question (docs/validation.md \"The drift question with the new rungs\" and "
           "\"The amplitude study\"): linear theory gives this hull a mean wave force of only "
           "0.02-0.35 N at 0.70-0.90 Hz in 3.2 cm waves; a rung whose second-order force is complete "
           "(the weak-scatterer) drifts a few times the Stokes drift, a linear rung (cummins, the "
           "shipped default) within about 1 x, and a rung with only the body-exact Froude-Krylov "
           "pressure (froude-krylov) 10-16 x, which is its artefact, not evidence. The wave-group and "
           "amplitude tables below are this report's own runs with its model. The tank's fast "
           f"drift and its lock-in near {value('lockin_fe'):g} Hz are reached by no rung; nothing "
           "was tuned to reach them.")


def section6(rep):
    c = rep.cfg
    sw, t = case3_sweep(rep)
    order = np.argsort(t["waves.frequency_hz"])
    t = t[order]
    f, u, us, fe, pitch, ratio = case3_columns(t)
    k = int(np.argmax(ratio))
    at065 = value_at(f, 0.65, ratio, tol=0.005)
    rows = [dict(wave_frequency_hz=float(a), drift_speed_m_s=float(b), stokes_drift_m_s=float(s),
                 drift_over_stokes=float(r), encounter_frequency_hz=float(e),
                 pitch_amplitude_rad=float(p))
            for a, b, s, r, e, p in zip(f, u, us, ratio, fe, pitch)]
    fig, ax = plt.subplots(1, 4, figsize=(16, 4))
    ax[0].plot(f, ratio, "o-", label="buoyscope")
    ax[0].axhline(1, color="grey", lw=0.8, ls=":", label="Stokes drift")
    ax[0].axhline(STATED["fast_ratio"]["value"], color="tab:red", lw=0.8, ls="--",
                  label=f"dissertation: ~{value('fast_ratio'):g}x near resonance (Sec. 5.7)")
    ax[0].plot([0.65], [STATED["ratio_065"]["value"]], "r^",
               label=f"dissertation: ~{value('ratio_065'):g}x at 0.65 Hz (Fig. 5.8)")
    ax[0].set_xlabel("wave frequency (Hz)")
    ax[0].set_ylabel("drift speed / Stokes drift (-)")
    ax[0].set_title("Fig. 5.22: drift")
    ax[1].plot(f, fe, "o-", label="buoyscope")
    ax[1].plot(f, f, color="grey", lw=0.8, ls=":", label="no drift (f_e = f)")
    ax[1].axhline(STATED["lockin_fe"]["value"], color="tab:red", lw=0.8, ls="--",
                  label=f"dissertation: peak drift at f_e ~{value('lockin_fe'):g} Hz (Sec. 5.7)")
    ax[1].set_xlabel("wave frequency (Hz)")
    ax[1].set_ylabel("encounter frequency (Hz)")
    ax[1].set_title("Fig. 5.23: encounter frequency")
    ax[3].plot(fe, ratio, "o", label="buoyscope")
    ax[3].axvline(STATED["lockin_fe"]["value"], color="tab:red", lw=0.8, ls="--",
                  label=f"dissertation: peak drift at f_e ~{value('lockin_fe'):g} Hz (Sec. 5.7)")
    ax[3].set_xlabel("encounter frequency (Hz)")
    ax[3].set_ylabel("drift speed / Stokes drift (-)")
    ax[3].set_title("Figs. 5.7, 5.23: drift vs encounter frequency")
    ax[2].plot(f, pitch, "o-", label="buoyscope")
    ax[2].axhline(STATED["fast_pitch"]["value"], color="tab:red", lw=0.8, ls="--",
                  label=f"dissertation: ~{value('fast_pitch'):g} rad with fast drift (Sec. 5.7)")
    ax[2].set_xlabel("wave frequency (Hz)")
    ax[2].set_ylabel("pitch amplitude (rad)")
    ax[2].set_title("pitch amplitude")
    for a in ax:
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    plot = rep.savefig(fig, "s6_drift")
    case = str(t["case"][k])
    frame, tf = rep.frame(sw, case, "s6_peak_drift")
    video = rep.video(sw, case, "s6_peak_drift")
    return dict(model=c["model"],
                compare=[row("largest drift / Stokes drift", "fast_ratio", float(ratio[k]), "-"),
                         row("encounter frequency at the largest drift", "lockin_fe",
                             float(fe[k]), "Hz"),
                         row("pitch amplitude at the largest drift", "fast_pitch",
                             float(pitch[k]), "rad"),
                         row("drift / Stokes drift at 0.65 Hz", "ratio_065", at065, "-")],
                columns=[("wave_frequency_hz", "wave frequency", "Hz"),
                         ("drift_speed_m_s", "drift speed", "m/s"),
                         ("stokes_drift_m_s", "Stokes drift", "m/s"),
                         ("drift_over_stokes", "drift / Stokes", "-"),
                         ("encounter_frequency_hz", "encounter frequency", "Hz"),
                         ("pitch_amplitude_rad", "pitch amplitude", "rad")],
                rows=rows,
                figures=[dict(src=plot, caption="Left: drift over the Stokes drift, where the "
                              "dissertation's experiment is an order of magnitude above it near "
                              "resonance. Middle: a lock-in shows as a flat encounter frequency "
                              "below the no-drift diagonal. Third: pitch amplitude. Right: the drift "
                              "against the encounter frequency, where the dissertation's peak "
                              "lies just below the pitch resonance.")],
                frames=[dict(src=frame, t=tf, caption=f"The case with the largest drift "
                             f"({float(f[k]):.3g} Hz, {case}) at its peak pitch, t = {tf:.2f} s.")],
                videos=[dict(video, caption=f"The case with the largest drift ({float(f[k]):.3g} "
                             f"Hz, {case}), t = {video['t0']:.2f}-{video['t1']:.2f} s around its "
                             "peak pitch, follow camera: the hull moving down-wave with the "
                             "waves.")],
                tables=[s6_groups(rep, t), s6_amplitude(rep)],
                notes=[S6_NOTE])
