omni_test(test_eval SOURCES test_path_metrics.cpp LIBS omni_eval LABELS unit)
