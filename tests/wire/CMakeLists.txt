# Bad input on the wire (issue 5, label wire): lamas-hostile floods the
# automata store with every kind of bad reinforcement batch while an honest
# `lamas launch` run goes on.
add_library(lamas_wire_test_support STATIC bad_batches.cpp)
lamas_target_defaults(lamas_wire_test_support)
target_link_libraries(lamas_wire_test_support PUBLIC lamas::net)

add_executable(lamas-hostile hostile_participant.cpp)
lamas_target_defaults(lamas-hostile)
target_link_libraries(lamas-hostile PRIVATE lamas_wire_test_support lamas::experiments CLI11::CLI11)

lamas_add_test(NAME wire_test
  SRCS bad_input_test.cpp monitor_rejections_test.cpp monitor_view_test.cpp store_checks_test.cpp
  DEPS lamas_net_test_support lamas_wire_test_support lamas::games
  LABELS wire)
add_dependencies(wire_test lamas-hostile lamas lamas-store lamas-referee lamas-agent lamas-walker)
