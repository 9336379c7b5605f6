lamas_add_library(NAME experiments
  SRCS json_writer.cpp resource_usage.cpp progress.cpp algorithms.cpp train_runner.cpp
       train_outputs.cpp policy_io.cpp
  DEPS lamas::algorithms lamas::baselines lamas::eval lamas::games)
add_subdirectory(reproduce)
