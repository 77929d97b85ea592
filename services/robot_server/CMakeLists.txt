# robot_server: the TMC200 hardware service.
# omni_robot_server_logic: the DDS-free logic (validation, allocation, kinematics, pacing,
#   odometry/status messages) and its settings; headers "robot_server/<file>.hpp".
# omni_robot_server_board: the MotorBoard adapter over hw/tmc200's driver.
add_library(omni_robot_server_logic STATIC
  drive_pipeline.cpp
  robot_server.cpp
  robot_server_settings.cpp
)
target_include_directories(omni_robot_server_logic PUBLIC "${PROJECT_SOURCE_DIR}/services")
target_link_libraries(omni_robot_server_logic PUBLIC omni_frame omni_msgs omni_core_kinematics omni_core_geometry)
omni_warnings(omni_robot_server_logic)

add_library(omni_robot_server_board STATIC tmc200_board.cpp)
target_link_libraries(omni_robot_server_board PUBLIC omni_robot_server_logic omni_tmc200)
omni_warnings(omni_robot_server_board)

add_executable(robot_server main.cpp)
target_link_libraries(robot_server PRIVATE omni_robot_server_board omni_service)
omni_warnings(robot_server)
