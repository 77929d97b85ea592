omni_test(test_core_paths
  SOURCES test_line_circle.cpp test_parametric_paths.cpp test_projection.cpp
          test_polyline_path.cpp test_waypoints_csv.cpp test_path_factory.cpp
  LIBS omni_core_paths
  LABELS unit)
