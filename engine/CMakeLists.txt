# Engine libraries, one per layer (docs/architecture.md has the picture). A layer links only the
# layers below it, and its headers include only theirs:
#   buoyscope_core      parameter table and groups, errors, atomic files, math types, JSON files
#                       (Eigen, toml++, nlohmann-json)
#   buoyscope_scene     the GL-free frame snapshot the renderer reads (header-only)
#   buoyscope_geometry  panels, mesh files, the procedural hull, the hull of a scenario (assimp)
#   buoyscope_physics   waves, model, dynamics, clutch, integrator, simulation, analysis, the hydro
#                       interface and registry, the none and prescribed models
#   buoyscope_hydro     panel hydrodynamics and the froude-krylov model
#   buoyscope_bim       the weak-scatterer BIM (LAPACKE, OpenBLAS)
#   buoyscope_hydrodb   the frequency-domain database of a body and its files (HDF5)
#   buoyscope_studies   studies above the models: the hull's database from forced BIM runs
#   buoyscope_models    every hydro model of this build (what programs link)
#   buoyscope_run       one run of a scenario into a run directory and its output sinks (HDF5)
#   buoyscope_sweep     parameter sweeps: spec, cases, local/MPI/Slurm runners, tables
#   session             the explorer's GL-free core (Session, LiveRun, Timeline, panel, compare)
#   render, capture, explorer, script: the graphical and scripting layers, in their own folders.
include(${BUOYSCOPE_SOURCE_DIR}/cmake/registrations.cmake)

function(buoyscope_layer name dir)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  list(FILTER srcs EXCLUDE REGEX "/register\\.cpp$")
  add_library(${name} STATIC ${srcs})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE buoyscope_warnings)
endfunction()

buoyscope_layer(buoyscope_core core)
add_library(buoyscope::core ALIAS buoyscope_core)
# core/version.cpp reads the provenance header written at every build (cmake/provenance.cmake).
set(BUOYSCOPE_PROVENANCE_HEADER ${CMAKE_BINARY_DIR}/generated/buoyscope_provenance.hpp)
add_custom_target(buoyscope_provenance
  COMMAND ${CMAKE_COMMAND} -DSRC=${BUOYSCOPE_SOURCE_DIR} -DOUT=${BUOYSCOPE_PROVENANCE_HEADER}
          -DVERSION=${PROJECT_VERSION} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
          -P ${BUOYSCOPE_SOURCE_DIR}/cmake/provenance.cmake
  BYPRODUCTS ${BUOYSCOPE_PROVENANCE_HEADER}
  COMMENT "provenance: version, commit, build type")
add_dependencies(buoyscope_core buoyscope_provenance)
target_include_directories(buoyscope_core PRIVATE ${CMAKE_BINARY_DIR}/generated)
# JSON files (summary.json, the sweep's markers) are nlohmann values (core/json.hpp).
find_package(nlohmann_json 3.10 REQUIRED)
target_link_libraries(buoyscope_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
                      PRIVATE tomlplusplus::tomlplusplus)

add_library(buoyscope_scene INTERFACE)
add_library(buoyscope::scene ALIAS buoyscope_scene)
target_include_directories(buoyscope_scene INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(buoyscope_scene INTERFACE Eigen3::Eigen)

find_package(assimp REQUIRED)
buoyscope_layer(buoyscope_geometry geometry)
add_library(buoyscope::geometry ALIAS buoyscope_geometry)
target_link_libraries(buoyscope_geometry PUBLIC buoyscope_core buoyscope_scene
                      PRIVATE assimp::assimp)
buoyscope_registrations(buoyscope_geometry DEPENDS buoyscope_core buoyscope_scene
                        SOURCES geometry/register.cpp)

buoyscope_layer(buoyscope_physics physics)
add_library(buoyscope::physics ALIAS buoyscope_physics)
target_link_libraries(buoyscope_physics PUBLIC buoyscope_geometry)
buoyscope_registrations(buoyscope_physics DEPENDS buoyscope_geometry SOURCES physics/register.cpp)

buoyscope_layer(buoyscope_hydro hydro)
add_library(buoyscope::hydro ALIAS buoyscope_hydro)
target_link_libraries(buoyscope_hydro PUBLIC buoyscope_physics buoyscope_hydrodb)
buoyscope_registrations(buoyscope_hydro DEPENDS buoyscope_physics SOURCES hydro/register.cpp)

# bim/: dense LU and BLAS-3 kernels from Debian's LAPACKE and OpenBLAS (liblapacke-dev,
# libopenblas-dev).
find_library(BUOYSCOPE_LAPACKE_LIB lapacke REQUIRED)
find_library(BUOYSCOPE_OPENBLAS_LIB openblas REQUIRED)
buoyscope_layer(buoyscope_bim bim)
add_library(buoyscope::bim ALIAS buoyscope_bim)
target_link_libraries(buoyscope_bim PUBLIC buoyscope_hydro
                      PRIVATE ${BUOYSCOPE_LAPACKE_LIB} ${BUOYSCOPE_OPENBLAS_LIB})
# sqrt without errno (the BIM never reads errno), so that the influence loops' square roots run on
# SIMD lanes; IEEE sqrt and division are exact either way, so the results do not change.
target_compile_options(buoyscope_bim PRIVATE -fno-math-errno)
buoyscope_registrations(buoyscope_bim DEPENDS buoyscope_hydro SOURCES bim/register.cpp)

# hydrodb/: the frequency-domain hydrodynamic database of a body (A, B, X, C, K(t), RAO) and its
# file formats (BEMIO HDF5 through Debian's HDF5 C library).
find_package(HDF5 REQUIRED COMPONENTS C HL)
buoyscope_layer(buoyscope_hydrodb hydrodb)
add_library(buoyscope::hydrodb ALIAS buoyscope_hydrodb)
target_link_libraries(buoyscope_hydrodb PUBLIC buoyscope_core PRIVATE HDF5::HDF5 ${HDF5_HL_LIBRARIES})

# studies/: studies above the models - the hull's database from forced BIM runs (`bem`).
buoyscope_layer(buoyscope_studies studies)
add_library(buoyscope::studies ALIAS buoyscope_studies)
target_link_libraries(buoyscope_studies PUBLIC buoyscope_bim buoyscope_hydrodb)

add_library(buoyscope_models INTERFACE)
add_library(buoyscope::models ALIAS buoyscope_models)
target_link_libraries(buoyscope_models INTERFACE buoyscope_bim)

# run/: one run of a scenario into a run directory (simulate, sweep cases) and its output sinks;
# run.h5 through Debian's HDF5 C library (libhdf5-dev; found above).
buoyscope_layer(buoyscope_run run)
add_library(buoyscope::run ALIAS buoyscope_run)
target_link_libraries(buoyscope_run PUBLIC buoyscope_models PRIVATE HDF5::HDF5 ${HDF5_HL_LIBRARIES})

# sweep/: parameter sweeps over cases run as worker processes, locally, over MPI ranks or as Slurm
# job-array tasks. MPI (Debian's libopenmpi-dev) is optional and lives in sweep/mpi_runner.cpp
# alone; without it sweep/mpi_runner_none.cpp says so when a sweep is started under mpirun.
option(BUOYSCOPE_WITH_MPI "Distribute sweeps over MPI ranks (on when MPI is found)" ON)
set(BUOYSCOPE_HAVE_MPI OFF)
if(BUOYSCOPE_WITH_MPI)
  find_package(MPI COMPONENTS C QUIET)
  if(MPI_C_FOUND)
    set(BUOYSCOPE_HAVE_MPI ON)
  else()
    message(STATUS "MPI not found: `mpirun ... buoyscope sweep` is off (install libopenmpi-dev)")
  endif()
endif()
set(BUOYSCOPE_HAVE_MPI ${BUOYSCOPE_HAVE_MPI} PARENT_SCOPE)
file(GLOB sweep_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sweep/*.cpp)
if(BUOYSCOPE_HAVE_MPI)
  list(FILTER sweep_srcs EXCLUDE REGEX "/mpi_runner_none\\.cpp$")
else()
  list(FILTER sweep_srcs EXCLUDE REGEX "/mpi_runner\\.cpp$")
endif()
add_library(buoyscope_sweep STATIC ${sweep_srcs})
add_library(buoyscope::sweep ALIAS buoyscope_sweep)
target_include_directories(buoyscope_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(buoyscope_sweep PUBLIC buoyscope_run
                      PRIVATE tomlplusplus::tomlplusplus buoyscope_warnings)
if(BUOYSCOPE_HAVE_MPI)
  # The C API only (mpi.h would pull in the deprecated C++ bindings).
  target_link_libraries(buoyscope_sweep PRIVATE MPI::MPI_C)
  target_compile_definitions(buoyscope_sweep PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
endif()

# Optional layers: each folder with a CMakeLists.txt of its own.
foreach(layer session render capture explorer script)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
