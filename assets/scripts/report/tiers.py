"""The report's sections (id, title, where in the dissertation) and its tiers: what each tier
runs (the grid of every sweep, the simulated time, the hydro model) and what its numbers can be
trusted for (the banner under the page's title)."""
import numpy as np

# The dissertation's results, in the order. A section this script does not compute is
# listed as "not yet" in the report's table of contents and has no other trace in the report.
SECTIONS = [
    ("s1", "Prescribed-motion power map and bifurcation diagram", "Sec. 2, Figs. 2.2-2.3"),
    ("s2", "The 7-DOF check under F5 = cos(5.2 t)", "Sec. 3.5"),
    ("s3", "Hulme coefficients, convergence, Cauchy-Poisson, the beach", "Sec. 4, App. C.1"),
    ("s4", "Tracer drift vs Stokes drift", "Sec. 5.3, Fig. 5.4"),
    ("s5", "Case III free motions 0.65-1.0 Hz", "Table 5.2, Figs. 5.7-5.14"),
    ("s6", "Case III drift and encounter frequency vs wave frequency", "Figs. 5.20-5.23"),
    ("s7", "Case I power vs wave frequency and initial pendulum angle", "Figs. 5.15-5.19, 5.24"),
    ("s8", "Natural frequencies of the Case III hull", "Secs. 5.4, 5.9"),
]

# What each tier runs: the grid of every sweep, the simulated time and the hydro model; s5_freqs
# are the frequencies of section 5 (cases of the s6 sweep, which runs them once for both
# sections), video_seconds and video_fps the length and rate of every section's video.
TIERS = {
    "smoke": dict(model="cummins", s4_freqs=[0.8], s4_duration=12.0,
                  s1_lags="0,90", s1_freqs="0.8,1.0", s1_bif_freqs="0.8,1.0", s1_bif_angles="1.5",
                  s1_bif_periods=20, s1_bif_transient=10, s2_duration=4.0, s2_step=0.005,
                  s3_heave_ka=[1.0], s3_surge_ka=[], s3_grid="tiny", s3_periods=4,
                  s3_convergence_modes=[], s3_hump=True, s3_beach=False,
                  s6_freqs=[0.8], s6_duration=12.0, decay_duration=8.0,
                  s6_group_freqs=[0.8], s6_amp_freqs=[0.8], s6_amps=[0.01, 0.032],
                  s6_amp_duration=12.0,
                  s7_freqs=[0.9], s7_angles=[1.5, 1.0], s7_duration=12.0,
                  s7_question=[("cummins", 12.0), ("cummins", 24.0)],
                  s5_freqs=[0.8], video_seconds=1.0, video_fps=10),
    "quick": dict(model="cummins", s4_freqs=list(np.linspace(0.65, 1.0, 8)),
                  s1_lags="0:180:30", s1_freqs="0.5:1.5:0.1", s1_bif_freqs="0.5:1.5:0.05",
                  s1_bif_angles="0.5,2.5", s1_bif_periods=60, s1_bif_transient=30,
                  s2_duration=20.0, s2_step=0.005, s3_heave_ka=[0.5, 1.0, 2.0],
                  s3_surge_ka=[0.5, 1.0], s3_grid="coarse", s3_periods=6,
                  s3_convergence_modes=["heave"], s3_hump=True, s3_beach=True,
                  s4_duration=40.0, s6_freqs=list(np.linspace(0.65, 1.0, 8)), s6_duration=60.0,
                  s6_group_freqs=[0.8, 0.85, 0.9], s6_amp_freqs=[0.76, 0.8, 0.85],
                  s6_amps=[0.005, 0.01, 0.02, 0.032, 0.045], s6_amp_duration=40.0,
                  decay_duration=15.0, s7_freqs=list(np.linspace(0.7, 1.1, 9)),
                  s7_angles=list(np.linspace(1.0, 2.0, 11)), s7_duration=60.0,
                  s7_question=[("cummins", 60.0), ("cummins", 300.0)],
                  s5_freqs=list(np.linspace(0.65, 1.0, 8)), video_seconds=8.0, video_fps=25),
    # Weak-scatterer s6: 110 steps per period keeps the 0.65 Hz step (T / 110 = 0.0140 s) under
    # the free-surface grid's stability limit at the default discretization (0.0144 s; the
    # model refuses T / 100 = 0.0154 s), the same steps per period at every frequency.
    "full": dict(model="weak-scatterer", s4_freqs=list(np.linspace(0.65, 1.0, 8)),
                 s1_lags=None, s1_freqs=None, s1_bif_freqs=None, s1_bif_angles=None,
                 s1_bif_periods=None, s1_bif_transient=None, s2_duration=20.0, s2_step=0.001,
                 s3_heave_ka=[0.2, 0.5, 1.0, 1.4, 2.0], s3_surge_ka=[0.5, 1.0, 1.4],
                 s3_grid="default", s3_periods=8,
                 s3_convergence_modes=["heave", "surge"], s3_hump=True, s3_beach=True,
                 s4_duration=60.0, s6_freqs=list(np.linspace(0.65, 1.0, 8)),
                 s6_duration=60.0, s6_set={"solver.steps_per_period": 110}, decay_duration=15.0,
                 s6_group_freqs=[0.8, 0.85, 0.9], s6_amp_freqs=[0.76, 0.8, 0.85],
                 s6_amps=[0.005, 0.01, 0.02, 0.032, 0.045], s6_amp_duration=40.0,
                 s7_freqs=list(np.linspace(0.7, 1.1, 9)), s7_angles=list(np.linspace(1.0, 2.0, 11)),
                 s7_duration=60.0,
                 s7_question=[("weak-scatterer", 60.0), ("cummins", 60.0), ("cummins", 300.0)],
                 s5_freqs=list(np.linspace(0.65, 1.0, 8)), video_seconds=8.0, video_fps=25),
}


# What each tier's numbers can be trusted for (the banner under the title).
TIER_NOTES = {
    "smoke": "A smoke-tier report: one short case per section, to check that every part of the "
             "pipeline runs. Its runs are far too short and too coarse for their numbers to mean "
             "anything (drift speeds, powers and capture widths are start-up transients); do not "
             "compare them with the dissertation. Build the quick or full tier for that.",
    "quick": "A quick-tier report: minutes on two cores, the fast models and coarse grids. Its "
             "numbers show the trends; the full tier is the one to compare with the "
             "dissertation's figures.",
}
