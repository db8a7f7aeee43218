# Test tiers (docs/architecture.md "Tests"): one GoogleTest executable per engine layer,
# tests/<layer>/ mirroring engine/<layer>/, the command-line tests in tests/cli/. Reference data
# lives in tests/data/ (each file names its source). Long validations carry the ctest label
# "validate" (scripts/validate); everything else runs in scripts/test. tests/fuzz/ holds the fuzz
# targets (their corpus replay and smoke run in the unit tier).
find_package(GTest REQUIRED)
find_package(assimp REQUIRED)  # tests/geometry reads exported scenes back
include(GoogleTest)
set(BUOYSCOPE_TESTS_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# buoyscope_test_target(NAME LABEL SOURCES ... LIBS ... [PROPERTIES ...]): a GoogleTest
# executable whose tests carry LABEL (and the ctest PROPERTIES).
function(buoyscope_test_target name label)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;PROPERTIES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main
                        buoyscope_warnings)
  target_include_directories(${name} PRIVATE ${BUOYSCOPE_TESTS_DIR})
  target_compile_definitions(${name} PRIVATE
    BUOYSCOPE_SOURCE_DIR="${BUOYSCOPE_SOURCE_DIR}"
    BUOYSCOPE_BINARY_DIR="${CMAKE_BINARY_DIR}"
    BUOYSCOPE_TEST_DATA_DIR="${BUOYSCOPE_TESTS_DIR}/data")
  # The shipped files (databases named by the shipped scenarios) as the build tree's program
  # finds them (core/resources.hpp); a test executable is not beside share/buoyscope.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${label}"
                       ENVIRONMENT "BUOYSCOPE_DATA_DIR=${CMAKE_BINARY_DIR}/share/buoyscope"
                       ${T_PROPERTIES})
endfunction()

# buoyscope_add_test_dir(NAME DIR LIBS...): every *.cpp in tests/DIR becomes one executable NAME.
function(buoyscope_add_test_dir name dir)
  file(GLOB srcs CONFIGURE_DEPENDS ${BUOYSCOPE_TESTS_DIR}/${dir}/*.cpp)
  buoyscope_test_target(${name} unit SOURCES ${srcs} LIBS ${ARGN})
endfunction()

find_package(ZLIB REQUIRED)  # crc32_test: zlib's crc32 as the independent reference
buoyscope_add_test_dir(test_core core buoyscope::core ZLIB::ZLIB)
buoyscope_add_test_dir(test_geometry geometry buoyscope::geometry buoyscope::hydro assimp::assimp)
add_subdirectory(physics)
buoyscope_add_test_dir(test_hydro hydro buoyscope::hydro)
add_subdirectory(bim)
find_package(HDF5 REQUIRED COMPONENTS C)
buoyscope_add_test_dir(test_run run buoyscope::run HDF5::HDF5)
buoyscope_add_test_dir(test_hydrodb hydrodb buoyscope::hydrodb)
buoyscope_add_test_dir(test_studies studies buoyscope::studies)
buoyscope_add_test_dir(test_sweep sweep buoyscope::sweep)
add_subdirectory(cli)

# The graphical layers only when their targets exist (not with -DBUOYSCOPE_BUILD_RENDER=OFF).
foreach(layer session render capture explorer script)
  set(layer_target buoyscope_${layer})
  if(layer STREQUAL "explorer")
    set(layer_target buoyscope_session)  # its window tests check for the window themselves
  endif()
  if(TARGET ${layer_target})
    add_subdirectory(${layer})
  endif()
endforeach()

# The examples (examples/, label examples): each run at its short setting by
# examples/check_examples.py, which checks the files it writes. Rendering needs the capture
# layer, the panel capture the headless panel and the script layer, `plot` the script layer.
set(examples)
if(TARGET buoyscope_capture)
  list(APPEND examples 01-render-video)
endif()
if(TARGET buoyscope_script AND TARGET buoyscope_explorer_offscreen)
  list(APPEND examples 02-panel-capture)
endif()
if(TARGET buoyscope_script)
  list(APPEND examples 03-sweep-and-plot 04-irregular-sea)
endif()
list(APPEND examples 05-paraview-export 06-bem-database-cummins)
foreach(example ${examples})
  add_test(NAME examples.${example}
    COMMAND /usr/bin/python3 ${BUOYSCOPE_SOURCE_DIR}/examples/check_examples.py ${example}
            $<TARGET_FILE:buoyscope> ${BUOYSCOPE_SOURCE_DIR}
            ${CMAKE_BINARY_DIR}/test-output/examples/${example})
  set_tests_properties(examples.${example} PROPERTIES LABELS "examples" TIMEOUT 300)
endforeach()

# Fuzz targets with their seed corpora and regressions (fuzz/CMakeLists.txt): the recording and
# golden-list targets and the seeds need the capture layer, the panel target the session.
if(TARGET buoyscope_capture AND TARGET buoyscope_session)
  add_subdirectory(fuzz)
endif()
add_subdirectory(soak)  # the 2-minute soak (label validate)

# The include rule of docs/architecture.md (a layer includes only the layers below it; the
# explorer's session no GL), with a self-test that an added upward include is reported.
add_test(NAME architecture.include_rule
  COMMAND /usr/bin/python3 ${BUOYSCOPE_TESTS_DIR}/architecture/check_layers.py ${BUOYSCOPE_SOURCE_DIR}
          --self-test)
set_tests_properties(architecture.include_rule PROPERTIES LABELS "unit")
