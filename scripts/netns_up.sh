#!/usr/bin/env bash
# Creates a private multi-host network for the networked tests: hosts
# <prefix>-h0 .. <prefix>-h<N-1>, each with eth0 = 10.77.0.<i+1>/24 and lo up,
# joined by veth pairs to a bridge that lives in its own namespace
# <prefix>-sw, so nothing is added to the root namespace and traffic never
# leaves these namespaces. Undo with scripts/netns_down.sh <prefix>.
# Usage: scripts/netns_up.sh <prefix> [hosts=4]      (needs root)
set -euo pipefail
prefix=${1:?usage: netns_up.sh <prefix> [hosts]}
hosts=${2:-4}
sw="$prefix-sw"
ip netns add "$sw"
ip -n "$sw" link add br0 type bridge
ip -n "$sw" link set br0 up
for ((i = 0; i < hosts; ++i)); do
  host="$prefix-h$i"
  ip netns add "$host"
  ip link add name "v$i" netns "$sw" type veth peer name eth0 netns "$host"
  ip -n "$sw" link set "v$i" master br0
  ip -n "$sw" link set "v$i" up
  ip -n "$host" addr add "10.77.0.$((i + 1))/24" dev eth0
  ip -n "$host" link set eth0 up
  ip -n "$host" link set lo up
done
