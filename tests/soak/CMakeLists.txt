# The 2-minute soak (tests/soak/soak.py; scripts/soak runs the long one): label validate.
find_program(BUOYSCOPE_SOAK_XVFB Xvfb)
if(TARGET buoyscope_explorer AND TARGET buoyscope_python AND BUOYSCOPE_SOAK_XVFB)
  add_test(NAME soak.two_minutes
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/soak.py $<TARGET_FILE:buoyscope>
            ${BUOYSCOPE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-output/soak 2)
  set_tests_properties(soak.two_minutes PROPERTIES LABELS "validate" TIMEOUT 1200)
endif()
