# Unit tests of engine/physics (waves, dynamics, clutch and PTO, simulation, Ch. 2 study), with the
# shipped scenarios; it links every hydro model, so the state-honesty test covers each one.
buoyscope_add_test_dir(test_physics physics buoyscope::models)
