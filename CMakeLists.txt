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

# ---- the library: one static library, sources by directory (src/<area>/*.cpp) ----
file(GLOB SLIVERKIT_LIB_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/src/geometry/*.cpp
     ${CMAKE_SOURCE_DIR}/src/constants/*.cpp
     ${CMAKE_SOURCE_DIR}/src/quality/*.cpp
     ${CMAKE_SOURCE_DIR}/src/claims/*.cpp
     ${CMAKE_SOURCE_DIR}/src/pointsets/*.cpp
     ${CMAKE_SOURCE_DIR}/src/exudation/*.cpp
     ${CMAKE_SOURCE_DIR}/src/triangulation/*.cpp
     ${CMAKE_SOURCE_DIR}/src/bounded/*.cpp
     ${CMAKE_SOURCE_DIR}/src/io/*.cpp)
add_library(sliverkit_core STATIC ${SLIVERKIT_LIB_SOURCES})
target_include_directories(sliverkit_core PUBLIC ${CMAKE_SOURCE_DIR}/src
                           ${GMP_INCLUDE_DIR} ${MPFR_INCLUDE_DIR})
# CGAL's heavy headers stay in few translation units (src/triangulation/periodic_triangulation.cpp,
# src/bounded/surface.cpp (readers, Polygon_mesh_processing), src/bounded/delaunay.cpp,
# the test oracles, experiments/bench_cgal_exude.cpp); linking CGAL costs nothing elsewhere.
target_link_libraries(sliverkit_core PUBLIC ${MPFR_LIBRARY} ${GMPXX_LIBRARY} ${GMP_LIBRARY}
                      nlohmann_json::nlohmann_json Boost::boost CGAL::CGAL)
target_include_directories(sliverkit_core PUBLIC ${SLIVERKIT_GENERATED_DIR})
add_dependencies(sliverkit_core sliverkit_revision)

# ---- the command: every src/cli/cmd_*.cpp registers one subcommand ----
file(GLOB SLIVERKIT_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/*.cpp)
add_executable(sliverkit ${SLIVERKIT_CLI_SOURCES})
target_link_libraries(sliverkit PRIVATE sliverkit_core CLI11::CLI11)
# MPI (optional): `sliverkit sigma0` shards its runs across ranks; <mpi.h> only in src/cli/sigma0_mpi.cpp.
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  target_link_libraries(sliverkit PRIVATE MPI::MPI_CXX)
  set_source_files_properties(${CMAKE_SOURCE_DIR}/src/cli/sigma0_mpi.cpp PROPERTIES COMPILE_DEFINITIONS SLIVERKIT_HAVE_MPI=1)
else()
  message(STATUS "MPI not found: sliverkit sigma0 runs single-process (local jobs only); the MPI test is skipped")
endif()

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

# ---- tests ----
enable_testing()
add_subdirectory(tests)
