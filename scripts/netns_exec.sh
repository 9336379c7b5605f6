#!/usr/bin/env bash
# Runs a command on one host of scripts/netns_up.sh's network as if it were a
# machine of its own: in the host's network namespace, with /dev/shm bound to
# <shm dir> (one directory per host, so Fast DDS shared memory joins only the
# processes of that host and its files die with the directory). The command
# replaces this script (same pid), so it can be signalled directly.
# Usage: scripts/netns_exec.sh <prefix> <host index> <shm dir> <command> [args...]
set -euo pipefail
prefix=$1 host=$2 shm=$3
shift 3
mkdir -p "$shm"
# `ip netns exec` gives the command a mount namespace of its own, so the bind
# mount stays private to it.
exec ip netns exec "$prefix-h$host" sh -c 'mount --bind "$0" /dev/shm && exec "$@"' "$shm" "$@"
