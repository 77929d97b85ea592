# field_sim: the field simulator's logic (pure, deterministic, seeded; no DDS, no I/O).
# Headers are included as "field_sim/<file>.hpp". main.cpp (the DDS binding) is not part of
# this library.
add_library(omni_field_sim_logic STATIC
  drive_command.cpp
  field_config.cpp
  noise.cpp
  collisions.cpp
  field_layout.cpp
  obstacles.cpp
  robot_plant.cpp
  motor_plant.cpp
  identified_plant.cpp
  ball.cpp
  robot_front.cpp
  vision_sensor.cpp
  wheel_feedback.cpp
  lockstep_gate.cpp
  field_simulation.cpp
  field_simulation_physics.cpp
)
target_include_directories(omni_field_sim_logic PUBLIC "${PROJECT_SOURCE_DIR}/services")
target_link_libraries(omni_field_sim_logic PUBLIC omni_core_kinematics omni_core_geometry)
omni_warnings(omni_field_sim_logic)

# The process: the logic above bound to the emulated boards and the field domain.
add_library(omni_field_sim_node STATIC board_bridge.cpp field_sim_settings.cpp sim_messages.cpp sim_control.cpp)
target_link_libraries(omni_field_sim_node PUBLIC omni_field_sim_logic omni_tmc200_emulator omni_tmc200 omni_frame omni_msgs)
omni_warnings(omni_field_sim_node)

add_executable(field_sim main.cpp)
target_link_libraries(field_sim PRIVATE omni_field_sim_node omni_service)
omni_warnings(field_sim)
