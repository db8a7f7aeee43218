# Tests of engine/bim (weak-scatterer BIM). Unit tests (label "unit", small grids, a few
# minutes in all) are the *.cpp here; the full validations (label "validate", scripts/validate)
# are in validate/.
buoyscope_add_test_dir(test_bim bim buoyscope::bim)

file(GLOB bim_validate_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/validate/*.cpp)
if(bim_validate_srcs)
  buoyscope_test_target(validate_bim validate SOURCES ${bim_validate_srcs} LIBS buoyscope::bim
                        PROPERTIES TIMEOUT 3600)
endif()
