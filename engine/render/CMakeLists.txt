# buoyscope::render - OpenGL 3.3 core drawing of a FrameSnapshot (GL-free engine data in, pixels
# out). GL is reached only through function pointers from the active context (glad loader
# generated at build time from python3-glad's bundled gl.xml), so the same code runs under OSMesa
# (headless, here) and in a GLFW window (explorer). Shaders in shaders/ are embedded at build time.
if(NOT BUOYSCOPE_BUILD_RENDER)
  return()
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)  # render.backend = "egl" (libegl-dev)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_program(BUOYSCOPE_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
execute_process(COMMAND ${BUOYSCOPE_SYSTEM_PYTHON} -c "import glad"
  RESULT_VARIABLE glad_missing OUTPUT_QUIET ERROR_QUIET)
if(glad_missing)
  message(FATAL_ERROR "the renderer needs Debian's python3-glad (apt-get install python3-glad) "
                      "or -DBUOYSCOPE_BUILD_RENDER=OFF")
endif()

# glad: OpenGL 3.3 core + KHR_debug, offline (--reproducible uses the bundled gl.xml).
set(glad_dir ${CMAKE_CURRENT_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${glad_dir}/src/gl.c ${glad_dir}/include/glad/gl.h
  COMMAND ${BUOYSCOPE_SYSTEM_PYTHON} -m glad --quiet --reproducible --api gl:core=3.3
          --extensions GL_KHR_debug --out-path ${glad_dir} c
  COMMENT "Generating the glad OpenGL 3.3 core loader")
add_library(buoyscope_glad STATIC ${glad_dir}/src/gl.c)
target_include_directories(buoyscope_glad SYSTEM PUBLIC ${glad_dir}/include)

# Shaders embedded into the library (found independent of the working directory).
file(GLOB shader_files CONFIGURE_DEPENDS ${BUOYSCOPE_SOURCE_DIR}/shaders/*.glsl
  ${BUOYSCOPE_SOURCE_DIR}/shaders/*.vert ${BUOYSCOPE_SOURCE_DIR}/shaders/*.frag)
set(shader_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
string(REPLACE ";" "|" shader_list "${shader_files}")
add_custom_command(
  OUTPUT ${shader_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUT=${shader_cpp} -DNAMESPACE=bs::render -DFUNC=embedded_shader
          "-DFILES=${shader_list}" -P ${BUOYSCOPE_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${shader_files} ${BUOYSCOPE_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding shaders" VERBATIM)

# Dear ImGui 1.86 OpenGL3 backend from Debian's shipped source, built on our glad loader.
set(imgui_backend /usr/share/doc/libimgui-dev/examples/backends/imgui_impl_opengl3.cpp)
if(NOT EXISTS ${imgui_backend})
  message(FATAL_ERROR "missing ${imgui_backend} (apt-get install libimgui-dev)")
endif()
add_library(buoyscope_imgui_gl3 STATIC ${imgui_backend})
target_include_directories(buoyscope_imgui_gl3 SYSTEM PUBLIC /usr/include/imgui/backends)
target_compile_definitions(buoyscope_imgui_gl3 PUBLIC IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_compile_options(buoyscope_imgui_gl3 PRIVATE -include glad/gl.h -w)
target_link_libraries(buoyscope_imgui_gl3 PUBLIC buoyscope_glad PkgConfig::IMGUI)

file(GLOB render_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(buoyscope_render STATIC ${render_sources} ${shader_cpp})
add_library(buoyscope::render ALIAS buoyscope_render)
target_include_directories(buoyscope_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(buoyscope_render
  PUBLIC buoyscope_scene buoyscope_core buoyscope_glad
  PRIVATE buoyscope_imgui_gl3 PkgConfig::OSMESA PkgConfig::EGL buoyscope_warnings)
# The CPU post-process's loops select with comparisons; without trapping math the compiler may
# turn those into SIMD blends (no floating-point exceptions are used anywhere).
set_source_files_properties(post_process.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
