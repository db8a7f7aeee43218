# Tests of the explorer's GL-free session (engine/session): panel declarations, the session's
# apply rules, the live worker, the timeline, run comparison. session.no_gl shows the test
# program runs with no GL, EGL, OSMesa or GLFW library loaded.
buoyscope_add_test_dir(test_session session buoyscope_session)
add_test(NAME session.no_gl
         COMMAND sh -c "! ldd \"$1\" | grep -Ei 'lib(GL|EGL|OSMesa|glfw|GLX)'" sh
                 $<TARGET_FILE:test_session>)
set_tests_properties(session.no_gl PROPERTIES LABELS unit)
