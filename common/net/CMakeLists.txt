# The networked services as libraries (design.md section 2): DDS-facing
# components whose game logic is common/algorithms. Added from
# services/CMakeLists.txt when LAMAS_WITH_DDS is on.
lamas_add_library(NAME net
  SRCS run_spec.cpp table_replica.cpp step_rules.cpp store_core.cpp assignment.cpp
       service.cpp net_node.cpp automata_store.cpp referee.cpp referee_report.cpp
       real_agent.cpp dummy_walker.cpp process_group.cpp monitor_view.cpp run_position.cpp
  DEPS lamas::dds lamas::experiments lamas::games lamas::algorithms lamas::persistence CLI11::CLI11)
