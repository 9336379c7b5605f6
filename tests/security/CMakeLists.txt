# The secure DDS profile (issue 5, label security): keys made by
# scripts/make_certs.sh into a temporary directory per test process.
lamas_add_test(NAME security_test
  SRCS secure_run_test.cpp intruder_test.cpp security_support.cpp
  DEPS lamas_net_test_support
  LABELS security)
add_dependencies(security_test lamas-hostile lamas lamas-store lamas-referee lamas-agent lamas-walker)
target_compile_definitions(security_test PRIVATE
  LAMAS_MAKE_CERTS="${PROJECT_SOURCE_DIR}/scripts/make_certs.sh")
