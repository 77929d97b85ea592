add_library(omni_sim_demo_logic STATIC closed_loop_sim.cpp)
target_include_directories(omni_sim_demo_logic PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(omni_sim_demo_logic PUBLIC omni_core_control omni_core_kinematics omni_eval)
omni_warnings(omni_sim_demo_logic)

add_executable(omni-sim-demo main.cpp)
target_link_libraries(omni-sim-demo PRIVATE omni_sim_demo_logic CLI11::CLI11 nlohmann_json::nlohmann_json)
omni_warnings(omni-sim-demo)
