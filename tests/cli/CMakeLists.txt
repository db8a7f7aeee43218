# Command-line tests, all in one place: they run the real buoyscope binary (bad input and its exit
# codes, outputs, reproducibility; the hydrostatics/decay, radiation/diffraction and render
# commands; a program built with a hydro model of the tests' own, toy_model/).
file(GLOB cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(cli_libs buoyscope::models)
if(TARGET buoyscope_capture)
  list(APPEND cli_libs buoyscope::capture)
else()
  list(FILTER cli_srcs EXCLUDE REGEX "render_commands_test\\.cpp$")
endif()
buoyscope_test_target(test_cli unit SOURCES ${cli_srcs} LIBS ${cli_libs})
target_compile_definitions(test_cli PRIVATE BUOYSCOPE_EXE="$<TARGET_FILE:buoyscope>")
add_dependencies(test_cli buoyscope)
