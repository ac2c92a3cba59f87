# SPDX-License-Identifier: MIT
# Fuzz targets for the kit's readers and parsers (issue 18, deliverable 2; README.md here).
# One target per input format: fuzz_<name> from fuzz_<name>.cpp, defining
# LLVMFuzzerTestOneInput.  Two modes:
#  - SLIVERKIT_FUZZ=ON with clang (a separate tree, scripts/fuzz.sh): real libFuzzer binaries,
#    the library compiled with -fsanitize=fuzzer-no-link,address,undefined;
#  - otherwise (the normal build): each target linked with replay_main.cpp, and one ctest
#    entry "fuzz: <name> corpus replay" running it on every committed corpus input and
#    every committed crasher (corpus/<name>/, crashers/<name>/).
option(SLIVERKIT_FUZZ "Build libFuzzer binaries of tests/fuzz (clang only; a separate build tree)" OFF)

set(SLIVERKIT_FUZZ_TARGETS xyz pts weights rational surface_off surface_ply surface_stl surface_obj
                           sigma0_csv paper_tables)

if(SLIVERKIT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SLIVERKIT_FUZZ=ON needs clang (CXX=clang++): libFuzzer is part of clang")
  endif()
  # The library, every floor, instrumented for coverage and sanitized; whatever links a floor
  # (the fuzz targets, and the command or tests if built here) links the sanitizer runtimes.
  set(fuzz_sanitize address,undefined)
  foreach(floor ${SLIVERKIT_FLOORS})
    if(TARGET sliverkit_${floor})
      get_target_property(kind sliverkit_${floor} TYPE)
      if(NOT kind STREQUAL "INTERFACE_LIBRARY")
        target_compile_options(sliverkit_${floor} PRIVATE -fsanitize=fuzzer-no-link,${fuzz_sanitize}
                               -fno-sanitize-recover=all -fno-omit-frame-pointer)
      endif()
      target_link_options(sliverkit_${floor} INTERFACE -fsanitize=${fuzz_sanitize})
    endif()
  endforeach()
endif()

foreach(name ${SLIVERKIT_FUZZ_TARGETS})
  if(SLIVERKIT_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,${fuzz_sanitize}
                           -fno-sanitize-recover=all -fno-omit-frame-pointer)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,${fuzz_sanitize})
  else()
    add_executable(fuzz_${name} fuzz_${name}.cpp replay_main.cpp)
    add_test(NAME "fuzz: ${name} corpus replay"
             COMMAND fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                     ${CMAKE_CURRENT_SOURCE_DIR}/crashers/${name})
    set_tests_properties("fuzz: ${name} corpus replay" PROPERTIES TIMEOUT 120)
  endif()
  target_include_directories(fuzz_${name} PRIVATE ${SLIVERKIT_FLOOR_ROOT}/studies ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(fuzz_${name} PRIVATE sliverkit_core CGAL::CGAL)
  target_compile_definitions(fuzz_${name} PRIVATE SLIVERKIT_FUZZ_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
endforeach()
add_custom_target(sliverkit_fuzz_targets)
foreach(name ${SLIVERKIT_FUZZ_TARGETS})
  add_dependencies(sliverkit_fuzz_targets fuzz_${name})
endforeach()
