# Helpers that give every project target the same warnings, include root and layout.

# Warnings for the project's own code (third-party headers come in as SYSTEM and stay quiet).
function(omni_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(OMNI_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# omni_core_module(NAME SOURCES a.cpp ... [DEPS other_module ...])
# One static library per common/core module (omni_core_NAME), so a test or a service links
# only the math it uses. Headers are included as "core/NAME/file.hpp".
function(omni_core_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS" ${ARGN})
  set(target omni_core_${name})
  add_library(${target} STATIC ${M_SOURCES})
  target_include_directories(${target} PUBLIC "${PROJECT_SOURCE_DIR}/common")
  target_link_libraries(${target} PUBLIC Eigen3::Eigen)
  foreach(dep IN LISTS M_DEPS)
    target_link_libraries(${target} PUBLIC omni_core_${dep})
  endforeach()
  omni_warnings(${target})
  set_property(GLOBAL APPEND PROPERTY OMNI_CORE_MODULES ${target})
endfunction()

# omni_test(NAME SOURCES ... LIBS ... LABELS unit|integration|fuzz ... [TIMEOUT S] [SERIAL])
# A GoogleTest executable; each TEST becomes a ctest test carrying the labels. SERIAL: its tests
# run alone (whole simulated matches, tens of processes each, must not share the 2 cores with
# another such test: their wall-clock guards would fire).
function(omni_test name)
  cmake_parse_arguments(T "SERIAL" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  set(serial FALSE)
  if(T_SERIAL)
    set(serial TRUE)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 120)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gmock GTest::gtest_main)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests")
  omni_warnings(${name})
  gtest_discover_tests(${name}
    DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT} RUN_SERIAL ${serial})
endfunction()

# omni_bench(NAME SOURCES ... LIBS ...): a Google Benchmark program in build/bench.
function(omni_bench name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_LIBS} benchmark::benchmark benchmark::benchmark_main)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bench")
  omni_warnings(${name})
endfunction()
