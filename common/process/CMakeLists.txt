# Child processes for launchers, experiment tools and integration tests (POSIX spawn).
add_library(omni_process STATIC child_process.cpp)
target_include_directories(omni_process PUBLIC "${PROJECT_SOURCE_DIR}/common")
omni_warnings(omni_process)
