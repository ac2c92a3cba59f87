# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.20)
project(sliverkit VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Exactness contract (DESIGN.md): geometry is compiled with strict IEEE semantics.
# -frounding-math keeps the compiler from folding across rounding-mode changes
# (interval arithmetic), -ffp-contract=off forbids fused multiply-add contraction.
# Never -ffast-math.
add_compile_options(-frounding-math -ffp-contract=off -Wall -Wextra)

# The sanitized tree (issue 18): scripts/bootstrap.sh --sanitized configures a second build
# directory with -DSLIVERKIT_SANITIZE=ON (AddressSanitizer + UndefinedBehaviorSanitizer, -O1 -g,
# no recovery, so any finding ends the test with a non-zero exit); the main tree's ctest runs
# its unit-test executables (tests/CMakeLists.txt, SLIVERKIT_SANITIZED_DIR).
option(SLIVERKIT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(SLIVERKIT_SANITIZE)
  set(sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(-O1 -g ${sanitize_flags})
  add_link_options(${sanitize_flags})
endif()

find_package(CGAL REQUIRED)
find_package(Boost REQUIRED)
find_package(PkgConfig REQUIRED)
find_path(GMP_INCLUDE_DIR gmpxx.h REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
find_library(GMPXX_LIBRARY gmpxx REQUIRED)
find_path(MPFR_INCLUDE_DIR mpfr.h REQUIRED)
find_library(MPFR_LIBRARY mpfr REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

# The git revision, regenerated at every build into generated/sliverkit_revision.h (included
# only by the few files that print it).
set(SLIVERKIT_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
add_custom_target(sliverkit_revision
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${SLIVERKIT_GENERATED_DIR}/sliverkit_revision.h
          -P ${CMAKE_SOURCE_DIR}/cmake/git_revision.cmake
  BYPRODUCTS ${SLIVERKIT_GENERATED_DIR}/sliverkit_revision.h)

# ---- the library: one static library per floor (src/<floor>/*.cpp), lowest floor first ----
# A floor may include its own headers and those of the floors below it, never those above:
# the build enforces it.  Each floor's target gets one include root,
# ${CMAKE_BINARY_DIR}/floors/<floor>/, holding a symbolic link to src/<f> for itself and every
# lower floor f only (the sources include "f/name.hpp"), so an upward #include names a file
# that does not exist on that target's include path and fails to compile.  The test
# "layers: upward_include" (tests/layers/) keeps this checked.  src/README.md draws the floors.
set(SLIVERKIT_FLOORS resources geometry constants pointsets triangulation quality io exudation bounded claims studies cli)
set(SLIVERKIT_FLOOR_ROOT ${CMAKE_BINARY_DIR}/floors)
file(REMOVE_RECURSE ${SLIVERKIT_FLOOR_ROOT})  # laid anew: no stale link survives a reordering
set(below "")
foreach(floor ${SLIVERKIT_FLOORS})
  list(APPEND below ${floor})
  file(MAKE_DIRECTORY ${SLIVERKIT_FLOOR_ROOT}/${floor})
  foreach(f ${below})
    file(CREATE_LINK ${CMAKE_SOURCE_DIR}/src/${f} ${SLIVERKIT_FLOOR_ROOT}/${floor}/${f} SYMBOLIC)
  endforeach()
endforeach()

set(previous "")
foreach(floor ${SLIVERKIT_FLOORS})
  if(floor STREQUAL "cli")
    break()
  endif()
  file(GLOB floor_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${floor}/*.cpp)
  if(floor_sources)
    add_library(sliverkit_${floor} STATIC ${floor_sources})
    set(scope PUBLIC)
  else()  # a floor of headers only
    add_library(sliverkit_${floor} INTERFACE)
    set(scope INTERFACE)
  endif()
  target_include_directories(sliverkit_${floor} ${scope} ${SLIVERKIT_FLOOR_ROOT}/${floor})
  if(previous)
    target_link_libraries(sliverkit_${floor} ${scope} sliverkit_${previous})
  else()
    # The lowest floor carries the third-party libraries every floor may use.
    target_include_directories(sliverkit_${floor} SYSTEM PUBLIC ${GMP_INCLUDE_DIR} ${MPFR_INCLUDE_DIR})
    target_link_libraries(sliverkit_${floor} PUBLIC ${MPFR_LIBRARY} ${GMPXX_LIBRARY} ${GMP_LIBRARY}
                          nlohmann_json::nlohmann_json Boost::boost CGAL::CGAL)
  endif()
  set(previous ${floor})
endforeach()
# MPI (optional): `sliverkit sigma0` shards its runs across ranks; <mpi.h> only in
# src/studies/sigma0_mpi.cpp, so the studies floor links it.
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  target_link_libraries(sliverkit_studies PUBLIC MPI::MPI_CXX)
  set_source_files_properties(${CMAKE_SOURCE_DIR}/src/studies/sigma0_mpi.cpp PROPERTIES COMPILE_DEFINITIONS SLIVERKIT_HAVE_MPI=1)
else()
  message(STATUS "MPI not found: sliverkit sigma0 runs single-process (local jobs only); the MPI test is skipped")
endif()
# The whole library (every floor below the CLI), for the command, the tests and the benchmarks.
add_library(sliverkit_core INTERFACE)
target_link_libraries(sliverkit_core INTERFACE sliverkit_studies)
# CGAL's heavy headers stay in few translation units (src/triangulation/periodic_triangulation.cpp,
# src/bounded/surface.cpp (readers, Polygon_mesh_processing), src/bounded/remesh.cpp (isotropic
# remeshing, with experiments/make_datasets.cpp: src/bounded/remesh_features.hpp), src/bounded/delaunay.cpp,
# the test oracles, experiments/bench_cgal_exude.cpp); linking CGAL costs nothing elsewhere.
# The revision header: for the studies and the command that print it.
target_include_directories(sliverkit_studies PUBLIC ${SLIVERKIT_GENERATED_DIR})
add_dependencies(sliverkit_geometry sliverkit_revision)

# ---- the command (the top floor): every src/cli/cmd_*.cpp registers one subcommand ----
file(GLOB SLIVERKIT_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/*.cpp)
add_executable(sliverkit ${SLIVERKIT_CLI_SOURCES})
target_include_directories(sliverkit PRIVATE ${SLIVERKIT_FLOOR_ROOT}/cli)
target_link_libraries(sliverkit PRIVATE sliverkit_core CLI11::CLI11)

# ---- benchmarks (experiments/, never run by the tests) ----
file(GLOB SLIVERKIT_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/experiments/bench_*.cpp)
foreach(src ${SLIVERKIT_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE sliverkit_core CGAL::CGAL)
endforeach()

# ---- data sets (experiments/make_datasets.cpp, experiments/DATASETS.md; CGAL only) ----
add_executable(make_datasets ${CMAKE_SOURCE_DIR}/experiments/make_datasets.cpp)
target_link_libraries(make_datasets PRIVATE CGAL::CGAL)
target_include_directories(make_datasets PRIVATE ${SLIVERKIT_FLOOR_ROOT}/bounded)  # bounded/remesh_features.hpp

# ---- tests ----
enable_testing()
add_subdirectory(tests)
add_subdirectory(tests/fuzz)
