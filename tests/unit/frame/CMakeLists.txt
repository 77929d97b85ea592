omni_test(test_frame
  SOURCES
    test_config.cpp
    test_example_config.cpp
    test_cli.cpp
    test_logging.cpp
    test_health_stats.cpp
    test_clock.cpp
  LIBS omni_frame
  LABELS unit)
# The example config in deploy/config is checked against the keys it documents.
target_compile_definitions(test_frame PRIVATE OMNI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
