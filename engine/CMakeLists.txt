# Engine libraries, one per layer (ARCHITECTURE.md lesson 6):
#   buoyscope::core     parameters, errors, math types          (Eigen, toml++)
#   buoyscope::physics  waves, dynamics, PTO, hydro models, sim  (core; Eigen only - no GL)
#   further layers (render, capture, ui, script) add their own folders below.
file(GLOB BUOYSCOPE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_library(buoyscope_core STATIC ${BUOYSCOPE_CORE_SOURCES})
add_library(buoyscope::core ALIAS buoyscope_core)
target_include_directories(buoyscope_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(buoyscope_core PUBLIC Eigen3::Eigen PRIVATE tomlplusplus::tomlplusplus buoyscope_warnings)

# physics/: waves, dynamics, simulation; hydro/: panels, hydrostatics, Froude-Krylov, added mass;
# bim/: the weak-scatterer boundary integral method. All GL-free; assimp only reads hull meshes.
file(GLOB BUOYSCOPE_PHYSICS_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/physics/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/hydro/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bim/*.cpp)
add_library(buoyscope_physics STATIC ${BUOYSCOPE_PHYSICS_SOURCES})
add_library(buoyscope::physics ALIAS buoyscope_physics)
find_package(assimp REQUIRED)
target_link_libraries(buoyscope_physics PUBLIC buoyscope_core PRIVATE assimp::assimp buoyscope_warnings)

# Optional layers: each folder with a CMakeLists.txt of its own.
foreach(layer render capture ui script)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()

# bim/: dense LU and BLAS-3 kernels of the boundary integral method from Debian's LAPACKE and
# OpenBLAS (liblapacke-dev, libopenblas-dev).
find_library(BUOYSCOPE_LAPACKE_LIB lapacke REQUIRED)
find_library(BUOYSCOPE_OPENBLAS_LIB openblas REQUIRED)
target_link_libraries(buoyscope_physics PRIVATE ${BUOYSCOPE_LAPACKE_LIB} ${BUOYSCOPE_OPENBLAS_LIB})
