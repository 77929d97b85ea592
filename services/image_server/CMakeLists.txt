# image_server: the camera boundary (today the simulator's camera, --sim).
add_library(omni_image_server_logic STATIC image_server.cpp image_server_config.cpp)
target_include_directories(omni_image_server_logic PUBLIC "${PROJECT_SOURCE_DIR}/services")
target_link_libraries(omni_image_server_logic PUBLIC omni_feature_checks omni_frame)
omni_warnings(omni_image_server_logic)

add_executable(image_server main.cpp)
target_link_libraries(image_server PRIVATE omni_image_server_logic omni_service)
omni_warnings(image_server)
