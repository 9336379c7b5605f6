# Multi-process tests of the networked system (label net): they start the real
# lamas-* executables and `lamas launch` on loopback, each test process on a
# DDS domain of its own (tests/dds/support.hpp).
add_library(lamas_net_test_support STATIC net_support.cpp)
lamas_target_defaults(lamas_net_test_support)
target_link_libraries(lamas_net_test_support PUBLIC lamas::net lamas::test_support lamas_dds_test_support
  GTest::gtest)
target_compile_definitions(lamas_net_test_support PRIVATE LAMAS_BIN_DIR="$<TARGET_FILE_DIR:lamas>")

lamas_add_test(NAME net_test
  SRCS lockstep_parity_test.cpp refusal_test.cpp compose_test.cpp run_isolation_test.cpp
       netns_test.cpp async_quality_test.cpp metrics_test.cpp hop_trace_test.cpp
  DEPS lamas_net_test_support lamas::games
  LABELS net)
target_compile_definitions(net_test PRIVATE LAMAS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(net_test lamas lamas-store lamas-referee lamas-agent lamas-walker)
