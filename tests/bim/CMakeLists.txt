# Tests of engine/bim (weak-scatterer BIM). Unit tests (label "unit", small grids, a few
# minutes in all) are the *.cpp here; the full validations (label "validate", scripts/validate)
# are in validate/.
buoyscope_add_test_dir(test_bim bim buoyscope::physics)

file(GLOB bim_validate_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/validate/*.cpp)
if(bim_validate_srcs)
  add_executable(validate_bim ${bim_validate_srcs})
  target_link_libraries(validate_bim PRIVATE buoyscope::physics GTest::gtest GTest::gtest_main
                        buoyscope_warnings)
  target_include_directories(validate_bim PRIVATE ${BUOYSCOPE_TESTS_DIR})
  target_compile_definitions(validate_bim PRIVATE
    BUOYSCOPE_SOURCE_DIR="${BUOYSCOPE_SOURCE_DIR}"
    BUOYSCOPE_BINARY_DIR="${CMAKE_BINARY_DIR}"
    BUOYSCOPE_REFERENCE_DIR="${BUOYSCOPE_SOURCE_DIR}/../shared/reference")
  gtest_discover_tests(validate_bim DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "validate"
                       TIMEOUT 3600)
endif()
