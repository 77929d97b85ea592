# omni-tmc200 (bench tool) against omni-tmc200-emulator: two processes on a real pty.
find_package(nlohmann_json REQUIRED)
omni_test(test_tmc200_tools
  SOURCES test_tmc200_tools.cpp
  LIBS nlohmann_json::nlohmann_json
  LABELS integration
  TIMEOUT 60)
target_compile_definitions(test_tmc200_tools PRIVATE
  OMNI_TMC200_TOOL="$<TARGET_FILE:omni-tmc200>"
  OMNI_TMC200_EMULATOR="$<TARGET_FILE:omni-tmc200-emulator>")
add_dependencies(test_tmc200_tools omni-tmc200 omni-tmc200-emulator)
