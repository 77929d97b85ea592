omni_test(test_referee_bridge
  SOURCES
    test_frame_assembler.cpp
    test_command_parser.cpp
    test_legacy_decoder.cpp
    test_game_state.cpp
    test_referee_bridge.cpp
    test_worldstate.cpp
    test_refbox_client.cpp
  LIBS omni_referee_bridge_logic
  LABELS unit)
# The example config in deploy/config is read as the service reads it; MSLWMD-schema.json is
# the RefBox's worldstate schema (shared/reference/refbox, unchanged).
target_compile_definitions(test_referee_bridge PRIVATE OMNI_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  OMNI_REFBOX_SCHEMA="${CMAKE_CURRENT_SOURCE_DIR}/MSLWMD-schema.json")
