omni_test(test_core_nmpc
  SOURCES test_derivatives.cpp test_terminal_conditions.cpp test_prediction.cpp
          test_closed_loop.cpp test_fallback.cpp
  LIBS omni_core_nmpc omni_core_dribbling
  LABELS unit)
