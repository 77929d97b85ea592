# Fuzz tests (ctest label "fuzz"). The main build uses g++; libFuzzer needs clang, so each
# target is compiled by invoking clang++ directly on pure sources that depend only on the
# standard library. Without clang++ the fuzz tests are not registered.
#
# Duration: OMNI_FUZZ_SECONDS (cache, default 60) or the environment variable of the same
# name at test time, e.g. `OMNI_FUZZ_SECONDS=5 ctest -L fuzz`.

find_program(OMNI_CLANGXX NAMES clang++-14 clang++)
set(OMNI_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz test runs")

if(NOT OMNI_CLANGXX)
  message(STATUS "clang++ not found: fuzz tests are not built")
  return()
endif()

set(fuzzer "${CMAKE_BINARY_DIR}/tests/fuzz_tmc200_parser")
set(codec_dir "${PROJECT_SOURCE_DIR}/hw/tmc200")
set(fuzz_flags -std=c++20 -g -O1 -Wall -Wextra -Wpedantic -Werror
    -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_custom_command(
  OUTPUT "${fuzzer}"
  COMMAND "${OMNI_CLANGXX}" ${fuzz_flags} "-I${PROJECT_SOURCE_DIR}/hw"
          "${CMAKE_CURRENT_SOURCE_DIR}/fuzz_tmc200_parser.cpp" ${OMNI_TMC200_CODEC_SOURCES}
          -o "${fuzzer}"
  DEPENDS fuzz_tmc200_parser.cpp ${OMNI_TMC200_CODEC_SOURCES} "${codec_dir}/codec.hpp"
          "${codec_dir}/line_assembler.hpp"
  COMMENT "Building the TMC200 parser fuzzer with clang++ (libFuzzer, ASan, UBSan)"
  VERBATIM)
add_custom_target(fuzz_tmc200_parser ALL DEPENDS "${fuzzer}")

add_test(NAME fuzz_tmc200_parser
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh" "${fuzzer}"
          "${CMAKE_CURRENT_SOURCE_DIR}/corpus/tmc200" "${OMNI_FUZZ_SECONDS}"
          "${CMAKE_CURRENT_BINARY_DIR}/fuzz_tmc200_parser")
math(EXPR fuzz_timeout "${OMNI_FUZZ_SECONDS} + 120")
set_tests_properties(fuzz_tmc200_parser PROPERTIES LABELS fuzz TIMEOUT ${fuzz_timeout})
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/fuzz_refbox_parser.cmake")
  include("${CMAKE_CURRENT_SOURCE_DIR}/fuzz_refbox_parser.cmake")
endif()
