# omni-refbox's logic (tools/refbox): team table, message format, card hold-back, worldstate
# check, script language, arbiter-call mapping, the box's behaviour, and the TCP server on
# loopback sockets.
omni_test(test_refbox
  SOURCES
    test_team_table.cpp
    test_message_format.cpp
    test_card_hold_back.cpp
    test_worldstate_validator.cpp
    test_script_parser.cpp
    test_arbiter_mapping.cpp
    test_refbox.cpp
    test_tcp_server.cpp
  LIBS omni_refbox_tool
  LABELS unit)
target_compile_definitions(test_refbox PRIVATE
  OMNI_REFBOX_TEAMS_FILE="${PROJECT_SOURCE_DIR}/tools/refbox/msl_teams.json")
