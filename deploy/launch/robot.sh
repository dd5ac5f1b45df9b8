#!/usr/bin/env bash
# One robot of a team on its own computer (a robot's laptop on the team's Wi-Fi):
# its robot file names the team, the number, the bus and the devices.
#   deploy/launch/robot.sh deploy/robots/cyan-3.yaml [more petrel-robot options]
# Environment:
#   PETREL_BIN   where the executables are (default: build/release/bin)
set -euo pipefail
config=${1:?"a robot file, e.g. deploy/robots/cyan-3.yaml (docs/deploy.md)"}
shift
bin=${PETREL_BIN:-build/release/bin}
exec "$bin/petrel-robot" --config "$config" "$@"
