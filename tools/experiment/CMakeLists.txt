add_library(omni_experiment_logic STATIC path_scorer.cpp)
target_include_directories(omni_experiment_logic PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(omni_experiment_logic PUBLIC omni_core_control omni_core_paths omni_eval omni_launch)
omni_warnings(omni_experiment_logic)

add_executable(omni-experiment main.cpp)
target_link_libraries(omni-experiment PRIVATE omni_experiment_logic omni_dds omni_msgs
                      CLI11::CLI11 nlohmann_json::nlohmann_json)
omni_warnings(omni-experiment)
