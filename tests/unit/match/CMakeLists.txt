omni_test(test_match SOURCES test_match_plan.cpp test_match_stats.cpp test_process_group.cpp test_domain_lock.cpp
  LIBS omni_match_logic LABELS unit)
