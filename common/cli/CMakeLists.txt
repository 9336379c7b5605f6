# Range checks for CLI11 options that speak in words, shared by the `lamas`
# command and the role services.
lamas_add_library(NAME cli_checks
  SRCS range_checks.cpp
  DEPS lamas::core CLI11::CLI11)
