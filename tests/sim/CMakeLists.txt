# The simulator (issue 9), in one process on simulated time (label sim; the
# fast ones also unit).
lamas_add_test(NAME sim_network_test
  SRCS network_test.cpp sim_disk_test.cpp topic_qos_test.cpp
  DEPS lamas::sim lamas::dds
  LABELS "sim;unit")
lamas_add_test(NAME sim_topology_test
  SRCS simulation_test.cpp scenarios_test.cpp planted_defects_test.cpp partition_test.cpp
  DEPS lamas::sim lamas::games
  LABELS "sim")
