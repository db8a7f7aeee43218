# Renderer tests: synthetic snapshots drawn headless (OSMesa; EGL in one) and checked against an independent
# pinhole-camera projection and simple colour facts; CLI tests of `buoyscope render` (ffprobe,
# determinism, recorded runs, SIGINT); the golden images of tests/golden/.
buoyscope_add_test_dir(test_render render buoyscope::render buoyscope::capture)
target_compile_definitions(test_render PRIVATE BUOYSCOPE_EXE="$<TARGET_FILE:buoyscope>")
add_dependencies(test_render buoyscope)
find_package(assimp REQUIRED)  # golden_mesh_test reads its hull from an OBJ file
target_link_libraries(test_render PRIVATE assimp::assimp)

# One ctest per golden case (names from tests/golden/golden.toml).
file(STRINGS ${BUOYSCOPE_SOURCE_DIR}/tests/golden/golden.toml golden_lines REGEX "^name = ")
foreach(line ${golden_lines})
  string(REGEX REPLACE "^name = \"([^\"]+)\".*" "\\1" gname "${line}")
  add_test(NAME golden.${gname}
           COMMAND buoyscope golden check ${BUOYSCOPE_SOURCE_DIR}/tests/golden/golden.toml
                   --only ${gname} --out ${BUOYSCOPE_SOURCE_DIR}/captures/test-output)
  set_tests_properties(golden.${gname} PROPERTIES LABELS "unit;golden")
endforeach()
# The same baselines drawn through EGL (render.backend = "egl": a GPU's device platform where
# there is one, Mesa's surfaceless EGL here), all cases in one run.
add_test(NAME golden.egl
         COMMAND buoyscope golden check ${BUOYSCOPE_SOURCE_DIR}/tests/golden/golden.toml
                 --set render.backend=egl --out ${BUOYSCOPE_SOURCE_DIR}/captures/test-output/egl)
set_tests_properties(golden.egl PROPERTIES LABELS "unit;golden")
