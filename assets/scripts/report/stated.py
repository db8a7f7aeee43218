"""The dissertation's stated numbers (J. G. Bretl, 2009): one table, each number with where the
dissertation says so (section, figure or table) and what it says. The report
(report_dissertation.py: its comparison rows, its figures' reference lines, report.json's
"stated") and drift_figure.py take their numbers from here; nothing else in them is typed in:
every other number comes from the runs.

Plain Python (no buoyscope, numpy or matplotlib), so that /usr/bin/python3 scripts can import it.
"""

STATED = {
    "ch2_zero_lag": dict(value=0.0, unit="-", ref="Sec. 2.2, eq. 2.5",
                         text="with pitch in phase with the wave slope the body-x components of "
                              "gravity and surge cancel, so the pendulum needs a pitch phase lag "
                              "to be excited"),
    "ch2_rotation": dict(value=1.0, unit="-", ref="Sec. 2.2, Fig. 2.2",
                         text="the pendulum motion at the peak power is continuous rotation with "
                              "a mean angular frequency equal to the forcing frequency"),
    "sec35_difference": dict(value=0.02, unit="rad", ref="Sec. 3.5, Fig. 3.3",
                             text="the largest difference between the 7-DOF model and Adams View "
                                  "(in the pendulum angle) is 0.02 rad"),
    "tracer_ratio": dict(value=1.0, unit="-", ref="Sec. 5.3, Fig. 5.4",
                         text="measured marker drift agrees well with the second-order Stokes "
                              "drift w k a^2 (eq. 5.1)"),
    "lockin_fe": dict(value=0.76, unit="Hz", ref="Sec. 5.7, Fig. 5.7; Sec. 6, Fig. 5.23",
                      text="the peak drift occurs at an encounter frequency of about 0.76 Hz, "
                           "just below the pitch resonance"),
    "fast_pitch": dict(value=0.6, unit="rad", ref="Sec. 5.7",
                       text="the runs with fast drift have pitch amplitudes of about 0.6 rad"),
    "fast_ratio": dict(value=10.0, unit="-", ref="Sec. 5.7; Fig. 5.22",
                       text="near the pitch resonance the drift is an order of magnitude above "
                            "the Stokes drift"),
    "ratio_065": dict(value=2.0, unit="-", ref="Sec. 5.7, Fig. 5.8",
                      text="at 0.65 Hz the drift is double the Stokes drift"),
    "power_r2": dict(value=0.54, unit="-", ref="Fig. 5.19",
                     text="the experiment's power against the pitch/roll response: a linear "
                          "regression with R^2 = 0.54"),
    "capture_width": dict(value=0.30, unit="-", ref="Ch. 6",
                          text="the power conversion reaches about 30 % of the power of the waves "
                               "passing through a width equal to the buoy diameter, at the higher "
                               "frequencies only"),
    "one_way_090": dict(value=0.5, unit="-", ref="Sec. 5.9, Figs. 5.15-5.18",
                        text="of four 1.0 kg runs at 0.9 Hz two ultimately rotate in a single "
                             "direction (opposite for the two) and two revolve and then reverse "
                             "direction several times"),
    "case2_parallel": dict(value=1.0, unit="-", ref="Sec. 5.9, App. C (Table B.2)",
                           text="the hull motions with the 0.25 kg pendulum closely parallel "
                                "those without a pendulum (Case III)"),
    "pitch_exp": dict(value=0.79, unit="Hz", ref="Sec. 5.4 (0.79 +- 0.01 Hz)",
                      text="measured pitch/roll natural frequency, Case III"),
    "heave_exp": dict(value=0.99, unit="Hz", ref="Sec. 5.4 (0.99 +- 0.02 Hz)",
                      text="measured heave natural frequency, Case III"),
    "pitch_model": dict(value=0.81, unit="Hz", ref="Sec. 5.9",
                        text="pitch natural frequency of the dissertation's numerical model"),
    "heave_model": dict(value=0.95, unit="Hz", ref="Sec. 5.9",
                        text="heave natural frequency of the dissertation's numerical model"),
    # Section 5's statements (Sec. 5.7, the text around Table 5.2 and Figs. 5.7-5.14; the
    # table's own numbers were an image and are lost, FACTS.md): only what the text says in
    # numbers.
    "fe_080": dict(value=0.76, unit="Hz", ref="Sec. 5.7, Fig. 5.10 (Run 43)",
                   text="in 0.80 Hz waves the drift shifted the encounter frequency to 0.76 Hz"),
    "fe_085": dict(value=0.76, unit="Hz", ref="Sec. 5.7, Fig. 5.11 (Run 41)",
                   text="in 0.85 Hz waves the drift shifts the encounter frequency to resonance "
                        "and past it, to a steady 0.76 Hz"),
    "fe_065": dict(value=0.65, unit="Hz", ref="Sec. 5.7, Fig. 5.8",
                   text="at 0.65 Hz the drift (double the Stokes drift) does not significantly "
                        "change the encounter frequency"),
}


def value(key):
    """The stated number of STATED[key]."""
    return STATED[key]["value"]
