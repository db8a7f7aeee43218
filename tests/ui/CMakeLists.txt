# Explorer tests: panel declarations and session apply rules (GL-free, always built); Save
# recording (ui/save_run, in the window's library) when the window is built.
file(GLOB ui_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER ui_tests EXCLUDE REGEX "/save_run_test\\.cpp$")
buoyscope_test_target(test_ui unit SOURCES ${ui_tests} LIBS buoyscope_session)
if(TARGET buoyscope_ui)
  buoyscope_test_target(test_ui_save_run unit SOURCES save_run_test.cpp LIBS buoyscope_ui)
endif()

# The real window under Xvfb (xdotool drags a slider; the screen is compared with the headless
# frame of the same state) and the no-display message. Need the window, the Python module and
# Debian's xvfb + xdotool.
if(TARGET buoyscope_ui AND TARGET buoyscope_python)
  add_test(NAME ui.no_display
    COMMAND ${BUOYSCOPE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_no_display.py
            $<TARGET_FILE:buoyscope> ${BUOYSCOPE_SOURCE_DIR})
  set_tests_properties(ui.no_display PROPERTIES LABELS "unit")
  find_program(BUOYSCOPE_XVFB Xvfb)
  find_program(BUOYSCOPE_XDOTOOL xdotool)
  if(BUOYSCOPE_XVFB AND BUOYSCOPE_XDOTOOL)
    add_test(NAME ui.explorer_xvfb
      COMMAND ${BUOYSCOPE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_explorer_xvfb.py
              $<TARGET_FILE:buoyscope> ${BUOYSCOPE_SOURCE_DIR}
              ${CMAKE_BINARY_DIR}/test-output/explorer_xvfb)
    set_tests_properties(ui.explorer_xvfb PROPERTIES LABELS "unit" TIMEOUT 180
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
  else()
    message(STATUS "Xvfb/xdotool missing: the real-window explorer test is off")
  endif()
endif()
if(TARGET buoyscope_ui AND TARGET buoyscope_python AND BUOYSCOPE_XVFB AND BUOYSCOPE_XDOTOOL)
  # A small window: adaptive layout, MP4 in simulated time, sys.exit from a callback closes it.
  add_test(NAME ui.explorer_small
    COMMAND ${BUOYSCOPE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_explorer_small.py
            $<TARGET_FILE:buoyscope> ${BUOYSCOPE_SOURCE_DIR}
            ${CMAKE_BINARY_DIR}/test-output/explorer_small)
  set_tests_properties(ui.explorer_small PROPERTIES LABELS "unit" TIMEOUT 180
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
endif()
if(TARGET buoyscope_ui AND TARGET buoyscope_python AND BUOYSCOPE_XVFB AND BUOYSCOPE_XDOTOOL)
  # Recorded runs: bad input, timeline (start time, scrub by click, step, play), pixels equal to
  # `render RUN_DIR`, two runs side by side.
  add_test(NAME ui.explorer_runs
    COMMAND ${BUOYSCOPE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_explorer_runs.py
            $<TARGET_FILE:buoyscope> ${BUOYSCOPE_SOURCE_DIR}
            ${CMAKE_BINARY_DIR}/test-output/explorer_runs)
  set_tests_properties(ui.explorer_runs PROPERTIES LABELS "unit" TIMEOUT 180
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
endif()
