# The simulator (issue 9), in one process on simulated time (label sim; the
# fast ones also unit).
lamas_add_test(NAME sim_network_test
  SRCS network_test.cpp protocol_names_stub.cpp
  DEPS lamas::sim
  LABELS "sim;unit")
