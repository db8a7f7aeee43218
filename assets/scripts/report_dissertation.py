"""The dissertation, regenerated: reruns the dissertation's studies with this code and writes a
self-contained HTML report (README "Report").

    buoyscope report dissertation --out DIR [--tier smoke|quick|full] [-j N]
                     [--sections s1,s2,...] [--part K/M]
    (or: buoyscope script assets/scripts/report_dissertation.py with the same options)

Writes DIR/index.html (plain HTML, relative links, no network), DIR/report.json (every number
of the HTML), DIR/plots/*.png (matplotlib), DIR/frames/*.png (rendered frames), DIR/videos/*.mp4
(H.264, sections 5-7) and DIR/sweeps/ (the sweep files of the tier and their case folders).
The studies run through the sweep engine (`buoyscope sweep`, -j N workers): a rerun skips the
cases that are done and reruns only the changed ones; frames and videos are reused while their
case and times are unchanged. Sections 1-3 run `ch2-map`, `radiation`, `hump` and `beach`
(-j N at a time, each stamped with its arguments in DIR/sweeps/ and reused) and the 7-DOF
check's independent formulation in report/lagrange.py. Tiers: smoke (seconds; one short case per
section, for the test), quick (minutes on 2 cores; the froude-krylov model, section 3's BIM on
a coarse grid), full (hours; the sweep grids of assets/sweeps/, the weak-scatterer model for
the free-motion studies, the default discretization for section 3). The sections the report does not have yet
are listed as "not yet" in its table of contents. --sections builds only the sections named (a
long tier by parts: each part's runs are kept and reused by the next); the others are listed as
"not in this run".

The code is the package report/ beside this file (report/__init__.py lists its modules); the
dissertation's stated numbers are report/stated.py.
"""
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the shipped scripts folder (source or install)

from report.cli import main  # noqa: E402

main(__doc__.split("\n")[0])
