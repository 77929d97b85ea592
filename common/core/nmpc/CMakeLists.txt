# NMPC path following (thesis ch. 5, 7.4) solved with Ipopt. Ipopt is linked PRIVATE and its
# headers are included only by ipopt_adapter.* and nmpc_controller.cpp (pimpl): users of the
# controller include only Eigen.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

omni_core_module(nmpc
  SOURCES nmpc_params.cpp exact_discretization.cpp local_path.cpp nmpc_problem.cpp
          ipopt_adapter.cpp nmpc_controller.cpp solve_time_stats.cpp nmpc_follower.cpp
  DEPS geometry kinematics paths control dribbling)
target_link_libraries(omni_core_nmpc PRIVATE PkgConfig::IPOPT)
