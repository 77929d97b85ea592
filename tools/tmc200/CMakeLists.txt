# The TMC200 bench tool (omni-tmc200) and the standalone board emulator (omni-tmc200-emulator).
add_library(omni_tmc200_bench STATIC bench.cpp)
target_include_directories(omni_tmc200_bench PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(omni_tmc200_bench PUBLIC omni_tmc200 nlohmann_json::nlohmann_json)
omni_warnings(omni_tmc200_bench)

add_executable(omni-tmc200 main.cpp)
target_link_libraries(omni-tmc200 PRIVATE omni_tmc200_bench CLI11::CLI11)
omni_warnings(omni-tmc200)

add_executable(omni-tmc200-emulator emulator_main.cpp)
target_link_libraries(omni-tmc200-emulator PRIVATE omni_tmc200_emulator CLI11::CLI11)
omni_warnings(omni-tmc200-emulator)
