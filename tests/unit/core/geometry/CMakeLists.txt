omni_test(test_core_geometry SOURCES test_pose2.cpp LIBS omni_core_geometry LABELS unit)
