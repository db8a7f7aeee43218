"""The standard figures of a buoyscope run folder, or of a sweep table (`buoyscope plot`).

    buoyscope plot RUN_DIR [--out DIR]       # or: /usr/bin/python3 plot_run.py RUN_DIR [--out DIR]
    buoyscope plot SWEEP_DIR [--out DIR]     # a folder with sweep.csv

Run folder (timeseries.csv, timeseries.columns.csv, summary.json, scenario.resolved.toml, and
wave_components.csv for an irregular sea), one PNG and one PDF each in DIR (default
RUN_DIR/plots):
  motions      heave, roll, pitch, yaw
  surge        surge position with the drift fit over the analysis window
  pendulum     pendulum angle and rate
  pto          clutch (PTO) torque, PTO power with the window's mean, absorbed energy
  waves        incident wave elevation at the hull; for an irregular sea also its spectrum
               (Welch estimate over the analysis window) against the target spectrum
  energy       the energy balance: the cumulative works on the hull and the absorbed energy
Sweep folder (sweep.csv: columns case, status, the axis keys - parameter names such as
pto.torque - and the summary scalars), DIR default SWEEP_DIR/plots: each summary scalar against
the first axis (one line per value of a second axis), the failed cases listed.
Every axis is labelled with its unit (from the column table). Prints one line per figure:
"figure NAME: PATH.png, PATH.pdf; axes: LABEL | LABEL ...".
Needs numpy and matplotlib (Debian's python3-numpy, python3-matplotlib).
"""
import argparse
import csv
import json
import math
import os
import sys

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# Units of the summary scalars of a sweep (from their names: the suffix names the unit).
SUFFIX_UNITS = [("_w_m", "W/m"), ("_m_s", "m/s"), ("_rad_per_rad", "rad/rad"),
                ("_m_per_m", "m/m"), ("_hz", "Hz"), ("_rad", "rad"), ("_w", "W"), ("_j", "J"),
                ("_m", "m"), ("_s", "s"), ("_ratio", "-")]


def unit_of_scalar(name):
    for suffix, unit in SUFFIX_UNITS:
        if name.endswith(suffix):
            return unit
    return "-"


def read_columns(run_dir):
    """name -> (unit, description) from timeseries.columns.csv."""
    path = os.path.join(run_dir, "timeseries.columns.csv")
    cols = {}
    if os.path.exists(path):
        with open(path, newline="") as f:
            for row in csv.DictReader(f):
                cols[row["name"]] = (row["unit"] or "-", row["description"])
    return cols


def read_timeseries(run_dir):
    path = os.path.join(run_dir, "timeseries.csv")
    if not os.path.exists(path):
        raise SystemExit(f"buoyscope plot: {path}: no time series (run `buoyscope simulate` first)")
    data = np.genfromtxt(path, delimiter=",", names=True)
    if data.size < 2:
        raise SystemExit(f"buoyscope plot: {path}: fewer than two samples")
    return {n: np.asarray(data[n], dtype=float) for n in data.dtype.names}


def label(cols, name, text=None, scale_unit=None):
    unit = scale_unit or cols.get(name, ("-", ""))[0]
    return f"{text or name} [{unit}]"


class Figures:
    def __init__(self, out):
        self.out = out
        os.makedirs(out, exist_ok=True)
        self.written = []

    def save(self, fig, name):
        png, pdf = os.path.join(self.out, name + ".png"), os.path.join(self.out, name + ".pdf")
        fig.tight_layout(rect=(0, 0, 1, 0.97) if fig._suptitle is not None else None)
        fig.savefig(png, dpi=110)
        fig.savefig(pdf)
        labels = []
        for ax in fig.axes:
            labels += [ax.get_xlabel(), ax.get_ylabel()]
        print(f"figure {name}: {png}, {pdf}; axes: " + " | ".join(labels))
        plt.close(fig)
        self.written.append(png)


def window_of(summary, t):
    w = summary.get("window", {})
    t0, t1 = w.get("t0_s", t[0]), w.get("t1_s", t[-1])
    return (t >= t0 - 1e-9) & (t <= t1 + 1e-9), t0, t1


def welch(x, fs, n):
    """One-sided spectral density by Welch's method: Hann windows of n samples, half overlap."""
    x = np.asarray(x, dtype=float) - np.mean(x)
    n = min(n, len(x))
    w = np.hanning(n)
    scale = fs * np.sum(w * w)
    segs = [x[s:s + n] for s in range(0, len(x) - n + 1, max(1, n // 2))]
    p = np.mean([np.abs(np.fft.rfft(s * w)) ** 2 for s in segs], axis=0) / scale
    p[1:-1] *= 2
    return np.fft.rfftfreq(n, 1 / fs), p


def plot_run(run_dir, out):
    cols = read_columns(run_dir)
    ts = read_timeseries(run_dir)
    with open(os.path.join(run_dir, "summary.json")) as f:
        summary = json.load(f)
    t = ts["t"]
    win, t0, t1 = window_of(summary, t)
    figs = Figures(out)
    tl = label(cols, "t", "time")
    shade = dict(color="0.9", zorder=0)

    fig, axs = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    axs[0].plot(t, ts["z"], lw=0.8)
    axs[0].set_ylabel(label(cols, "z", "heave z"))
    for ax, name in zip(axs[1:], ("roll", "pitch", "yaw")):
        ax.plot(t, np.degrees(ts[name]), lw=0.8)
        ax.set_ylabel(f"{name} [deg]")
    for ax in axs:
        ax.axvspan(t0, t1, **shade)
        ax.grid(alpha=0.3)
    axs[-1].set_xlabel(tl)
    axs[0].set_title("hull motions (shaded: analysis window)")
    figs.save(fig, "motions")

    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(t, ts["x"], lw=0.8, label="surge x")
    if win.sum() >= 2:
        a, b = np.polyfit(t[win], ts["x"][win], 1)
        ax.plot(t[win], a * t[win] + b, "r--", label=f"drift fit {1000 * a:.3g} mm/s")
    ax.axvspan(t0, t1, **shade)
    ax.set_xlabel(tl)
    ax.set_ylabel(label(cols, "x", "surge x"))
    ax.set_title(f"surge and drift (summary drift speed "
                 f"{1000 * summary.get('drift_speed_m_s', 0):.3g} mm/s)")
    ax.legend()
    ax.grid(alpha=0.3)
    figs.save(fig, "surge")

    fig, axs = plt.subplots(2, 1, figsize=(8, 5.5), sharex=True)
    axs[0].plot(t, np.degrees(ts["eta7"]), lw=0.8)
    axs[0].set_ylabel("pendulum angle eta7 [deg]")
    axs[1].plot(t, ts["eta7_dot"], lw=0.8)
    axs[1].set_ylabel(label(cols, "eta7_dot", "pendulum rate"))
    axs[1].set_xlabel(tl)
    for ax in axs:
        ax.grid(alpha=0.3)
    figs.save(fig, "pendulum")

    fig, axs = plt.subplots(3, 1, figsize=(8, 7.5), sharex=True)
    axs[0].plot(t, ts["pto_torque"], lw=0.8)
    axs[0].set_ylabel(label(cols, "pto_torque", "clutch torque"))
    axs[1].plot(t, ts["pto_power"], lw=0.6)
    mp = summary.get("mean_power_w", 0.0)
    axs[1].plot([t0, t1], [mp, mp], "r-", lw=1.5, label=f"window mean {mp:.4g} W")
    axs[1].legend()
    axs[1].set_ylabel(label(cols, "pto_power", "PTO power"))
    axs[2].plot(t, ts["energy_absorbed"], lw=0.8)
    axs[2].set_ylabel(label(cols, "energy_absorbed", "absorbed energy"))
    axs[2].set_xlabel(tl)
    for ax in axs:
        ax.axvspan(t0, t1, **shade)
        ax.grid(alpha=0.3)
    figs.save(fig, "pto")

    sea = summary.get("sea_state")
    fig, axs = plt.subplots(2 if sea else 1, 1, figsize=(8, 7 if sea else 3.8), squeeze=False)
    axs = axs[:, 0]
    axs[0].plot(t, ts["wave_elevation"], lw=0.7)
    axs[0].set_xlabel(tl)
    axs[0].set_ylabel(label(cols, "wave_elevation", "wave elevation at the hull"))
    axs[0].grid(alpha=0.3)
    if sea:
        fs = 1.0 / np.median(np.diff(t))
        x = ts["wave_elevation"][win] if win.sum() > 64 else ts["wave_elevation"]
        f, p = welch(x, fs, max(32, min(len(x), int(round(20 * sea["tp_s"] * fs)))))
        axs[1].plot(f, p, label="measured (Welch, analysis window)")
        comp = os.path.join(run_dir, "wave_components.csv")
        if os.path.exists(comp):
            c = np.genfromtxt(comp, delimiter=",", names=True)
            order = np.argsort(c["frequency_hz"])
            axs[1].plot(c["frequency_hz"][order], c["target_density_m2_hz"][order], "r--",
                        label="target")
        axs[1].set_xlim(0, min(fs / 2, 4.0 / sea["tp_s"]))
        axs[1].set_xlabel("frequency [Hz]")
        axs[1].set_ylabel("spectral density [m^2/Hz]")
        axs[1].set_title(f"{sea['type']}: Hs {1000 * sea['hs_m']:.3g} mm, Tp {sea['tp_s']:.3g} s, "
                         f"Te {sea['te_s']:.3g} s, J {sea['wave_power_per_metre_w_m']:.3g} W/m")
        axs[1].legend()
        axs[1].grid(alpha=0.3)
    figs.save(fig, "waves")

    fig, ax = plt.subplots(figsize=(8, 4.5))
    pressure = ts["work_hydro"] - ts["work_damping"]
    ax.plot(t, pressure, label="pressure work on the hull")
    ax.plot(t, -ts["work_damping"], label="dissipated by damping and drag")
    ax.plot(t, ts["energy_absorbed"], label="absorbed by the PTO")
    ax.plot(t, ts["work_external"], label="external load work")
    ax.plot(t, ts["work_hydro"] + ts["work_external"] - ts["energy_absorbed"], "k--",
            label="net = change of mechanical energy")
    eb = summary.get("energy_balance", {})
    ax.set_title(f"energy balance (error at the end {eb.get('balance_error_j', float('nan')):.3g} J)")
    ax.set_xlabel(tl)
    ax.set_ylabel("energy [J]")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    figs.save(fig, "energy")
    return figs.written


def fail(msg):
    """A bad input: the message on stderr and exit 2 (buoyscope's input-error code)."""
    print(f"buoyscope plot: {msg}", file=sys.stderr)
    sys.exit(2)


# Summary columns that describe the run rather than its result (not drawn by default).
SWEEP_SKIP_PREFIXES = ("window.", "energy_balance.t", "load_means.window", "initial_position")
SWEEP_SKIP = {"duration_s", "hull_diameter_m", "initial_position_is_equilibrium"}


_SPEC = []  # the parameter table's spec(key), looked up once (empty list: not yet)


def param_spec(key):
    """The parameter's spec dict, None when the key is not a parameter, False without the module."""
    if not _SPEC:
        try:
            import buoyscope
            _SPEC.append(buoyscope.Scenario().spec)
        except ImportError:
            _SPEC.append(None)
    if _SPEC[0] is None:
        return False
    try:
        return _SPEC[0](key)
    except Exception:
        return None


def is_parameter(key):
    """Whether a column name is a scenario parameter key (an axis of the sweep)."""
    spec = param_spec(key)
    if spec is False:
        return "." in key and not key.startswith(("window.", "energy_balance.", "load_means."))
    return spec is not None


def sweep_h5(sweep_dir):
    """(column -> unit, axis keys, perturbed keys) from sweep.h5 (beside sweep.csv: its columns'
    units and the sweep file's text); ({}, None, None) without it or h5py."""
    path = os.path.join(sweep_dir, "sweep.h5")
    try:
        import h5py
        import tomllib
        with h5py.File(path, "r") as f:
            text = lambda v: v.decode() if isinstance(v, bytes) else str(v)
            units = {k: text(v.attrs.get("units", "")) for k, v in f["table"].items()}
            spec = tomllib.loads(text(f.attrs["sweep"]))
        return (units, [a["key"] for a in spec.get("axis", [])],
                [p["key"] for p in spec.get("perturb", [])])
    except Exception:
        return {}, None, None


def number(text):
    try:
        return float(text)
    except ValueError:
        return None


def sweep_layout(path, rows, names, axis_keys, perturb_keys):
    """The axis columns (the sweep's [[axis]] keys; without sweep.h5 the parameter keys right
    after status), the perturbed keys and the drawn scalars: numeric summary columns that vary
    over the finished cases."""
    for need in ("case", "status"):
        if need not in names:
            fail(f"{path}: no '{need}' column (a sweep table has case, status, the axis keys "
                 f"and the summary scalars)")
    params = []
    for n in names[names.index("status") + 1:]:
        if n == "replica" or is_parameter(n):
            params.append(n)
        else:
            break
    if axis_keys is not None:
        axes = [n for n in params if n in axis_keys]
        perturbed = [n for n in params if n in (perturb_keys or [])]
    else:  # sweep.csv alone: a perturbed key stands just before replica
        perturbed = [params[params.index("replica") - 1]] if "replica" in params[1:] else []
        axes = [n for n in params if n != "replica" and n not in perturbed]
    if not axes:
        fail(f"{path}: no axis column (parameter keys such as pto.torque after 'status')")
    done = [r for r in rows if r["status"] in ("done", "ok")]
    scalars = []
    for n in names[names.index("status") + 1 + len(params):]:
        if n in SWEEP_SKIP or n.startswith(SWEEP_SKIP_PREFIXES) or n == "error":
            continue
        if "." in n and n != "energy_balance.balance_error_j":
            continue  # the load budget's parts: in sweep.h5, not drawn
        vals = [number(r[n]) for r in done if r[n] != ""]
        if not vals or any(v is None for v in vals):
            continue
        if max(vals) - min(vals) <= 1e-12 * max(1.0, abs(max(vals))):
            continue  # the same in every case
        if any(all(number(r[n]) == number(r[a]) for r in done) for a in axes):
            continue  # a copy of an axis (wave_frequency_hz of a frequency sweep)
        scalars.append(n)
    return axes, perturbed, done, scalars


def plot_sweep(sweep_dir, out, columns=None):
    path = os.path.join(sweep_dir, "sweep.csv")
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except (OSError, csv.Error, UnicodeDecodeError) as e:
        fail(f"{path}: cannot read the sweep table ({e})")
    if not rows:
        fail(f"{path}: no cases")
    names = list(rows[0].keys())
    units, axis_keys, perturb_keys = sweep_h5(sweep_dir)
    axes, perturbed, done, scalars = sweep_layout(path, rows, names, axis_keys, perturb_keys)
    if columns:
        unknown = [c for c in columns if c not in names]
        if unknown:
            fail(f"{path}: no column {', '.join(unknown)} (columns: {', '.join(names)})")
        scalars = columns
    failed = [r["case"] for r in rows if r["status"] == "failed"]
    pending = [r["case"] for r in rows if r["status"] not in ("done", "ok", "failed")]
    if not done:
        fail(f"{path}: no finished case to draw ({len(failed)} failed, {len(pending)} pending)")
    if not scalars:
        fail(f"{path}: no summary column varies over the finished cases")
    unit = lambda n: units.get(n) or (sweep_unit(n) if n in axes else unit_of_scalar(n)) or "-"
    figs = Figures(out)
    x_key = axes[0]
    # Lines: one per value of the second axis, else per replica of a perturbation sweep.
    group_key = axes[1] if len(axes) > 1 else ("replica" if "replica" in names else None)
    xnum = all(number(r[x_key]) is not None for r in done)
    key = (lambda v: (number(v) is None, number(v) or 0, v))
    groups = sorted({r[group_key] for r in done}, key=key) if group_key else [None]
    colors = plt.cm.viridis(np.linspace(0, 0.9, len(groups)))
    ncol = 2 if len(scalars) > 1 else 1
    nrow = max(1, math.ceil(len(scalars) / ncol))
    fig, axs = plt.subplots(nrow, ncol, figsize=(5 * ncol, 3.0 * nrow + 0.6), squeeze=False)
    for i, s in enumerate(scalars):
        ax = axs[i // ncol][i % ncol]
        for g, col in zip(groups, colors):
            sel = sorted((r for r in done if g is None or r[group_key] == g),
                         key=lambda r: key(r[x_key]))
            xs = [number(r[x_key]) if xnum else r[x_key] for r in sel]
            ys = [number(r[s]) if number(r[s]) is not None else float("nan") for r in sel]
            ax.plot(xs, ys, "o-", ms=3, color=col if group_key else None,
                    label=None if g is None else f"{group_key} = {g}")
        ax.set_xlabel(f"{x_key} [{unit(x_key)}]")
        ax.set_ylabel(f"{s} [{unit(s)}]")
        ax.grid(alpha=0.3)
        if group_key and i == 0:
            ax.legend(fontsize=7)
    for j in range(len(scalars), nrow * ncol):
        axs[j // ncol][j % ncol].axis("off")
    title = f"sweep {os.path.basename(os.path.abspath(sweep_dir))}: {len(done)} cases"
    if failed:
        title += f"; failed: {', '.join(failed[:8])}{' ...' if len(failed) > 8 else ''}"
    if pending:
        title += f"; pending: {len(pending)}"
    if len(axes) > 2:
        title += f"; also varied: {', '.join(axes[2:])}"
    if perturbed:
        title += f"; perturbed: {', '.join(perturbed)}"
    fig.suptitle(title)
    figs.save(fig, "sweep")
    print(f"sweep: {len(done)} cases drawn, {len(failed)} failed, {len(pending)} pending; "
          f"axes {', '.join(axes)}; {len(scalars)} columns")
    return figs.written


def sweep_unit(key):
    spec = param_spec(key)
    return (spec["unit"] or "-") if spec else "-"


def main(argv):
    ap = argparse.ArgumentParser(prog="buoyscope plot", description=__doc__.split("\n")[0])
    ap.add_argument("dir", help="a run folder (simulate) or a sweep folder (sweep.csv)")
    ap.add_argument("--out", help="folder of the figures (default DIR/plots)")
    ap.add_argument("--columns", help="sweep: the summary columns to draw, comma-separated "
                    "(default: every summary scalar that varies over the finished cases)")
    a = ap.parse_args(argv)
    if not os.path.isdir(a.dir):
        fail(f"{a.dir}: no such folder")
    out = a.out or os.path.join(a.dir, "plots")
    try:
        os.makedirs(out, exist_ok=True)
        probe = os.path.join(out, ".buoyscope-plot-probe")
        open(probe, "w").close()
        os.remove(probe)
    except OSError as e:
        fail(f"{out}: cannot write the figures there ({e.strerror}); choose another --out")
    if os.path.exists(os.path.join(a.dir, "sweep.csv")):
        written = plot_sweep(a.dir, out, a.columns.split(",") if a.columns else None)
    else:
        if a.columns:
            fail("--columns is for a sweep folder (one with sweep.csv)")
        written = plot_run(a.dir, out)
    print(f"wrote {len(written)} figures (PNG and PDF) to {out}")


if __name__ == "__main__":
    main(sys.argv[1:])
