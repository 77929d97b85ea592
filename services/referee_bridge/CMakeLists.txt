# referee_bridge: one per team, the TCP client of the MSL RefBox → referee/state (team domain).
# omni_referee_bridge_logic: the DDS-free logic (framing, parsing, game state, worldstate JSON,
#   TCP client, settings); headers "referee_bridge/<file>.hpp".
find_package(nlohmann_json REQUIRED)

# The protocol as pure code (standard library + nlohmann-json only): tests/fuzz compiles these
# with clang++ for the libFuzzer target fuzz_refbox_parser.
set(OMNI_REFBOX_PARSER_SOURCES
  "${CMAKE_CURRENT_SOURCE_DIR}/refbox_command.cpp"
  "${CMAKE_CURRENT_SOURCE_DIR}/frame_assembler.cpp"
  "${CMAKE_CURRENT_SOURCE_DIR}/command_parser.cpp"
  "${CMAKE_CURRENT_SOURCE_DIR}/legacy_decoder.cpp"
  "${CMAKE_CURRENT_SOURCE_DIR}/game_state.cpp"
  CACHE INTERNAL "Pure RefBox protocol sources (for the fuzzer)")

add_library(omni_referee_bridge_logic STATIC
  ${OMNI_REFBOX_PARSER_SOURCES}
  referee_state.cpp
  worldstate.cpp
  backoff.cpp
  refbox_client.cpp
  referee_bridge.cpp
  referee_bridge_settings.cpp
)
target_include_directories(omni_referee_bridge_logic PUBLIC "${PROJECT_SOURCE_DIR}/services")
target_link_libraries(omni_referee_bridge_logic
  PUBLIC omni_frame omni_msgs nlohmann_json::nlohmann_json
  PRIVATE omni_comm_server_logic)
omni_warnings(omni_referee_bridge_logic)

add_executable(referee_bridge main.cpp)
target_link_libraries(referee_bridge PRIVATE omni_referee_bridge_logic omni_service)
omni_warnings(referee_bridge)
