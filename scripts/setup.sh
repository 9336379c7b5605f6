#!/usr/bin/env bash
# Installs what lamas needs (Debian packages only; idempotent, and quick when
# everything is present), then configures and builds into build/.
# Usage: scripts/setup.sh            (Release build)
#        LAMAS_BUILD_DIR=dir LAMAS_CMAKE_ARGS="-DLAMAS_SANITIZE=ON" scripts/setup.sh
#        LAMAS_SETUP_PACKAGES_ONLY=1 scripts/setup.sh   (packages only: deploy/Dockerfile)
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake pkg-config
  libeigen3-dev libprotobuf-dev protobuf-compiler libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  cyclonedds-dev cyclonedds-tools
  python3 python3-matplotlib
  prometheus-cpp-dev curl
  docker-compose iproute2 openssl procps
)
scripts/install_missing.sh setup "${packages[@]}"
[[ -z ${LAMAS_SETUP_PACKAGES_ONLY:-} ]] || exit 0

build_dir=${LAMAS_BUILD_DIR:-build}
# shellcheck disable=SC2086
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release ${LAMAS_CMAKE_ARGS:-} >/dev/null
cmake --build "$build_dir" -j"${LAMAS_JOBS:-2}"
