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
