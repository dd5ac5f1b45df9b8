#!/usr/bin/env bash
# A short 3 v 3 across hosts (deploy/launch/multihost-match.sh): the world, the
# referee's base station, each team's base station (its Discovery Server) and
# each robot in its own network namespace, 10 % of every packet dropped both
# ways on every host link. The box (petrel-referee --script, on the referee's
# host) plays a game with two free kicks per team, so both teams have passes
# to commit to, through the bridge on cyan's base station. Passes when every robot played the game to its end
# (exit status 0, a summary that saw END_GAME, its whole team heard) and both
# teams established at least one commitment (the match report's checks).
# Skips (77) without root or without fast-discovery-server.
#   tests/deploy/multihost-match-test.sh BUILD_DIR LOGS_DIR
set -euo pipefail
build=${1:?build directory}
logs=${2:?logs directory}
here=$(cd "$(dirname "$0")/../.." && pwd)
if [ "$(id -u)" -ne 0 ]; then
  echo "SKIP: the multi-host match needs root (network namespaces, nftables)"
  exit 77
fi
if ! command -v fast-discovery-server > /dev/null; then
  echo "SKIP: fast-discovery-server is missing (fastdds-tools, scripts/install-deps.sh)"
  exit 77
fi
rm -rf "$logs"
# Domain 137 (tests/support/include/petrel/testing/domains.h); namespaces of
# our own, named after this process.
rc=0
PETREL_LOGS=$logs PETREL_DOMAIN=137 PETREL_NETNS="mht$(($$ % 100000))" PETREL_MIN_COMMITMENTS=1 \
  "$here/deploy/launch/multihost-match.sh" "$build" 3 10 \
  "$here/tests/deploy/games/multihost-match.txt" || rc=$?
if [ $rc -ne 0 ]; then
  echo "FAILED: multihost-match.sh exited $rc (logs in $logs)"
  exit 1
fi
echo "PASSED (logs in $logs)"
