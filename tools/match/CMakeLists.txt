# omni-match: simulated matches as real processes (the match plan, launcher and result aggregation
# are a library the match tests use too).
add_library(omni_match_logic STATIC match_plan.cpp match_stats.cpp match_launcher.cpp)
target_include_directories(omni_match_logic PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(omni_match_logic PUBLIC omni_launch omni_eval omni_dds omni_msgs nlohmann_json::nlohmann_json)
omni_warnings(omni_match_logic)

add_executable(omni-match main.cpp)
target_link_libraries(omni-match PRIVATE omni_match_logic CLI11::CLI11)
omni_warnings(omni-match)
