# The RefBox protocol fuzzer (referee_bridge), included by CMakeLists.txt after its clang++
# check, built and run exactly as fuzz_tmc200_parser: clang++ directly on the pure protocol
# sources (standard library + header-only nlohmann-json), libFuzzer + ASan + UBSan, label fuzz,
# OMNI_FUZZ_SECONDS (default 60) through run_fuzzer.sh from the seed corpus corpus/refbox.

set(refbox_fuzzer "${CMAKE_BINARY_DIR}/tests/fuzz_refbox_parser")
set(refbox_dir "${PROJECT_SOURCE_DIR}/services/referee_bridge")
add_custom_command(
  OUTPUT "${refbox_fuzzer}"
  COMMAND "${OMNI_CLANGXX}" ${fuzz_flags} "-I${PROJECT_SOURCE_DIR}/services"
          "${CMAKE_CURRENT_SOURCE_DIR}/fuzz_refbox_parser.cpp" ${OMNI_REFBOX_PARSER_SOURCES}
          -o "${refbox_fuzzer}"
  DEPENDS fuzz_refbox_parser.cpp ${OMNI_REFBOX_PARSER_SOURCES} "${refbox_dir}/refbox_command.hpp"
          "${refbox_dir}/frame_assembler.hpp" "${refbox_dir}/command_parser.hpp"
          "${refbox_dir}/legacy_decoder.hpp" "${refbox_dir}/game_state.hpp"
  COMMENT "Building the RefBox parser fuzzer with clang++ (libFuzzer, ASan, UBSan)"
  VERBATIM)
add_custom_target(fuzz_refbox_parser ALL DEPENDS "${refbox_fuzzer}")

add_test(NAME fuzz_refbox_parser
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh" "${refbox_fuzzer}"
          "${CMAKE_CURRENT_SOURCE_DIR}/corpus/refbox" "${OMNI_FUZZ_SECONDS}"
          "${CMAKE_CURRENT_BINARY_DIR}/fuzz_refbox_parser")
math(EXPR refbox_fuzz_timeout "${OMNI_FUZZ_SECONDS} + 120")
set_tests_properties(fuzz_refbox_parser PROPERTIES LABELS fuzz TIMEOUT ${refbox_fuzz_timeout})
