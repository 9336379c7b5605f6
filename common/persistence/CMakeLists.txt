# Crash-safe persistence (design section 4): the store's checkpoint format,
# its atomic writer and validating loader, and the checkpoint schedule.
lamas_add_library(NAME persistence
  SRCS file_io.cpp atomic_file.cpp episode_log.cpp step_log.cpp checkpoint.cpp checkpoint_table.cpp checkpoint_schedule.cpp
  DEPS lamas::automata lamas::proto lamas::core)
