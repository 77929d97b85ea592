# arbiter: the simulated human referee of a simulated match (field domain).
# omni_arbiter_logic: the DDS-free rules (arbiter.hpp) and the config keys; headers
#   "arbiter/<file>.hpp". It uses field_sim's field geometry (field_sim/field_config.hpp).
add_library(omni_arbiter_logic STATIC
  arbiter_config.cpp
  field_rules.cpp
  truth_checks.cpp
  match_stats.cpp
  violation_watch.cpp
  arbiter.cpp
)
target_include_directories(omni_arbiter_logic PUBLIC "${PROJECT_SOURCE_DIR}/services")
target_link_libraries(omni_arbiter_logic PUBLIC omni_field_sim_logic omni_frame omni_msgs)
omni_warnings(omni_arbiter_logic)

add_executable(arbiter main.cpp)
target_link_libraries(arbiter PRIVATE omni_arbiter_logic omni_service)
omni_warnings(arbiter)
