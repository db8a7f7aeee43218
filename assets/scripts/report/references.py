"""The independent references of section 3, by quadrature in numpy: Simpson's rule, J0 and Y0,
the Cauchy-Poisson spreading of a Gaussian hump; and Hulme's (1982) hemisphere tables from the
repository's copy."""
import os
import sys

import numpy as np

from report.runs import ASSETS


def simpson(a, b, n):
    """The nodes and weights of Simpson's rule on [a, b] with n (even) panels."""
    x = np.linspace(a, b, n + 1)
    w = np.full(n + 1, 2.0)
    w[1::2] = 4.0
    w[[0, -1]] = 1.0
    return x, w * (b - a) / (3 * n)


def bessel_j0_y0(x):
    """J0 and Y0 of an array x > 0 from their integral forms (numpy only):
    J0 = 1/pi int_0^pi cos(x sin t) dt, Y0 = 1/pi int_0^pi sin(x sin t) dt
    - 2/pi int_0^inf exp(-x sinh t) dt (Simpson's rule)."""
    x = np.asarray(x, float)[..., None]
    th, w = simpson(0, np.pi, 400)
    j0 = (np.cos(x * np.sin(th)) @ w) / np.pi
    s, ws = simpson(0, 12, 4800)
    y0 = (np.sin(x * np.sin(th)) @ w) / np.pi - 2 / np.pi * (np.exp(-x * np.sinh(s)) @ ws)
    return j0, y0


def cauchy_poisson(r, t, A, s, g):
    """The linear deep-water spreading of eta(r, 0) = A exp(-r^2 / s^2), phi = 0:
    eta = A s^2 / 2 int_0^inf k exp(-k^2 s^2 / 4) J0(k r) cos(sqrt(g k) t) dk (Simpson's rule
    to k = 14 / s), for one r and an array t."""
    k, w = simpson(0, 14 / s, 3000)
    j0 = bessel_j0_y0(k * r)[0] if r > 0 else np.ones_like(k)
    f = k * np.exp(-k * k * s * s / 4) * j0
    return A * s * s / 2 * (np.cos(np.sqrt(g * k)[None, :] * np.asarray(t)[:, None]) @ (f * w))


def hulme_table(mode):
    """Hulme (1982) from the repository's copy: tests/data in the source tree, data/ beside the
    scripts in an installed share folder."""
    name = f"hulme-1982-hemisphere-{mode}.csv"
    for d in (os.path.join(ASSETS, "data"), os.path.join(os.path.dirname(ASSETS), "tests",
                                                         "data")):
        path = os.path.join(d, name)
        if os.path.exists(path):
            lines = [ln for ln in open(path) if not ln.startswith("#")]
            return path, np.genfromtxt(lines, delimiter=",", names=True)
    sys.exit(f"report_dissertation: {name} not found in {ASSETS}/data or the source tree's "
             "tests/data")
