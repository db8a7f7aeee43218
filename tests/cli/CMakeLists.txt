# CLI tests: run the real buoyscope binary on scenario files (bad input, outputs, reproducibility).
buoyscope_add_test_dir(test_cli cli buoyscope::physics)
target_compile_definitions(test_cli PRIVATE BUOYSCOPE_EXE="$<TARGET_FILE:buoyscope>")
add_dependencies(test_cli buoyscope)
