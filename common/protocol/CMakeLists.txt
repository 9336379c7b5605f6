# The protocol core (design section 2, issue 9): the networked roles as state
# machines with no DDS in them (role.hpp), the run on the wire and the rules
# every role shares. Driven by the DDS adapters of common/net in production and
# by common/sim in the simulator. The IDL-generated message types are its
# messages; nothing of Fast DDS's DDS layer is included here.
lamas_add_library(NAME protocol
  SRCS run_spec.cpp partition_map.cpp shard_view.cpp table_replica.cpp step_rules.cpp store_core.cpp assignment.cpp
       referee_report.cpp run_position.cpp resume_replay.cpp role.cpp spec_gate.cpp
       referee_machine.cpp store_machine.cpp agent_machine.cpp walker_machine.cpp
  DEPS lamas::idl lamas::experiments lamas::games lamas::algorithms lamas::persistence)
