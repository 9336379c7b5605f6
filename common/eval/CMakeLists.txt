lamas_add_library(NAME eval
  SRCS evaluation.cpp nash_path.cpp
  DEPS lamas::core lamas::games Eigen3::Eigen)
