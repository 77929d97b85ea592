# image_processor: vision/features from the camera boundary. omni_feature_checks (the
# validation of feature samples) is shared with image_server and environment_model.
add_library(omni_feature_checks STATIC feature_checks.cpp)
target_include_directories(omni_feature_checks PUBLIC "${PROJECT_SOURCE_DIR}/services")
target_link_libraries(omni_feature_checks PUBLIC omni_msgs)
omni_warnings(omni_feature_checks)

add_library(omni_image_processor_logic STATIC image_processor.cpp image_processor_config.cpp)
target_link_libraries(omni_image_processor_logic PUBLIC omni_feature_checks omni_frame)
omni_warnings(omni_image_processor_logic)

add_executable(image_processor main.cpp)
target_link_libraries(image_processor PRIVATE omni_image_processor_logic omni_service)
omni_warnings(image_processor)
