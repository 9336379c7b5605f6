# The installed layout (label install): `cmake --install` into a temporary
# prefix, then the installed `lamas launch` from another directory.
lamas_add_test(NAME install_test
  SRCS install_test.cpp
  DEPS lamas::test_support lamas_dds_test_support
  LABELS install)
add_dependencies(install_test lamas lamas-store lamas-referee lamas-agent lamas-walker)
target_compile_definitions(install_test PRIVATE
  LAMAS_BUILD_DIR="${CMAKE_BINARY_DIR}"
  LAMAS_CMAKE_COMMAND="${CMAKE_COMMAND}")
