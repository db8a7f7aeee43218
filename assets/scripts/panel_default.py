"""The explorer's default panel, written out as a script: copy it and edit to make your own.
   buoyscope explore assets/scenarios/default.toml --script assets/scripts/panel_default.py
Each control is bound to a parameter of the scenario table; min/max/step/value are in the
control's display unit (a unit other than the parameter's must be a known conversion, e.g.
rad -> deg, m -> cm). What a change does is fixed per parameter (buoyscope.apply_mode): the
clutch torque applies at once (live), the others restart the run at t = 0 (reset).
Generated from the C++ default panel (engine/session/panel.cpp); tests/session keeps them equal."""
panel = bs.panel
panel.section("Waves")
panel.slider("waves.frequency_hz", label="wave frequency", unit="Hz",
             min=0.3, max=2.0, step=0.01)
panel.slider("waves.amplitude", label="wave amplitude", unit="cm",
             min=0.0, max=10.0, step=0.1)
panel.section("Power take-off")
panel.slider("pto.torque", label="clutch torque", unit="N m",
             min=0.0, max=1.0, step=0.005)
panel.section("Pendulum")
panel.slider("pendulum.initial_angle", label="initial angle", unit="deg",
             min=-180.0, max=180.0, step=1.0)
panel.slider("pendulum.mass", label="pendulum mass", unit="kg",
             min=0.0, max=5.0, step=0.05)
panel.section("Hydrodynamics")
panel.combo("hydro.model", label="hydro model")
