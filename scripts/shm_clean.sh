#!/usr/bin/env bash
# Removes the Fast DDS shared-memory files (/dev/shm/fastrtps_* and their
# sem.fastrtps_* mutexes) that no running process has mapped. Fast DDS 2.9.1
# leaves its port files behind even after a clean exit, and segments behind after
# kill -9; every test domain id makes new ones, so a test run would otherwise
# accumulate hundreds. With a file argument, only files newer than it are touched
# (scripts/test.sh passes a stamp taken before the suite), so other users' files
# are left alone.
# Usage: scripts/shm_clean.sh [NEWER_THAN_FILE]
set -euo pipefail
newer=()
[[ $# -ge 1 ]] && newer=(-newer "$1")
mapped=$(cat /proc/[0-9]*/maps 2>/dev/null | grep -o '/dev/shm/[^ ]*' | sort -u || true)
removed=0
while IFS= read -r -d '' f; do
  grep -qxF "$f" <<<"$mapped" && continue
  rm -f -- "$f" && removed=$((removed + 1))
done < <(find /dev/shm -maxdepth 1 -type f \( -name 'fastrtps_*' -o -name 'sem.fastrtps_*' \) "${newer[@]}" -print0)
echo "shm_clean: removed $removed unused Fast DDS files from /dev/shm" >&2
