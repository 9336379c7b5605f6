# The compose deployment in real containers (label containers): builds the
# image and runs deploy/docker-compose.yml with rootful podman
# (scripts/compose_test.sh). It needs root, installs packages and takes
# minutes, so it runs only when asked:
#   LAMAS_CONTAINER_TESTS=1 ctest --test-dir build -L containers
# Without LAMAS_CONTAINER_TESTS=1 it is reported as skipped.
add_test(NAME containers.compose
  COMMAND bash -c [=[
if [[ -z ${LAMAS_CONTAINER_TESTS:-} ]]; then
  echo "skipped: set LAMAS_CONTAINER_TESTS=1 to run scripts/compose_test.sh"
  exit 77
fi
exec "$0"]=] ${PROJECT_SOURCE_DIR}/scripts/compose_test.sh)
set_tests_properties(containers.compose PROPERTIES
  LABELS containers
  SKIP_RETURN_CODE 77
  RUN_SERIAL TRUE
  TIMEOUT 3600)
