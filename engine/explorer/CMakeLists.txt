# The explorer (engine/explorer) above the GL-free session (engine/session).
# buoyscope_explorer_offscreen - headless frames with the explorer panel drawn in (Python render()).
# buoyscope_explorer - the GLFW window of `buoyscope explore` (GL 3.3 core, same Renderer).
if(NOT TARGET buoyscope_render OR NOT TARGET buoyscope_imgui_gl3)
  message(STATUS "renderer off: no explorer window, no rendering from scripts")
  return()
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(EXPLORER_IMGUI REQUIRED IMPORTED_TARGET imgui)
add_library(buoyscope_explorer_offscreen STATIC panel_view.cpp replay_view.cpp offscreen.cpp)
target_link_libraries(buoyscope_explorer_offscreen PUBLIC buoyscope_session buoyscope_render
  PRIVATE buoyscope_imgui_gl3 PkgConfig::EXPLORER_IMGUI buoyscope_warnings)

find_package(glfw3 3.3 QUIET)
if(NOT glfw3_FOUND)
  message(STATUS "GLFW 3.3 not found (libglfw3-dev): no explorer window")
  return()
endif()
# window: the frame loop; explorer_window: GLFW and ImGui set-up and input; explorer_live and
# explorer_replay: the two modes; save_run: Save recording's run folder.
add_library(buoyscope_explorer STATIC window.cpp explorer_window.cpp explorer_live.cpp
  explorer_replay.cpp save_run.cpp recorded_run.cpp)
target_link_libraries(buoyscope_explorer PUBLIC buoyscope_explorer_offscreen buoyscope_capture buoyscope_run
  PRIVATE buoyscope_imgui_gl3 PkgConfig::EXPLORER_IMGUI glfw buoyscope_warnings)
