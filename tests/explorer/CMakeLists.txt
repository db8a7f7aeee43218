# Explorer tests: Save recording (explorer/save_run, in the window's library) when the window is
# built; the real window under Xvfb and the no-display message (the GL-free session's tests are
# tests/session).
if(TARGET buoyscope_explorer)
  buoyscope_test_target(test_explorer unit SOURCES save_run_test.cpp LIBS buoyscope_explorer)
endif()

# The real window under Xvfb (xdotool drags a slider; the screen is compared with the headless
# frame of the same state) and the no-display message. Need the window, the Python module and
# Debian's xvfb + xdotool.
if(TARGET buoyscope_explorer AND TARGET buoyscope_python)
  add_test(NAME explorer.no_display
    COMMAND ${BUOYSCOPE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_no_display.py
            $<TARGET_FILE:buoyscope> ${BUOYSCOPE_SOURCE_DIR})
  set_tests_properties(explorer.no_display PROPERTIES LABELS "unit")
  find_program(BUOYSCOPE_XVFB Xvfb)
  find_program(BUOYSCOPE_XDOTOOL xdotool)
  if(BUOYSCOPE_XVFB AND BUOYSCOPE_XDOTOOL)
    add_test(NAME explorer.xvfb
      COMMAND ${BUOYSCOPE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_explorer_xvfb.py
              $<TARGET_FILE:buoyscope> ${BUOYSCOPE_SOURCE_DIR}
              ${CMAKE_BINARY_DIR}/test-output/explorer_xvfb)
    set_tests_properties(explorer.xvfb PROPERTIES LABELS "unit" TIMEOUT 180
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
  else()
    message(STATUS "Xvfb/xdotool missing: the real-window explorer test is off")
  endif()
endif()
if(TARGET buoyscope_explorer AND TARGET buoyscope_python AND BUOYSCOPE_XVFB AND BUOYSCOPE_XDOTOOL)
  # A small window: adaptive layout, MP4 in simulated time, sys.exit from a callback closes it.
  add_test(NAME explorer.small
    COMMAND ${BUOYSCOPE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_explorer_small.py
            $<TARGET_FILE:buoyscope> ${BUOYSCOPE_SOURCE_DIR}
            ${CMAKE_BINARY_DIR}/test-output/explorer_small)
  set_tests_properties(explorer.small PROPERTIES LABELS "unit" TIMEOUT 180
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
endif()
if(TARGET buoyscope_explorer AND TARGET buoyscope_python AND BUOYSCOPE_XVFB AND BUOYSCOPE_XDOTOOL)
  # Recorded runs: bad input, timeline (start time, scrub by click, step, play), pixels equal to
  # `render RUN_DIR`, two runs side by side.
  add_test(NAME explorer.runs
    COMMAND ${BUOYSCOPE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_explorer_runs.py
            $<TARGET_FILE:buoyscope> ${BUOYSCOPE_SOURCE_DIR}
            ${CMAKE_BINARY_DIR}/test-output/explorer_runs)
  set_tests_properties(explorer.runs PROPERTIES LABELS "unit" TIMEOUT 180
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
endif()
