# Unit tests of engine/hydro (panels, clipping, source panels, added mass, loads, meshes).
buoyscope_add_test_dir(test_hydro hydro buoyscope::physics)
