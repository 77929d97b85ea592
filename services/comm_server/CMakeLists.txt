# comm_server: the bridge between the robot domain and the team domain.
# omni_comm_server_logic: the DDS-free logic (rate limiting, echo filter, validation, traffic)
#   and its settings; headers "comm_server/<file>.hpp".
add_library(omni_comm_server_logic STATIC
  team_checks.cpp
  comm_server.cpp
  comm_server_settings.cpp
)
target_include_directories(omni_comm_server_logic PUBLIC "${PROJECT_SOURCE_DIR}/services")
target_link_libraries(omni_comm_server_logic PUBLIC omni_frame omni_msgs)
omni_warnings(omni_comm_server_logic)

add_executable(comm_server main.cpp)
target_link_libraries(comm_server PRIVATE omni_comm_server_logic omni_service)
omni_warnings(comm_server)
