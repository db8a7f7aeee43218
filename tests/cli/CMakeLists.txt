# Command-line tests, all in one place: they run the real buoyscope binary (bad input and its exit
# codes, outputs, reproducibility; the hydrostatics/decay, radiation/diffraction and render
# commands; faults: full disk, unwritable folder, SIGKILL, corrupt and diverging runs; a program
# built with a hydro model of the tests' own, toy_model/).
file(GLOB cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(cli_libs buoyscope::models)
if(TARGET buoyscope_capture)
  list(APPEND cli_libs buoyscope::capture)
else()
  list(FILTER cli_srcs EXCLUDE REGEX "(render_commands|fault)_test\\.cpp$")
endif()
buoyscope_test_target(test_cli unit SOURCES ${cli_srcs} LIBS ${cli_libs})
target_compile_definitions(test_cli PRIVATE BUOYSCOPE_EXE="$<TARGET_FILE:buoyscope>"
                           BUOYSCOPE_HAVE_MPI=$<BOOL:${BUOYSCOPE_HAVE_MPI}>)
add_dependencies(test_cli buoyscope)

# A program with every command and the tests' own hydro model (toy_model/), and its test: adding a
# model is one folder and one registration line (docs/architecture.md "Adding a hydro model").
add_executable(buoyscope_toy ${BUOYSCOPE_SOURCE_DIR}/app/main.cpp toy_model/toy_model.cpp)
target_link_libraries(buoyscope_toy PRIVATE buoyscope_cli buoyscope_warnings)
target_compile_definitions(buoyscope_toy PRIVATE BUOYSCOPE_VERSION="${PROJECT_VERSION}")
buoyscope_test_target(test_toy_model unit SOURCES toy_model/toy_model_test.cpp LIBS buoyscope::core)
target_compile_definitions(test_toy_model PRIVATE BUOYSCOPE_TOY_EXE="$<TARGET_FILE:buoyscope_toy>")
add_dependencies(test_toy_model buoyscope_toy)

# h5py (python3-h5py, Debian's /usr/bin/python3) reads run.h5 and sweep.h5: every column equals
# the CSV's, units and description on every dataset.
if(DEFINED PYTHON_EXECUTABLE)
  set(cli_python ${PYTHON_EXECUTABLE})
else()
  set(cli_python /usr/bin/python3)
endif()
add_test(NAME cli.h5py_reads_run_and_sweep_files
  COMMAND ${cli_python} ${CMAKE_CURRENT_SOURCE_DIR}/check_h5.py $<TARGET_FILE:buoyscope>
          ${BUOYSCOPE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-output/check_h5)
set_tests_properties(cli.h5py_reads_run_and_sweep_files PROPERTIES LABELS "unit")

# The hydrodynamic database: `bem`'s BEMIO file read by h5py with WEC-Sim's names; a BEMIO file
# and a Capytaine NetCDF dataset written by the test (Debian's python3-xarray, python3-netcdf4)
# import with the same coefficients.
add_test(NAME cli.database_files_import
  COMMAND ${cli_python} ${CMAKE_CURRENT_SOURCE_DIR}/check_database_import.py $<TARGET_FILE:buoyscope>
          ${BUOYSCOPE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-output/check_database)
set_tests_properties(cli.database_files_import PROPERTIES LABELS "unit")

# Validate tier: a real single-node Slurm (slurm-wlm, munge) runs the generated job array and the
# gather step; the table equals the local run's.
add_test(NAME cli.slurm_job_array_equals_local
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/validate/slurm_sweep.sh $<TARGET_FILE:buoyscope>
          ${BUOYSCOPE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-output/slurm_sweep)
set_tests_properties(cli.slurm_job_array_equals_local PROPERTIES LABELS "validate" TIMEOUT 900)
# The ParaView export read back with VTK's reader (Debian's python3-vtk9), the plot command, and
# the installed tree (cmake --install into a temporary prefix, cpack -G DEB).
if(TARGET buoyscope_python)
  execute_process(COMMAND ${BUOYSCOPE_PYTHON} -c "import vtk" RESULT_VARIABLE no_vtk
                  OUTPUT_QUIET ERROR_QUIET)
  if(no_vtk EQUAL 0)
    add_test(NAME cli.vtk_export
      COMMAND ${BUOYSCOPE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_vtk_export.py
              $<TARGET_FILE:buoyscope> ${BUOYSCOPE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-output/vtk_export)
    set_tests_properties(cli.vtk_export PROPERTIES LABELS "unit" TIMEOUT 300
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
  else()
    message(STATUS "python3-vtk9 missing: the VTK export test is off")
  endif()
endif()
# run.h5 and sweep.h5 open as xarray datasets (python3-xarray, python3-h5netcdf, python3-netcdf4).
add_test(NAME cli.xarray_opens_run_and_sweep_files
  COMMAND ${BUOYSCOPE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_xarray.py
          $<TARGET_FILE:buoyscope> ${BUOYSCOPE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-output/xarray)
set_tests_properties(cli.xarray_opens_run_and_sweep_files PROPERTIES LABELS "unit" TIMEOUT 300)
# `plot` on every shipped sweep (cut short), a 2-D grid with failed cases and bad inputs.
add_test(NAME cli.plot_sweeps
  COMMAND ${BUOYSCOPE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_plot_sweeps.py
          $<TARGET_FILE:buoyscope> ${BUOYSCOPE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-output/plot_sweeps)
set_tests_properties(cli.plot_sweeps PROPERTIES LABELS "unit" TIMEOUT 600)
add_test(NAME cli.install
  COMMAND ${BUOYSCOPE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_install.py ${CMAKE_BINARY_DIR}
          ${CMAKE_BINARY_DIR}/test-output/install)
set_tests_properties(cli.install PROPERTIES LABELS "unit" TIMEOUT 300 RUN_SERIAL TRUE)
# README "Getting started" as written, in a fresh folder (about a minute).
add_test(NAME cli.readme_getting_started
  COMMAND ${BUOYSCOPE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_getting_started.py
          ${BUOYSCOPE_SOURCE_DIR} ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/test-output/getting_started)
set_tests_properties(cli.readme_getting_started PROPERTIES LABELS "unit" TIMEOUT 900
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
