# Simulations as real processes: named process groups, field_sim and robot stacks on one block of
# DDS domains. Used by omni-experiment, omni-match, the stack and match tests and the benchmark.
# The per-robot process list is deploy/robot_processes, the file deploy/robot.sh reads.
set(omni_robot_processes_file "${PROJECT_SOURCE_DIR}/deploy/robot_processes")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${omni_robot_processes_file}")
file(STRINGS "${omni_robot_processes_file}" omni_robot_processes REGEX "^[a-z_]+$")
list(JOIN omni_robot_processes "," omni_robot_processes_csv)

add_library(omni_launch STATIC process_group.cpp stack_launcher.cpp domain_lock.cpp)
target_include_directories(omni_launch PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(omni_launch PRIVATE OMNI_ROBOT_PROCESSES="${omni_robot_processes_csv}")
target_link_libraries(omni_launch PUBLIC omni_core_geometry omni_process PRIVATE omni_dds)
omni_warnings(omni_launch)
