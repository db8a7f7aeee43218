# buoyscope_session - the explorer's GL-free core: panel declarations validated against the
# parameter table and the Session (Scenario + Model + Simulation with per-parameter apply rules).
# Used by the Python module (engine/script) and the window (buoyscope_ui below).
# live_run: the explorer's simulation on a worker thread ahead of the display.
find_package(Threads REQUIRED)
add_library(buoyscope_session STATIC panel.cpp session.cpp timeline.cpp compare.cpp live_run.cpp)
target_include_directories(buoyscope_session PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(buoyscope_session PUBLIC buoyscope_models Threads::Threads
  PRIVATE buoyscope_warnings)

# buoyscope_ui_offscreen - headless frames with the explorer panel drawn in (Python render()).
# buoyscope_ui - the GLFW window of `buoyscope explore` (GL 3.3 core, same Renderer).
if(NOT TARGET buoyscope_render OR NOT TARGET buoyscope_imgui_gl3)
  message(STATUS "renderer off: no explorer window, no rendering from scripts")
  return()
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(UI_IMGUI REQUIRED IMPORTED_TARGET imgui)
add_library(buoyscope_ui_offscreen STATIC panel_view.cpp replay_view.cpp offscreen.cpp)
target_link_libraries(buoyscope_ui_offscreen PUBLIC buoyscope_session buoyscope_render
  PRIVATE buoyscope_imgui_gl3 PkgConfig::UI_IMGUI buoyscope_warnings)

find_package(glfw3 3.3 QUIET)
if(NOT glfw3_FOUND)
  message(STATUS "GLFW 3.3 not found (libglfw3-dev): no explorer window")
  return()
endif()
# window: the frame loop; explorer_window: GLFW and ImGui set-up and input; explorer_live and
# explorer_replay: the two modes; save_run: Save recording's run folder.
add_library(buoyscope_ui STATIC window.cpp explorer_window.cpp explorer_live.cpp
  explorer_replay.cpp save_run.cpp recorded_run.cpp)
target_link_libraries(buoyscope_ui PUBLIC buoyscope_ui_offscreen buoyscope_capture buoyscope_run
  PRIVATE buoyscope_imgui_gl3 PkgConfig::UI_IMGUI glfw buoyscope_warnings)
