"""The dissertation report (report_dissertation.py beside this folder runs report.cli.main()).

    stated.py        the dissertation's stated numbers, each with its section or figure (plain
                     Python: drift_figure.py imports it too)
    tiers.py         the sections (id, title, where in the dissertation), what each tier runs and
                     the tier banners
    runs.py          Report (the folder, the tier; sweeps, frames, videos, plots), cached commands
                     (run_cached, run_jobs, render_once), comparison rows (row, reference_row)
    lagrange.py      the independent Lagrange formulation of the 7-DOF check (section 2)
    references.py    the quadratures of section 3 (J0/Y0, Cauchy-Poisson) and Hulme's tables
    s1_power_map.py, s2_seven_dof.py, s3_radiation.py, s4_tracers.py, s5_s6_case3.py,
    s7_power.py, s8_decay.py
                     one builder per section (s5 and s6 share the Case III sweep): each returns
                     the section's dict of report.json (model, compare, rows, figures, frames, ...)
    html_page.py     index.html from report.json
    cli.py           the options, the order of work, report.json

This file imports nothing, so that `import report.stated` works without buoyscope or matplotlib.
"""
