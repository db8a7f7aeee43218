# Scripting tests (need the Python module): module check with plain /usr/bin/python3, the
# panel-API-equals---set check and the error handling of `buoyscope script`.
if(NOT TARGET buoyscope_python)
  return()
endif()
set(script_tests ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME script.module
  COMMAND ${BUOYSCOPE_PYTHON} ${script_tests}/check_module.py ${BUOYSCOPE_SOURCE_DIR})
set_tests_properties(script.module PROPERTIES LABELS "unit"
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
add_test(NAME script.panel_equals_set
  COMMAND $<TARGET_FILE:buoyscope> script ${script_tests}/check_panel_equals_set.py
          $<TARGET_FILE:buoyscope> ${BUOYSCOPE_SOURCE_DIR}
          ${CMAKE_BINARY_DIR}/test-output/panel_equals_set)
add_test(NAME script.cli_errors
  COMMAND ${BUOYSCOPE_PYTHON} ${script_tests}/check_script_cli.py $<TARGET_FILE:buoyscope>)
add_test(NAME script.interrupt
  COMMAND ${BUOYSCOPE_PYTHON} ${script_tests}/check_script_interrupt.py $<TARGET_FILE:buoyscope>
          ${CMAKE_BINARY_DIR}/test-output/script_interrupt)
set_tests_properties(script.panel_equals_set script.cli_errors script.interrupt
  PROPERTIES LABELS "unit")
if(TARGET buoyscope_explorer_offscreen)
  add_test(NAME script.shipped_scripts
    COMMAND ${BUOYSCOPE_PYTHON} ${script_tests}/check_shipped_scripts.py $<TARGET_FILE:buoyscope>
            ${BUOYSCOPE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-output/shipped_scripts)
  set_tests_properties(script.shipped_scripts PROPERTIES LABELS "unit")
endif()
add_test(NAME script.sweep
  COMMAND ${BUOYSCOPE_PYTHON} ${script_tests}/check_sweep.py $<TARGET_FILE:buoyscope>
          ${BUOYSCOPE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-output/check_sweep)
set_tests_properties(script.sweep PROPERTIES LABELS "unit"
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
# The Python package: pip install --no-build-isolation of the source tree into a fresh venv
# (pyproject.toml, setup.py) reusing this build tree, then import buoyscope, a simulation from its
# installed files and its type stubs (check_pip_install.py).
add_test(NAME script.pip_install
  COMMAND ${BUOYSCOPE_PYTHON} ${script_tests}/check_pip_install.py ${BUOYSCOPE_SOURCE_DIR}
          ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/test-output/pip_install)
set_tests_properties(script.pip_install PROPERTIES LABELS "unit" TIMEOUT 300)
add_test(NAME script.usability
  COMMAND ${BUOYSCOPE_PYTHON} ${script_tests}/check_usability.py $<TARGET_FILE:buoyscope>
          ${BUOYSCOPE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-output/usability)
set_tests_properties(script.usability PROPERTIES LABELS "unit"
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
if(TARGET buoyscope_explorer_offscreen)
  # The dissertation report at --tier smoke (builds it twice, opens it in headless Chromium).
  add_test(NAME script.report_dissertation
    COMMAND ${BUOYSCOPE_PYTHON} ${script_tests}/check_report.py $<TARGET_FILE:buoyscope>
            ${BUOYSCOPE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-output/report_dissertation)
  set_tests_properties(script.report_dissertation PROPERTIES LABELS "unit")
endif()
