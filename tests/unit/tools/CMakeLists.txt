omni_test(test_sim_demo SOURCES test_closed_loop_sim.cpp LIBS omni_sim_demo_logic LABELS unit)
