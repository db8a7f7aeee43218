"""Plot the BIM convergence sweeps of scripts/bim-convergence (App. C.1 style).

usage: bim_convergence.py DIR MODE HULME.csv OUT.png
DIR holds time.csv, body.csv and surface.csv (first column: the varied setting); MODE is heave
or surge, drawn against the Hulme (1982) values at ka = 1 of HULME.csv (the tables in
tests/data).
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    key = list(rows[0].keys())[0]
    return key, [float(r[key]) for r in rows], rows


def hulme(path, ka):
    with open(path) as f:
        for line in f:
            if line[0] in "#k":
                continue
            k, a, b = (float(v) for v in line.split(","))
            if abs(k - ka) < 1e-9:
                return a, b
    raise SystemExit(f"{path}: no row for ka = {ka}")


def main():
    if len(sys.argv) != 5:
        raise SystemExit(__doc__)
    folder, mode, ref, out = sys.argv[1:]
    a_ref, b_ref = hulme(ref, 1.0)
    dof = "33" if mode == "heave" else "11"
    titles = {"time": "time step", "body": "body panels", "surface": "free surface"}
    labels = {
        "steps_per_period": "steps per period",
        "radial_sections": "radial sections (vertical = 9/16)",
        "nodes_per_wavelength": "nodes per wavelength",
    }
    fig, axes = plt.subplots(2, 3, figsize=(11, 6), sharey="row")
    for col, name in enumerate(["time", "body", "surface"]):
        key, x, rows = read(f"{folder}/{name}.csv")
        for row, (field, r, what) in enumerate(
            [
                ("added_mass", a_ref, f"A{dof} / (rho 2/3 pi a^3)"),
                ("damping", b_ref, f"B{dof} / (rho 2/3 pi a^3 w)"),
            ]
        ):
            ax = axes[row][col]
            ax.plot(x, [float(v[field]) for v in rows], "o-", label="weak-scatterer BIM")
            if r is not None:
                ax.axhline(r, color="k", ls="--", lw=1, label="Hulme (1982)")
            ax.set_xlabel(labels.get(key, key))
            if col == 0:
                ax.set_ylabel(what)
            if row == 0:
                ax.set_title(titles[name])
            ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize=8)
    fig.suptitle(f"Weak-scatterer BIM, floating hemisphere in {mode}, ka = 1: convergence")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
