#!/usr/bin/env bash
# What DDS Security costs a robot's CPU: the same simulated match
# (deploy/launch/sim-match.sh: simworld, PER_TEAM petrel-robot --sim per team,
# petrel-refbox) played in the clear and with every process secured
# (PETREL_SECURITY, a PKI made here by deploy/security/make-pki.sh), RUNS times
# each, alternating so both see the same machine. A robot's CPU is its own
# getrusage over its wall time (its summary line), averaged over the robots.
# Prints a line per match and one JSON line; docs/measurements.md has numbers.
#
#   bench/security/robot_cpu.sh [BUILD_DIR] [PER_TEAM] [GAME_S] [RUNS]
# Domain 158 (bench range 150-159). Transport: PETREL_TRANSPORT, default
# udp-loopback for both (sim-match.sh's default shm does not authenticate
# reliably in Fast DDS 2.9.1: docs/security.md, Limits).
set -euo pipefail
build=${1:-build/release}
per_team=${2:-3}
game_s=${3:-40}
runs=${4:-2}
here=$(cd "$(dirname "$0")/../.." && pwd)
export PETREL_TRANSPORT=${PETREL_TRANSPORT:-udp-loopback}
work=$(mktemp -d -t petrel-security-cpu.XXXXXX)
trap 'rm -rf "$work"' EXIT

"$here/deploy/security/make-pki.sh" --out "$work/pki" --robots "0-$((per_team - 1))" > /dev/null
# Kick-off at 3 s, play to GAME_S - 2, then the end.
printf '0.0 WELCOME\n0.5 STOP\n1.0 KICKOFF cyan\n3.0 START\n%s STOP\n%s END_GAME\n' \
  "$((game_s - 2))" "$((game_s - 1))" > "$work/game.txt"

results=()
for run in $(seq 1 "$runs"); do
  for mode in clear secured; do
    log="$work/$mode-$run.txt"
    # The match report's verdict on the play (did anyone get the ball) is not
    # this benchmark's business; a robot without a summary is.
    status=0
    if [ "$mode" = secured ]; then
      PETREL_SECURITY="$work/pki" "$here/deploy/launch/sim-match.sh" "$build" 158 "$per_team" \
        "$work/game.txt" > "$log" 2>&1 || status=$?
    else
      env -u PETREL_SECURITY "$here/deploy/launch/sim-match.sh" "$build" 158 "$per_team" \
        "$work/game.txt" > "$log" 2>&1 || status=$?
    fi
    if grep -q "no summary\|a robot failed" "$log"; then
      cat "$log"
      echo "robot_cpu: the $mode match $run failed (exit $status)" >&2
      exit 1
    fi
    robot=$(sed -n 's/^match: a robot process used \([0-9.]*\) % of a core on average (max \([0-9.]*\) %).*/\1 \2/p' "$log")
    world=$(sed -n 's/^match: simworld used \([0-9.]*\) % of a core.*/\1/p' "$log")
    read -r mean max <<< "$robot"
    verdict=$(grep '^match: \(every robot\|FAILED\)' "$log" | tail -1)
    wrong=$(grep -m1 'WRONG' "$log" | sed 's/^ *//' || true)
    [ -z "$wrong" ] || verdict="$verdict: $wrong"
    echo "run $run $mode: a robot used $mean % of a core on average (max $max %), simworld $world % ($verdict)"
    results+=("{\"run\":$run,\"mode\":\"$mode\",\"robot_cpu_percent\":$mean,\"robot_cpu_max_percent\":$max,\"simworld_cpu_percent\":$world}")
  done
done
(
  IFS=,
  echo "{\"security_robot_cpu\":{\"per_team\":$per_team,\"game_s\":$game_s,\"matches\":[${results[*]}]}}"
)
