omni_core_module(planning
  SOURCES field_map.cpp cell_grid.cpp potential_field.cpp forbidden_zone.cpp grid_planner.cpp
          path_simplify.cpp
  DEPS geometry)
