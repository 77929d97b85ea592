omni_test(test_image_processor
  SOURCES test_feature_checks.cpp test_image_processor.cpp
  LIBS omni_image_processor_logic
  LABELS unit)
# The example config in deploy/config is checked against the real schema.
target_compile_definitions(test_image_processor PRIVATE OMNI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
