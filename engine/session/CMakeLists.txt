# buoyscope_session - the explorer's GL-free core: panel declarations validated against the
# parameter table and the Session (Scenario + Model + Simulation with per-parameter apply rules).
# Used by the Python module (engine/script) and the window (engine/explorer). Builds and tests
# with no GL library (tests/session: session.no_gl checks the test binary's libraries).
# live_run: the explorer's simulation on a worker thread ahead of the display.
find_package(Threads REQUIRED)
add_library(buoyscope_session STATIC panel.cpp session.cpp timeline.cpp compare.cpp live_run.cpp)
target_include_directories(buoyscope_session PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(buoyscope_session PUBLIC buoyscope_models Threads::Threads
  PRIVATE buoyscope_warnings)
