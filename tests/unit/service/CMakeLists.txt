omni_test(test_service
  SOURCES test_health_message.cpp
  LIBS omni_service
  LABELS unit)
