# Test tiers (ARCHITECTURE.md lesson 7): one GoogleTest executable per engine layer, tests
# mirroring source files. Long validations carry the ctest label "validate" (scripts/validate);
# everything else runs in scripts/test.
find_package(GTest REQUIRED)
include(GoogleTest)
set(BUOYSCOPE_TESTS_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# buoyscope_add_test_dir(NAME DIR LIBS...): every *.cpp in tests/DIR becomes one executable NAME.
function(buoyscope_add_test_dir name dir)
  file(GLOB srcs CONFIGURE_DEPENDS ${BUOYSCOPE_TESTS_DIR}/${dir}/*.cpp)
  add_executable(${name} ${srcs})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main buoyscope_warnings)
  target_include_directories(${name} PRIVATE ${BUOYSCOPE_TESTS_DIR})
  target_compile_definitions(${name} PRIVATE
    BUOYSCOPE_SOURCE_DIR="${BUOYSCOPE_SOURCE_DIR}"
    BUOYSCOPE_BINARY_DIR="${CMAKE_BINARY_DIR}"
    BUOYSCOPE_REFERENCE_DIR="${BUOYSCOPE_SOURCE_DIR}/../shared/reference")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit")
endfunction()

buoyscope_add_test_dir(test_physics physics buoyscope::physics)
add_subdirectory(cli)

# hydro and bim live in buoyscope_physics; the graphical layers only when their targets exist
# (e.g. not with -DBUOYSCOPE_BUILD_RENDER=OFF).
foreach(layer hydro bim render capture ui script)
  set(layer_target buoyscope_physics)
  if(layer MATCHES "^(render|capture)$")
    set(layer_target buoyscope_${layer})
  elseif(layer STREQUAL "ui")
    set(layer_target buoyscope_session)
  elseif(layer STREQUAL "script")
    set(layer_target buoyscope_script)
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt AND TARGET ${layer_target})
    add_subdirectory(${layer})
  endif()
endforeach()
