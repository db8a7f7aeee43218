# buoyscope_session - the explorer's GL-free core: panel declarations validated against the
# parameter table and the Session (ParamSet + Model + Simulation with per-parameter apply rules).
# Used by the Python module (engine/script) and the window (buoyscope_ui below).
add_library(buoyscope_session STATIC panel.cpp session.cpp)
target_include_directories(buoyscope_session PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(buoyscope_session PUBLIC buoyscope_physics PRIVATE buoyscope_warnings)
set_target_properties(buoyscope_session PROPERTIES POSITION_INDEPENDENT_CODE ON)
