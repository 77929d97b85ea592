# Glue shared by every service's main(): the service frame bound to DDS (health reports).
add_library(omni_service STATIC health_publisher.cpp service_loop.cpp)
target_include_directories(omni_service PUBLIC "${PROJECT_SOURCE_DIR}/common")
target_link_libraries(omni_service PUBLIC omni_frame omni_dds)
omni_warnings(omni_service)
