omni_core_module(geometry SOURCES pose2.cpp)
