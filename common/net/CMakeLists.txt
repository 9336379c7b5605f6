# The networked services as libraries (design.md section 2): DDS-facing
# components whose game logic is common/algorithms. Added from
# services/CMakeLists.txt when LAMAS_WITH_DDS is on.
lamas_add_library(NAME net
  SRCS service.cpp net_node.cpp run_directory.cpp role_host.cpp automata_store.cpp referee.cpp
       real_agent.cpp dummy_walker.cpp process_group.cpp monitor_view.cpp nash_watch.cpp
       metrics_endpoint.cpp role_metrics.cpp
       hop_trace.cpp
  DEPS lamas::protocol lamas::dds lamas::experiments lamas::games lamas::algorithms lamas::persistence lamas::cli_checks CLI11::CLI11
       prometheus-cpp::pull prometheus-cpp::core)
