# Recovery of the networked system with the real executables (label recovery):
# supervisor restarts, store checkpoints and resume, referee resume, missing
# agents, refused checkpoints. Each test process picks its own DDS domain.
lamas_add_test(NAME recovery_test
  SRCS recovery_test.cpp launch_resume_test.cpp recovery_support.cpp
  DEPS lamas::net lamas::persistence lamas::games lamas::test_support lamas_dds_test_support
  LABELS recovery)
add_dependencies(recovery_test lamas lamas-store lamas-referee lamas-agent lamas-walker)
target_compile_definitions(recovery_test PRIVATE
  LAMAS_BIN="$<TARGET_FILE:lamas>"
  LAMAS_BIN_DIR="$<TARGET_FILE_DIR:lamas-store>")
