omni_core_module(paths
  SOURCES path.cpp line_circle.cpp parametric_path.cpp eight_path.cpp sinusoid_path.cpp
          polyline_path.cpp waypoints_csv.cpp path_factory.cpp
  DEPS geometry)
