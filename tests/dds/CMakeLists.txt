# DDS layer tests (label dds). Each test process picks its own domain id from
# its pid (support.hpp), so parallel runs do not talk to each other.
add_library(lamas_dds_test_support STATIC support.cpp wire_samples.cpp)
lamas_target_defaults(lamas_dds_test_support)
target_link_libraries(lamas_dds_test_support PUBLIC lamas::dds lamas::protocol)

add_executable(dds_test_peer dds_test_peer.cpp)
lamas_target_defaults(dds_test_peer)
target_link_libraries(dds_test_peer PRIVATE lamas_dds_test_support)

lamas_add_test(NAME dds_test
  SRCS participant_test.cpp qos_test.cpp keyed_topics_test.cpp durability_test.cpp
       waitset_loop_test.cpp loopback_profile_test.cpp shm_cleanup_test.cpp
       two_process_test.cpp profiles_test.cpp fresh_identity_test.cpp
       zombie_shm_test.cpp lossy_transport_test.cpp socket_buffers_test.cpp batch_type_test.cpp
       shard_datagram_test.cpp
  DEPS lamas_dds_test_support lamas_test_support
  LABELS dds)
add_dependencies(dds_test dds_test_peer)
target_compile_definitions(dds_test PRIVATE
  LAMAS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LAMAS_DDS_TEST_PEER="$<TARGET_FILE:dds_test_peer>")

# Raw DDS figures between two processes (not a test; run by hand).
add_executable(lamas-dds-bench raw_dds_bench.cpp)
lamas_target_defaults(lamas-dds-bench)
target_link_libraries(lamas-dds-bench PRIVATE lamas_dds_test_support CLI11::CLI11)
