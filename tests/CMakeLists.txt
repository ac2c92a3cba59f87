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
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${area} AND NOT area STREQUAL "layers")
    file(GLOB area_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp)
    if(area_sources)
      add_executable(test_${area} ${area_sources} $<TARGET_OBJECTS:sliverkit_test_main>)
      target_include_directories(test_${area} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
      target_link_libraries(test_${area} PRIVATE sliverkit_core Catch2::Catch2 rapidcheck
                            CGAL::CGAL)
      catch_discover_tests(test_${area} TEST_PREFIX "${area}: ")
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
