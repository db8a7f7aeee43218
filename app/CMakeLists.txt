# The buoyscope program. main.cpp dispatches to the commands, one cmd_*.cpp each, registered at
# static-initialization time. The commands are the object library buoyscope_cli so that another
# program can carry every command with a hydro model of its own (tests/physics/toy_model).
file(GLOB BUOYSCOPE_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM BUOYSCOPE_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(buoyscope_cli OBJECT ${BUOYSCOPE_CLI_SOURCES})
target_include_directories(buoyscope_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(buoyscope_cli PUBLIC buoyscope_run buoyscope_sweep buoyscope_studies
                      PRIVATE buoyscope_warnings)
# Optional layers link in when they are built.
foreach(lib buoyscope_render buoyscope_capture buoyscope_explorer buoyscope_script)
  if(TARGET ${lib})
    target_link_libraries(buoyscope_cli PUBLIC ${lib})
    string(TOUPPER ${lib} def)
    target_compile_definitions(buoyscope_cli PRIVATE HAVE_${def}=1)
  endif()
endforeach()

add_executable(buoyscope main.cpp)
target_compile_definitions(buoyscope PRIVATE BUOYSCOPE_VERSION="${PROJECT_VERSION}")
target_link_libraries(buoyscope PRIVATE buoyscope_cli buoyscope_warnings)
set_target_properties(buoyscope PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The shipped files beside the program, as an installed program finds them
# (core/resources.hpp): BUILD/share/buoyscope/{scenarios,scripts,sweeps,databases,shaders,data} link to the
# source tree.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/buoyscope)
foreach(pair "scenarios;assets/scenarios" "scripts;assets/scripts" "sweeps;assets/sweeps"
             "databases;assets/databases" "shaders;shaders" "data;tests/data")
  list(GET pair 0 name)
  list(GET pair 1 src)
  if(EXISTS ${BUOYSCOPE_SOURCE_DIR}/${src})
    file(CREATE_LINK ${BUOYSCOPE_SOURCE_DIR}/${src} ${CMAKE_BINARY_DIR}/share/buoyscope/${name}
         SYMBOLIC)
  endif()
endforeach()
