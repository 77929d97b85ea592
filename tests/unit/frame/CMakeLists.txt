omni_test(test_frame
  SOURCES
    test_config.cpp
    test_cli.cpp
    test_logging.cpp
    test_health_stats.cpp
    test_clock.cpp
  LIBS omni_frame
  LABELS unit)
