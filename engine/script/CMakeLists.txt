# buoyscope_script - Python 3 scripting with pybind11 (Debian's pybind11-dev, python3-dev):
#   buoyscope_script      static library: the embedded interpreter (Host) with the module built in,
#                         used by `buoyscope script` and `buoyscope explore --script`
#   buoyscope_python      the importable extension module, written to build/python/ so that
#                         PYTHONPATH=build/python /usr/bin/python3 -c "import buoyscope" works
# Both compile the same bindings (bindings.cpp). Debian's numpy belongs to /usr/bin/python3, so
# it is the default interpreter (the pyenv shim first on PATH breaks pybind11's search).
if(NOT DEFINED PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python used for the buoyscope module")
endif()
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "pybind11 not found: the buoyscope Python module and `buoyscope script` are off")
  return()
endif()
set(BUOYSCOPE_PYTHON ${PYTHON_EXECUTABLE} CACHE INTERNAL "")

# The extension module is a shared object: everything it links is position independent
# (CMAKE_POSITION_INDEPENDENT_CODE in the top CMakeLists.txt).
set(script_render_src ${CMAKE_CURRENT_SOURCE_DIR}/render_bindings_none.cpp)
set(script_render_libs)
if(TARGET buoyscope_render AND TARGET buoyscope_capture AND TARGET buoyscope_explorer_offscreen)
  set(script_render_src ${CMAKE_CURRENT_SOURCE_DIR}/render_bindings.cpp)
  set(script_render_libs buoyscope_explorer_offscreen buoyscope_capture buoyscope_render)
endif()

add_library(buoyscope_script_bindings OBJECT bindings.cpp convert.cpp scenario_bindings.cpp
  simulation_bindings.cpp panel_bindings.cpp sweep_bindings.cpp export_bindings.cpp
  ${script_render_src})
target_include_directories(buoyscope_script_bindings PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(buoyscope_script_bindings PUBLIC pybind11::pybind11 buoyscope_session
  buoyscope_sweep buoyscope_run ${script_render_libs} PRIVATE buoyscope_warnings)
set_target_properties(buoyscope_script_bindings PROPERTIES CXX_VISIBILITY_PRESET hidden)
target_compile_definitions(buoyscope_script_bindings PRIVATE BUOYSCOPE_VERSION="${PROJECT_VERSION}")

add_library(buoyscope_script STATIC host.cpp $<TARGET_OBJECTS:buoyscope_script_bindings>)
target_include_directories(buoyscope_script PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(buoyscope_script PUBLIC buoyscope_session buoyscope_sweep buoyscope_run
  ${script_render_libs} PRIVATE pybind11::embed buoyscope_warnings)
# The app needs libpython itself (the static library's users link it).
target_link_libraries(buoyscope_script INTERFACE pybind11::embed)

pybind11_add_module(buoyscope_python MODULE NO_EXTRAS module.cpp $<TARGET_OBJECTS:buoyscope_script_bindings>)
target_include_directories(buoyscope_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(buoyscope_python PRIVATE buoyscope_session buoyscope_sweep buoyscope_run
  ${script_render_libs} buoyscope_warnings)
set_target_properties(buoyscope_python PROPERTIES OUTPUT_NAME buoyscope
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
set_target_properties(buoyscope_script buoyscope_python PROPERTIES CXX_VISIBILITY_PRESET hidden)
