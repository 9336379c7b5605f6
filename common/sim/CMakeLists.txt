# The deterministic simulator (issue 9): the whole networked topology in one
# process on simulated time, a seeded network honouring the topics' QoS, crashes,
# restarts and a simulated disk; no DDS. `lamas simulate` runs it.
lamas_add_library(NAME sim
  SRCS topic_qos.cpp network.cpp cluster.cpp trace.cpp sim_disk.cpp fault_counts.cpp fault_plan.cpp checks.cpp
       sim_roles.cpp role_factory.cpp simulation.cpp
  DEPS lamas::protocol)
