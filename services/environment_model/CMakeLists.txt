# environment_model: own pose by odometry, ball tracking, obstacles → world/model.
add_library(omni_environment_model_logic STATIC
  odometry_integrator.cpp
  ball_model.cpp
  environment_model.cpp
  environment_model_config.cpp
)
target_include_directories(omni_environment_model_logic PUBLIC "${PROJECT_SOURCE_DIR}/services")
target_link_libraries(omni_environment_model_logic
  PUBLIC omni_feature_checks omni_frame omni_core_filters omni_core_geometry)
omni_warnings(omni_environment_model_logic)

add_executable(environment_model main.cpp)
target_link_libraries(environment_model PRIVATE omni_environment_model_logic omni_service)
omni_warnings(environment_model)
