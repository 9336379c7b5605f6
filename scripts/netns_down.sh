#!/usr/bin/env bash
# Deletes every namespace scripts/netns_up.sh made for <prefix> (their veth
# pairs and the bridge go with them). Safe to run twice or after a partial
# netns_up.sh. The caller ends the processes inside first.
# Usage: scripts/netns_down.sh <prefix>
set -uo pipefail
prefix=${1:?usage: netns_down.sh <prefix>}
for ns in $(ip netns list | awk '{print $1}' | grep -E "^${prefix}-(sw|h[0-9]+)$"); do
  ip netns delete "$ns"
done
