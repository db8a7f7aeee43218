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
