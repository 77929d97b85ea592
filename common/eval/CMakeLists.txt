# Evaluation helpers shared by the experiment tools (metrics, percentiles). No Eigen, no I/O.
add_library(omni_eval STATIC path_metrics.cpp)
target_include_directories(omni_eval PUBLIC "${PROJECT_SOURCE_DIR}/common")
omni_warnings(omni_eval)
