add_subdirectory(unit)
if(OMNI_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
