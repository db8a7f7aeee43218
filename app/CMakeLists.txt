# The buoyscope executable: one file per command (cmd_*.cpp), registered at static-init time.
file(GLOB BUOYSCOPE_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(buoyscope ${BUOYSCOPE_APP_SOURCES})
target_include_directories(buoyscope PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(buoyscope PRIVATE buoyscope::physics buoyscope_warnings)
# Optional layers link in when they are built.
foreach(lib buoyscope_hydro buoyscope_bim buoyscope_render buoyscope_capture buoyscope_ui buoyscope_script)
  if(TARGET ${lib})
    target_link_libraries(buoyscope PRIVATE ${lib})
    string(TOUPPER ${lib} def)
    target_compile_definitions(buoyscope PRIVATE HAVE_${def}=1)
  endif()
endforeach()
set_target_properties(buoyscope PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
