omni_core_module(paths SOURCES path.cpp line_circle.cpp DEPS geometry)
