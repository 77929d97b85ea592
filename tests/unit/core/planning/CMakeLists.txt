omni_test(test_core_planning
  SOURCES test_field_map.cpp test_potential_field.cpp test_grid_planner.cpp
  LIBS omni_core_planning
  LABELS unit)
