# omni-refbox: the MSL RefBox 2.x test peer (README.md). The box's behaviour, the message
# format, the hold-back of cards, the worldstate check, the script language and the arbiter-call
# mapping are a library, tested in tests/unit/refbox; main.cpp only wires them.
set(OMNI_REFBOX_TEAMS_SOURCE "${CMAKE_CURRENT_SOURCE_DIR}/msl_teams.json")

add_library(omni_refbox_tool STATIC
  refbox_commands.cpp
  team_table.cpp
  message_format.cpp
  card_hold_back.cpp
  worldstate_validator.cpp
  script_parser.cpp
  arbiter_mapping.cpp
  refbox.cpp
  tcp_server.cpp
  call_inbox.cpp
  refbox_app.cpp
)
target_include_directories(omni_refbox_tool PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(omni_refbox_tool PUBLIC omni_msgs omni_frame nlohmann_json::nlohmann_json)
target_compile_definitions(omni_refbox_tool PRIVATE
  OMNI_REFBOX_SOURCE_TEAMS="${OMNI_REFBOX_TEAMS_SOURCE}")
omni_warnings(omni_refbox_tool)

add_executable(omni-refbox main.cpp)
target_link_libraries(omni-refbox PRIVATE omni_refbox_tool omni_dds CLI11::CLI11)
omni_warnings(omni-refbox)

# The team table next to the binary (build tree) and in share/omniteam/refbox (installed).
configure_file("${OMNI_REFBOX_TEAMS_SOURCE}" "${CMAKE_BINARY_DIR}/bin/msl_teams.json" COPYONLY)
install(FILES "${OMNI_REFBOX_TEAMS_SOURCE}" DESTINATION share/omniteam/refbox)
