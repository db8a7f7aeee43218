cmake_minimum_required(VERSION 3.25)
project(buoyscope VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BUOYSCOPE_BUILD_TESTS "Build the test suite" ON)
option(BUOYSCOPE_BUILD_RENDER "Build the OpenGL renderer and capture (OSMesa/GLFW/FFmpeg)" ON)
option(BUOYSCOPE_BUILD_BENCH "Build the benchmarks" ON)

# Warnings for our own targets only (third-party headers are included as SYSTEM).
add_library(buoyscope_warnings INTERFACE)
target_compile_options(buoyscope_warnings INTERFACE -Wall -Wextra -Wpedantic)
# GCC 12 reports a false -Wrestrict inside libstdc++'s std::string (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(buoyscope_warnings INTERFACE -Wno-restrict)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)

set(BUOYSCOPE_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
# The Python extension module links the engine libraries: build everything position independent.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

add_subdirectory(engine)
add_subdirectory(app)
if(BUOYSCOPE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BUOYSCOPE_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

# Installation (cmake --install build --prefix P) and the Debian package (cd build && cpack -G
# DEB): P/bin/buoyscope, the Python module in P/lib/python3/dist-packages (Debian's python3 path
# under /usr), and the shipped files in P/share/buoyscope/ (scenarios, scripts, sweeps, shaders,
# and data/: Hulme's tables, which the dissertation report reads), which the program finds
# relative to itself (engine/core/resources.hpp).
include(GNUInstallDirs)
install(TARGETS buoyscope RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET buoyscope_python)
  install(TARGETS buoyscope_python LIBRARY DESTINATION lib/python3/dist-packages)
endif()
# assets/scripts holds the report's package (scripts/report/); no bytecode caches.
install(DIRECTORY assets/scenarios assets/scripts assets/databases DESTINATION ${CMAKE_INSTALL_DATADIR}/buoyscope
        PATTERN __pycache__ EXCLUDE PATTERN *.pyc EXCLUDE)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/assets/sweeps)
  install(DIRECTORY assets/sweeps DESTINATION ${CMAKE_INSTALL_DATADIR}/buoyscope)
endif()
install(DIRECTORY shaders DESTINATION ${CMAKE_INSTALL_DATADIR}/buoyscope)
install(FILES tests/data/hulme-1982-hemisphere-heave.csv tests/data/hulme-1982-hemisphere-surge.csv
        DESTINATION ${CMAKE_INSTALL_DATADIR}/buoyscope/data)
install(FILES README.md LICENSE THIRD-PARTY.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})

set(CPACK_PACKAGE_NAME buoyscope)
set(CPACK_PACKAGE_VENDOR "buoyscope")
set(CPACK_PACKAGE_CONTACT "buoyscope maintainers <buoyscope@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "explorer for a wave-energy buoy with an internal pendulum (simulator, renderer, Python)")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# The shared libraries' packages come from dpkg-shlibdeps (dpkg-dev); Python's are named here:
# the module needs numpy, `buoyscope plot` matplotlib, the real-window explorer a display.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3 (>= 3.11), python3-numpy, python3-matplotlib")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "ffmpeg, xvfb")
set(CPACK_DEBIAN_COMPRESSION_TYPE gzip)
set(CPACK_RESOURCE_FILE_LICENSE ${CMAKE_CURRENT_SOURCE_DIR}/LICENSE)
include(CPack)
