# buoyscope::capture - PNG (libpng) and MP4/H.264 (libavcodec/libavformat/libswscale) output,
# the golden-image comparison, recorded runs (RunRecorder/RunReader) and the render job that
# turns a simulation or a recorded run into frames.
if(NOT BUOYSCOPE_BUILD_RENDER)
  return()
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
file(GLOB capture_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(buoyscope_capture STATIC ${capture_sources})
add_library(buoyscope::capture ALIAS buoyscope_capture)
target_include_directories(buoyscope_capture PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(buoyscope_capture
  PUBLIC buoyscope_render buoyscope_models
  PRIVATE PkgConfig::LIBAV PkgConfig::LIBPNG tomlplusplus::tomlplusplus buoyscope_warnings)
