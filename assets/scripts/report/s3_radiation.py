"""Section 3 (Ch. 4, App. C.1): the BIM's forced heave and surge of the hemisphere against
Hulme (1982), the convergence sets about the grid, the Gaussian hump against Cauchy-Poisson and
the numerical beach (`buoyscope radiation`, `hump`, `beach`, -j at a time)."""
import os

import numpy as np

import matplotlib.pyplot as plt

import buoyscope as bs

from report.references import bessel_j0_y0, cauchy_poisson, hulme_table
from report.runs import ASSETS, SCENARIOS, reference_row, render_once, run_jobs

# The radiation discretizations: "tiny" the grid of tests/cli/bim_commands_test.cpp (8 x 4 body
# panels, 8 nodes per wavelength; the smoke tier), "coarse" the unit-tier grid of
# tests/bim/radiation_test.cpp
# (12 x 6 body panels, 10 nodes per wavelength, inner region 0.5 and beach 1.0 wavelengths),
# "default" the dissertation's (Sec. 4.6: 16 x 9, 30 nodes per wavelength, T/100).
S3_GRIDS = {"tiny": ["hull.radial_sections=8", "hull.vertical_sections=4",
                     "hydro.bim.nodes_per_wavelength=8", "hydro.bim.inner_radius=0.4",
                     "hydro.bim.beach_width=0.5"],
            "coarse": ["hull.radial_sections=12", "hull.vertical_sections=6",
                       "hydro.bim.nodes_per_wavelength=10", "hydro.bim.inner_radius=0.5",
                       "hydro.bim.beach_width=1.0"],
            "default": []}
# The convergence sets about each grid (App. C.1): steps per period, body panels (radial x
# vertical), free-surface nodes per wavelength; the middle value is the grid's own.
S3_CONVERGENCE = {"coarse": dict(steps=[80, 100, 130], body=[(8, 4), (12, 6), (16, 9)],
                                 surface=[8, 10, 15]),
                  "default": dict(steps=[80, 100, 200], body=[(8, 4), (16, 9), (24, 13)],
                                  surface=[15, 30, 45])}


def radiation_job(rep, mode, ka, grid, extra=(), steps=None):
    """The `buoyscope radiation` run of one ka on a grid (S3_GRIDS) with extra --set and an
    explicit step count (None: the command's default, raised to the stability limit): a job
    for run_jobs, named by its settings."""
    c = rep.cfg
    name = f"s3-{mode}-ka{ka:g}-{grid}" + "".join(
        "-" + e.split(".")[-1].replace("_sections", "").replace("nodes_per_wavelength", "npw")
        .replace("=", "") for e in extra) + ("" if steps is None else f"-spp{steps}")
    csv = os.path.join(rep.out, "sweeps", name + ".csv")
    args = ["radiation", "--radius", "1", "--mode", mode, "--ka", repr(float(ka)), "--out", csv,
            "--periods", str(c["s3_periods"]), "--fit-periods", "3" if c["s3_periods"] >= 6
            else "2"]
    if steps is not None:
        args += ["--steps-per-period", str(steps)]
    for s in list(S3_GRIDS[grid]) + list(extra):
        args += ["--set", s]
    return name, args, [csv]


def radiation_result(job, walls):
    name, _, (csv,) = job
    r = np.genfromtxt(csv, delimiter=",", names=True)
    return dict(added_mass=float(r["added_mass"]), damping=float(r["damping"]),
                added_mass_inf=float(r["added_mass_inf"]), unknowns=int(r["unknowns"]),
                wall_s=float(walls[name]))


HUMP_HEIGHT, HUMP_WIDTH = 0.01, 0.4  # the Gaussian hump's height and width (m)


def convergence_jobs(rep, grid):
    """The convergence sets about the grid's own (App. C.1; ka = 1), keyed (mode, kind, value).
    The middle value of each set is the grid's own: that run is the Hulme run at ka = 1 (the
    default 100 steps per period, above the stability limit there)."""
    c = rep.cfg
    conv_jobs = {}
    if not c["s3_convergence_modes"]:
        return conv_jobs
    cs = S3_CONVERGENCE[grid]
    for mode in c["s3_convergence_modes"]:
        for kind in ("steps", "body", "surface"):
            for i, v in enumerate(cs[kind]):
                extra, steps = [], None
                if i != 1 and kind == "steps":
                    steps = v
                elif i != 1 and kind == "body":
                    extra = [f"hull.radial_sections={v[0]}", f"hull.vertical_sections={v[1]}"]
                elif i != 1:
                    extra = [f"hydro.bim.nodes_per_wavelength={v}"]
                conv_jobs[(mode, kind, v)] = radiation_job(rep, mode, 1.0, grid, extra, steps)
    return conv_jobs


def free_surface_jobs(rep, hump_csv, beach_csv):
    """The hump's and the beach's commands, where the tier has them."""
    c = rep.cfg
    other = []
    if c["s3_hump"]:
        other.append(("s3-hump", ["hump", "--amplitude", repr(HUMP_HEIGHT), "--width",
                                  repr(HUMP_WIDTH), "--out", hump_csv], [hump_csv]))
    if c["s3_beach"]:
        other.append(("s3-beach", ["beach", "--radius", "1", "--ka", "1", "--periods", "8",
                                   "--fit-periods", "1", "--steps-per-period", "70", "--out",
                                   beach_csv, "--set", "hull.radial_sections=12", "--set",
                                   "hull.vertical_sections=6", "--set",
                                   "hydro.bim.nodes_per_wavelength=12", "--set",
                                   "hydro.bim.inner_radius=1.0"], [beach_csv]))
    return other


def hulme_rows(runs, tables, compare, rows):
    """The Hulme runs as table rows and, where Hulme's table has the ka, comparison rows."""
    for (mode, ka), r in runs.items():
        path, tab = tables[mode]
        near = np.nonzero(np.abs(tab["ka"] - ka) < 1e-9)[0]
        hA = float(tab["added_mass"][near[0]]) if len(near) else None
        hB = float(tab["damping"][near[0]]) if len(near) else None
        rows.append(dict(mode=mode, ka=ka, added_mass=r["added_mass"], hulme_added_mass=hA,
                         damping=r["damping"], hulme_damping=hB, unknowns=r["unknowns"],
                         wall_s=r["wall_s"]))
        if hA is None:
            continue
        table = "Table 1" if mode == "heave" else "Table 2"
        fig = "Fig. 4.4" if mode == "heave" else "Fig. 4.5"
        what = "A33" if mode == "heave" else "A11"
        for q, v, ours, lab in ((what, hA, r["added_mass"], "added mass"),
                                (what.replace("A", "B"), hB, r["damping"], "damping")):
            compare.append(reference_row(
                f"{mode} {lab} {q} at ka = {ka:g}", v,
                f"Hulme (1982) {table} ({os.path.relpath(path, os.path.dirname(ASSETS))}); "
                f"the dissertation's {fig} compares with it, no number in its text",
                f"Hulme's {mode} {lab}, normalized by rho 2/3 pi a^3"
                + ("" if lab == "added mass" else " omega"), ours, "-"))


def convergence_rows(conv_jobs, walls, rows):
    """The convergence runs by mode and kind ({mode: {kind: [(value, result)]}}); each a row."""
    conv = {}
    for (mode, kind, v), job in conv_jobs.items():
        r = radiation_result(job, walls)
        conv.setdefault(mode, dict(steps=[], body=[], surface=[]))[kind].append((v, r))
        rows.append(dict(mode=f"{mode}, convergence: {kind} "
                         f"{v if kind != 'body' else '%dx%d' % v}", ka=1.0,
                         added_mass=r["added_mass"], hulme_added_mass=None,
                         damping=r["damping"], hulme_damping=None, unknowns=r["unknowns"],
                         wall_s=r["wall_s"]))
    return conv


def hump_result(hump_csv, wall, compare, rows):
    """Cauchy-Poisson: the free surface alone, a Gaussian hump (`buoyscope hump`, the grid of
    tests/bim/free_surface_test.cpp), against the quadrature of the linear solution here."""
    A0, s0 = HUMP_HEIGHT, HUMP_WIDTH
    hd = np.genfromtxt(hump_csv, delimiter=",", names=True)
    probes = []
    for q in sorted(set(int(v) for v in hd["probe"])):
        sel = hd["probe"] == q
        r, t = float(hd["r"][sel][0]), hd["t"][sel]
        probes.append(dict(r=r, t=t, eta=hd["eta"][sel],
                           ref=cauchy_poisson(r, t, A0, s0, 9.81)))
    err = max(float(np.max(np.abs(p["eta"] - p["ref"]))) for p in probes) / A0
    compare.append(reference_row(
        "Gaussian hump: largest |BIM - Cauchy-Poisson| / initial height", 0.0,
        "Cauchy-Poisson integral (linear theory; no number in the dissertation)",
        "the linear spreading of an initial hump in deep water, by quadrature in this "
        "script", err, "-"))
    rows += [dict(mode=f"hump, probe at r = {p['r']:.3f} m", ka=None,
                  added_mass=None, hulme_added_mass=None, damping=None, hulme_damping=None,
                  unknowns=None, wall_s=wall) for p in probes]
    return dict(probes=probes, error=err)


def beach_result(beach_csv, wall, tables, compare, rows):
    """The beach: the heaving hemisphere's ring wave (`buoyscope beach`, the grid of
    tests/bim/beach_test.cpp) fitted here as C_out H0(1)(kr) + C_in H0(2)(kr)."""
    bd = np.genfromtxt(beach_csv, delimiter=",", names=True)
    k, w, amp = float(bd["k"][0]), float(bd["omega"][0]), float(bd["amplitude"][0])
    z = bd["re"] + 1j * bd["im"]
    j0, y0 = bessel_j0_y0(k * bd["r"])
    H = np.stack([j0 + 1j * y0, j0 - 1j * y0], axis=1)
    C = np.linalg.lstsq(H, z, rcond=None)[0]
    reflection = float(abs(C[1]) / abs(C[0]))
    g, rho = 9.81, 1000.0
    P = 2 * rho * g * abs(C[0]) ** 2 * (g / (2 * w)) / k
    B = float(2 * P / (w * w * amp * amp) / (rho * 2 / 3 * np.pi * w))
    _, tab = tables["heave"]
    hB = float(tab["damping"][np.nonzero(np.abs(tab["ka"] - 1.0) < 1e-9)[0][0]])
    compare.append(reference_row(
        "beach: reflected / outgoing wave amplitude |C_in / C_out|", 0.0,
        "an outgoing-only field (no number in the dissertation; its beach follows Lee, "
        "Sec. 4.5)", "a beach that absorbs the radiated wave reflects nothing", reflection,
        "-"))
    compare.append(reference_row(
        "beach: heave damping from the radiated wave's power, ka = 1", hB,
        "Hulme (1982) Table 1", "the outgoing wave carries the body's radiated power, "
        "B = 2 P / (omega^2 X^2), normalized by rho 2/3 pi a^3 omega", B, "-"))
    rows.append(dict(mode=f"beach, {len(bd)} rings", ka=1.0,
                     added_mass=None, hulme_added_mass=None, damping=B, hulme_damping=hB,
                     unknowns=int(bd["unknowns"][0]), wall_s=wall))
    return dict(r=bd["r"], z=z, H=H, C=C)


def hulme_figure(rep, tables, runs, grid):
    """Figs. 4.4-4.5: the Hulme runs on Hulme's curves."""
    fig, ax = plt.subplots(1, 2, figsize=(12, 4))
    for mode, mk, col in (("heave", "o", "tab:blue"), ("surge", "s", "tab:green")):
        path, tab = tables[mode]
        ax[0].plot(tab["ka"], tab["added_mass"], "-", color=col, lw=0.8,
                   label=f"Hulme (1982) {mode} (the reference of Figs. 4.4-4.5)")
        ax[1].plot(tab["ka"], tab["damping"], "-", color=col, lw=0.8,
                   label=f"Hulme (1982) {mode} (the reference of Figs. 4.4-4.5)")
        pts = [(ka, r) for (m, ka), r in runs.items() if m == mode]
        if pts:
            ax[0].plot([p[0] for p in pts], [p[1]["added_mass"] for p in pts], mk, color=col,
                       label=f"buoyscope {mode} ({grid} grid)")
            ax[1].plot([p[0] for p in pts], [p[1]["damping"] for p in pts], mk, color=col,
                       label=f"buoyscope {mode} ({grid} grid)")
    ax[0].set_ylabel("added mass / (rho 2/3 pi a^3) (-)")
    ax[1].set_ylabel("damping / (rho 2/3 pi a^3 omega) (-)")
    ax[0].set_title("Figs. 4.4-4.5: added mass of the hemisphere")
    ax[1].set_title("Figs. 4.4-4.5: damping of the hemisphere")
    for a in ax:
        a.set_xlim(0, 2.6)
        a.set_xlabel("ka = omega^2 a / g (-)")
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    return dict(src=rep.savefig(fig, "s3_hulme"), caption="Forced heave and surge of "
                "the floating hemisphere in calm water (`buoyscope radiation`, the "
                f"{grid} grid), the Fourier fit after the transient, against Hulme's "
                "(1982) tables; the dissertation finds its heave damping over- and its "
                "surge damping under-predicted at the higher frequencies (Sec. 4.6).")


def convergence_figure(rep, tables, conv):
    """App. C.1: each setting varied about the grid's own, as the difference from Hulme."""
    modes = list(conv)
    fig, ax = plt.subplots(len(modes), 3, figsize=(14, 3.6 * len(modes)), squeeze=False)
    for i, mode in enumerate(modes):
        _, tab = tables[mode]
        at1 = np.nonzero(np.abs(tab["ka"] - 1.0) < 1e-9)[0][0]
        for j, (kind, xlabel) in enumerate((("steps", "time steps per period"),
                                            ("body", "body panels (radial x vertical)"),
                                            ("surface", "free-surface nodes per wavelength"))):
            pts = conv[mode][kind]
            x = [v[0] * v[1] if kind == "body" else v for v, _ in pts]
            a = ax[i, j]
            hA, hB = float(tab["added_mass"][at1]), float(tab["damping"][at1])
            a.plot(x, [100 * (r["added_mass"] / hA - 1) for _, r in pts], "o-",
                   label="added mass, buoyscope")
            a.plot(x, [100 * (r["damping"] / hB - 1) for _, r in pts], "s-",
                   label="damping, buoyscope")
            a.axhline(0, color="tab:red", ls="--", lw=0.8,
                      label=f"Hulme (1982): A {hA:g}, B {hB:g}")
            if kind == "body":
                a.set_xticks(x)
                a.set_xticklabels([f"{v[0]}x{v[1]}" for v, _ in pts])
            a.set_xlabel(xlabel)
            a.set_ylabel("difference from Hulme (%)")
            a.set_title(f"App. C.1: {mode}, ka = 1, {kind}")
            a.grid(alpha=0.3)
            a.legend(fontsize=6)
    return dict(src=rep.savefig(fig, "s3_convergence"), caption="Convergence at "
                "ka = 1 (like the dissertation's App. C.1, Figs. C.1-C.4): each "
                "setting varied about the grid's own with the others held, as the "
                "difference from Hulme's value.")


def free_surface_figure(rep, hump, beach):
    """The hump against Cauchy-Poisson and the beach's ring wave against its outgoing part."""
    panels = [p for p in ("hump", "beach") if (hump if p == "hump" else beach)]
    fig, axs = plt.subplots(1, len(panels), figsize=(6 * len(panels), 4), squeeze=False)
    ax = dict(zip(panels, axs[0]))
    if hump:
        for p in hump["probes"]:
            ax["hump"].plot(p["t"], p["eta"] * 1000, lw=1.5, label=f"BIM, r = {p['r']:.2f} m")
            ax["hump"].plot(p["t"], p["ref"] * 1000, "k--", lw=0.8, zorder=3)
        ax["hump"].plot([], [], "k--", lw=0.8, label="Cauchy-Poisson (linear theory)")
        ax["hump"].set_xlabel("time (s)")
        ax["hump"].set_ylabel("free-surface elevation (mm)")
        ax["hump"].set_title(f"Gaussian hump: largest error {100 * hump['error']:.2f} % of A")
    if beach:
        order = np.argsort(beach["r"])
        r, z = beach["r"][order], beach["z"][order]
        ax["beach"].plot(r, z.real * 1000, "o", label="BIM ring mean, Re")
        ax["beach"].plot(r, z.imag * 1000, "s", label="BIM ring mean, Im")
        out_only = (beach["H"][order, 0] * beach["C"][0]) * 1000
        ax["beach"].plot(r, out_only.real, "k-", lw=0.8,
                         label="outgoing part C_out H0(1)(kr), Re")
        ax["beach"].plot(r, out_only.imag, "k--", lw=0.8, label="outgoing part, Im")
        ax["beach"].set_xlabel("distance from the axis r (m; a = 1 m)")
        ax["beach"].set_ylabel("complex wave amplitude (mm)")
        ax["beach"].set_title("numerical beach: heave at ka = 1, the inner region")
    for a in ax.values():
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    return dict(src=rep.savefig(fig, "s3_free_surface"), caption="Left: a 1 cm "
                "Gaussian hump (s = 0.4 m) spreading on the free-surface grid alone "
                "(`buoyscope hump`), solid, against the linear Cauchy-Poisson "
                "solution, dashed. Right: the ring-mean wave of the heaving "
                "hemisphere over its last period (`buoyscope beach`) and the "
                "outgoing Hankel wave fitted to it; a reflection from the beach "
                "would show as the difference.")


def heave_release_frame(rep, grid):
    """The frame: the Case III hull released from a 3 cm heave offset in calm water, coupled to
    the weak-scatterer model on the coarse grid, when the radiated ring wave has left it.
    Returns (path, t, the grid)."""
    sc = bs.Scenario(os.path.join(SCENARIOS, "case3-no-pendulum.toml"))
    sc["waves.amplitude"] = 0.0
    sc["hydro.model"] = "weak-scatterer"
    frame_grid = "coarse" if grid == "default" else grid
    for s in S3_GRIDS[frame_grid]:
        sc.override(s)
    sc["initial.position"] = [0.0, 0.0, -0.03]
    t_frame = 0.6
    return render_once(rep, "s3_heave_release", sc, t_frame, "side"), t_frame, frame_grid


def section3(rep):
    c = rep.cfg
    grid = c["s3_grid"]
    tables = {m: hulme_table(m) for m in ("heave", "surge")}
    # Every run of the section first, -j at a time: the Hulme points, the convergence sets
    # about the grid's own (App. C.1; ka = 1), the hump and the beach.
    hulme_jobs = {(mode, float(ka)): radiation_job(rep, mode, ka, grid)
                  for mode, kas in (("heave", c["s3_heave_ka"]), ("surge", c["s3_surge_ka"]))
                  for ka in kas}
    conv_jobs = convergence_jobs(rep, grid)
    hump_csv = os.path.join(rep.out, "sweeps", "s3-hump.csv")
    beach_csv = os.path.join(rep.out, "sweeps", "s3-beach.csv")
    other = free_surface_jobs(rep, hump_csv, beach_csv)
    walls = run_jobs(rep, list(hulme_jobs.values()) + list(conv_jobs.values()) + other)
    runs = {key: radiation_result(job, walls) for key, job in hulme_jobs.items()}
    compare, rows = [], []
    hulme_rows(runs, tables, compare, rows)
    conv = convergence_rows(conv_jobs, walls, rows)
    hump = hump_result(hump_csv, walls["s3-hump"], compare, rows) if c["s3_hump"] else None
    beach = (beach_result(beach_csv, walls["s3-beach"], tables, compare, rows)
             if c["s3_beach"] else None)

    figures = [hulme_figure(rep, tables, runs, grid)]
    if conv:
        figures.append(convergence_figure(rep, tables, conv))
    if hump or beach:
        figures.append(free_surface_figure(rep, hump, beach))
    rel, t_frame, frame_grid = heave_release_frame(rep, grid)
    return dict(model=f"weak-scatterer BIM, forced motion of the unit hemisphere ({grid} grid; "
                      "`buoyscope radiation`)",
                compare=compare,
                columns=[("mode", "run", ""), ("ka", "ka", "-"),
                         ("added_mass", "added mass", "-"),
                         ("hulme_added_mass", "Hulme", "-"), ("damping", "damping", "-"),
                         ("hulme_damping", "Hulme", "-"), ("unknowns", "unknowns", ""),
                         ("wall_s", "wall", "s")],
                rows=rows, figures=figures,
                frames=[dict(src=rel, t=t_frame, caption="The Case III hull released from 3 cm "
                             "below its equilibrium in calm water (weak-scatterer model, "
                             f"{frame_grid} grid) at t = {t_frame:g} s, with the free-surface "
                             "source mesh (the points above the surface are its desingularized "
                             "sources).")])
