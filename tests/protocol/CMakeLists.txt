# The protocol core in one process (label unit): wire layout, role machines.
lamas_add_test(NAME protocol_test
  SRCS shard_view_test.cpp machines_test.cpp store_counters_test.cpp resume_replay_test.cpp partition_test.cpp
       step_rules_test.cpp fold_test.cpp
  DEPS lamas::protocol lamas::games lamas_dds_test_support)
