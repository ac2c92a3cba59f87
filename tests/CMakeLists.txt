# SPDX-License-Identifier: MIT
find_package(Catch2 REQUIRED)
find_package(rapidcheck REQUIRED)
include(Catch)

add_library(sliverkit_test_main OBJECT test_main.cpp)
target_link_libraries(sliverkit_test_main PUBLIC Catch2::Catch2)

# One test executable per area (tests/<area>/*.cpp), so the two cores build them in
# parallel and CGAL-heavy checks stay in their own translation units.
file(GLOB AREAS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area ${AREAS})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${area} AND NOT area STREQUAL "layers"
     AND NOT area STREQUAL "fuzz")
    file(GLOB area_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp)
    if(area_sources)
      add_executable(test_${area} ${area_sources} $<TARGET_OBJECTS:sliverkit_test_main>)
      target_include_directories(test_${area} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
      target_link_libraries(test_${area} PRIVATE sliverkit_core Catch2::Catch2 rapidcheck
                            CGAL::CGAL)
      catch_discover_tests(test_${area} TEST_PREFIX "${area}: ")
      list(APPEND SLIVERKIT_UNIT_TESTS test_${area})
    endif()
    file(GLOB area_scripts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.sh)
    if(area STREQUAL "support")  # sourced by the scripts, not a test itself
      set(area_scripts "")
    endif()
    foreach(script ${area_scripts})
      get_filename_component(sname ${script} NAME_WE)
      add_test(NAME "${area}: ${sname}" COMMAND bash ${script} $<TARGET_FILE:sliverkit>)
    endforeach()
  endif()
endforeach()

# Every unit-test executable, for the sanitized tree (scripts/bootstrap.sh --sanitized builds
# just this target there).
add_custom_target(sliverkit_unit_tests DEPENDS ${SLIVERKIT_UNIT_TESTS})

# The sanitized tree's unit tests (issue 18): when this tree is told where a
# -DSLIVERKIT_SANITIZE=ON tree is, each of its unit-test executables runs as one test here,
# so the README's test command runs them beside the rest at -j2.  ASan's leak checker is on;
# any finding exits non-zero (-fno-sanitize-recover=all) and fails the test.  Test cases
# tagged [heavy] (whole-study brute-force oracles and repeated pipelines, over 3 s each here and
# about ten times that sanitized; `test_<area> --list-tests "[heavy]"` lists them) run in this
# tree only, to keep the CI run under its hour on two cores.
set(SLIVERKIT_SANITIZED_DIR "" CACHE PATH "A build tree configured with -DSLIVERKIT_SANITIZE=ON whose unit tests this tree runs")
if(SLIVERKIT_SANITIZED_DIR)
  foreach(t ${SLIVERKIT_UNIT_TESTS})
    string(REGEX REPLACE "^test_" "" area ${t})
    add_test(NAME "sanitized: ${area}" COMMAND ${SLIVERKIT_SANITIZED_DIR}/tests/${t} "~[heavy]")
    set_tests_properties("sanitized: ${area}" PROPERTIES TIMEOUT 1500
      ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
  endforeach()
endif()

# MPI (optional, top-level find_package(MPI)): the launcher for tests/sigma0/test_sigma0_mpi.sh,
# which exits 77 (skipped) without it.
set_tests_properties("sigma0: test_sigma0_mpi" PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
                     ENVIRONMENT "SLIVERKIT_MPIEXEC=$<$<BOOL:${MPI_CXX_FOUND}>:${MPIEXEC_EXECUTABLE}>")

# The floors of src/ are enforced by the build (top-level CMakeLists.txt); this keeps the
# mechanism checked: upward includes fail to compile, lower ones do not.
string(REPLACE ";" " " floors_text "${SLIVERKIT_FLOORS}")
add_test(NAME "layers: upward_include"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layers/upward_include.sh ${CMAKE_CXX_COMPILER}
                 ${SLIVERKIT_FLOOR_ROOT} ${CMAKE_SOURCE_DIR}/src "${floors_text}")
