# omni_frame: the part of the service frame that needs no DDS: validated YAML configuration,
# the shared command line and runService(), per-process logging, health statistics and the
# realtime/lockstep clocks. Headers are included as "frame/<file>.hpp"; namespace omni::frame.

find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)

add_library(omni_frame STATIC
  config_text.cpp
  config_values.cpp
  config_spec.cpp
  config_schema.cpp
  config.cpp
  clock.cpp
  health_stats.cpp
  logging.cpp
  frame_keys.cpp
  cli.cpp
)
target_include_directories(omni_frame PUBLIC "${PROJECT_SOURCE_DIR}/common")
# spdlog and CLI11 are public: services log through spdlog and add their options with CLI11.
target_link_libraries(omni_frame PUBLIC spdlog::spdlog fmt::fmt CLI11::CLI11 PRIVATE yaml-cpp)
omni_warnings(omni_frame)
