# Fuzz targets (docs/validation.md "Reliability"): one LLVMFuzzerTestOneInput per code path that
# reads what a user hands in (fuzz.hpp). Two builds of the same sources:
#  - this one (any compiler): each target linked with replay_main.cpp; the unit tier replays the
#    seed corpora (fuzz_seeds makes them from the shipped files), the crashers kept in
#    regressions/<target>/ and a few thousand random mutations per target (tests fuzz.<target>);
#  - -DBUOYSCOPE_FUZZ=ON with clang (scripts/fuzz): libFuzzer with AddressSanitizer and
#    UndefinedBehaviorSanitizer, for the long campaigns.
option(BUOYSCOPE_FUZZ "build the fuzz targets for libFuzzer (clang, -fsanitize=fuzzer)" OFF)
if(BUOYSCOPE_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "BUOYSCOPE_FUZZ needs clang (libFuzzer): see scripts/fuzz")
endif()

set(fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(BUOYSCOPE_FUZZ_SEEDS ${CMAKE_BINARY_DIR}/fuzz-seeds CACHE INTERNAL "")
set(BUOYSCOPE_FUZZ_TARGETS "" CACHE INTERNAL "")

# buoyscope_fuzz_target(NAME SOURCE RUNS CORPUS LIBS... [DEFINES ...]): fuzz_NAME, and in the
# normal build the test fuzz.NAME replaying CORPUS (a folder of fuzz-seeds) and regressions/NAME
# with RUNS mutations.
function(buoyscope_fuzz_target name source runs corpus)
  cmake_parse_arguments(F "" "" "LIBS;DEFINES" ${ARGN})
  set(exe fuzz_${name})
  if(BUOYSCOPE_FUZZ)
    add_executable(${exe} ${fuzz_dir}/${source})
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${exe} ${fuzz_dir}/${source} ${fuzz_dir}/replay_main.cpp)
  endif()
  target_link_libraries(${exe} PRIVATE ${F_LIBS} buoyscope_warnings)
  target_include_directories(${exe} PRIVATE ${fuzz_dir} ${BUOYSCOPE_TESTS_DIR})
  target_compile_definitions(${exe} PRIVATE BUOYSCOPE_SOURCE_DIR="${BUOYSCOPE_SOURCE_DIR}"
                             ${F_DEFINES})
  set(BUOYSCOPE_FUZZ_TARGETS ${BUOYSCOPE_FUZZ_TARGETS} "${name}:${corpus}" CACHE INTERNAL "")
  if(NOT BUOYSCOPE_FUZZ)
    file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz-out)
    add_test(NAME fuzz.${name}
             COMMAND ${exe} -runs=${runs} -seed=1 -timeout=60 ${BUOYSCOPE_FUZZ_SEEDS}/${corpus}
                     ${fuzz_dir}/regressions/${name}
             WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz-out)
    set_tests_properties(fuzz.${name} PROPERTIES LABELS "unit;fuzz" FIXTURES_REQUIRED fuzz_seeds
                         TIMEOUT 300
                         ENVIRONMENT "BUOYSCOPE_DATA_DIR=${CMAKE_BINARY_DIR}/share/buoyscope")
  endif()
endfunction()

buoyscope_fuzz_target(scenario scenario_fuzz.cpp 2000 scenario LIBS buoyscope::models)
buoyscope_fuzz_target(set set_fuzz.cpp 2000 set LIBS buoyscope::models)
foreach(fmt stl obj ply gltf)
  buoyscope_fuzz_target(mesh_${fmt} mesh_fuzz.cpp 300 mesh_${fmt} LIBS buoyscope::hydro
                        DEFINES BUOYSCOPE_MESH_EXT="${fmt}")
endforeach()
buoyscope_fuzz_target(golden golden_fuzz.cpp 4000 golden LIBS buoyscope::capture)
find_package(tomlplusplus REQUIRED)
buoyscope_fuzz_target(panel panel_fuzz.cpp 4000 panel
                      LIBS buoyscope_session tomlplusplus::tomlplusplus)
buoyscope_fuzz_target(sweep sweep_fuzz.cpp 2000 sweep LIBS buoyscope::sweep)
buoyscope_fuzz_target(recording recording_fuzz.cpp 2000 recording
                      LIBS buoyscope::capture buoyscope::render)

# The seed corpora, made from the shipped files before the smoke tests run.
add_executable(fuzz_seeds ${fuzz_dir}/make_seeds.cpp)
target_link_libraries(fuzz_seeds PRIVATE buoyscope::capture buoyscope_session buoyscope_warnings)
target_compile_definitions(fuzz_seeds PRIVATE BUOYSCOPE_SOURCE_DIR="${BUOYSCOPE_SOURCE_DIR}")
if(NOT BUOYSCOPE_FUZZ)
  add_test(NAME fuzz.seeds COMMAND fuzz_seeds ${BUOYSCOPE_FUZZ_SEEDS})
  set_tests_properties(fuzz.seeds PROPERTIES LABELS "unit;fuzz" FIXTURES_SETUP fuzz_seeds
                       ENVIRONMENT "BUOYSCOPE_DATA_DIR=${CMAKE_BINARY_DIR}/share/buoyscope")
endif()
