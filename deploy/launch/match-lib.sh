# The pieces every launcher of a simulated match shares (deploy/launch/sim-match.sh
# on one host, deploy/launch/multihost-match.sh across network namespaces):
# source it, then
#   match_logs_dir                         the logs folder (PETREL_LOGS or a new one)
#   match_game_seconds GAME                the game script's length in whole seconds
#   match_game GAME                        a script or a half's length: match_referee_args, match_game_s
#   match_start_referee LAUNCHER BIN LOGS [petrel-referee options]
#                                          the automatic referee: match_referee_port, _pid
#   match_wait_referee                     its exit (a second after END_GAME, with its summary)
#   match_start_bridges BIN LOGS HOST:PORT ROBOTS CYAN_LAUNCHER MAGENTA_LAUNCHER [options]
#                                          the teams' bridges to the box
#   match_opponent_nets ROOT OPPONENT      magenta's nets (ours or baseline): match_magenta_nets
#   match_start_robots BIN PER_TEAM LOGS [petrel-robot options]
#                                          (magenta with --nets match_magenta_nets, if set)
#   match_wait_ready LOGS COUNT            until COUNT robots follow the world's clock
#   match_wait_robots                      every robot's exit; 1 if one failed
#   match_end WORLD_PID LOGS               the robots', then the referee's exit, the world stopped
#   match_report LOGS PER_TEAM [options]   deploy/launch/match_report.py
#   match_stop_all                         ends every process started (for a trap)
# A launcher runs each robot through the function named by match_robot_launcher
# (TEAM ROBOT COMMAND...; it must exec COMMAND, so that the pid match_pids keeps
# is the robot's): match_robot_here by default.
# shellcheck shell=bash

match_lib_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
match_pids=()         # every process started: match_stop_all ends them
match_robots=()       # the robots' pids, in start order
match_robot_names=()  # their TEAM-ROBOT, in the same order
match_robot_launcher=match_robot_here
match_ready=0    # match_wait_ready: how many robots were ready
match_ready_s=0  # and how long it took

# The folder for every log of the match: $PETREL_LOGS (made if missing) or a
# new temporary one.
match_logs_dir() {
  if [ -n "${PETREL_LOGS:-}" ]; then
    mkdir -p "$PETREL_LOGS" && echo "$PETREL_LOGS"
  else
    mktemp -d -t petrel-match.XXXXXX
  fi
}

# The game's length: its last command's time, rounded up to the next second.
match_game_seconds() {  # GAME
  awk '!/^#/ && NF { t = $1 } END { print int(t) + 1 }' "$1"
}

# GAME is the length of a half in seconds (the automatic referee, two halves)
# or a referee script (petrel-referee --script plays it as a box operator
# would: the given set pieces, nobody keeps score). Sets match_referee_args
# (petrel-referee's options for it), match_game_what (a few words) and
# match_game_s (about how long the game lasts); returns 2 with a sentence for
# anything else.
match_game() {  # GAME
  if [ -f "$1" ]; then
    match_referee_args=(--script "$1")
    match_game_what="the referee script $(basename "$1")"
    match_game_s=$(match_game_seconds "$1")
  elif [[ "$1" =~ ^[0-9]+$ ]] && [ "$1" -gt 0 ]; then
    match_referee_args=(--half-s "$1" --half-time-s 5)
    match_game_what="the automatic referee, two halves of $1 s"
    match_game_s=$((2 * $1 + 30))  # two halves, the half time and the kick-offs' set-ups
  else
    echo "match: GAME '$1' is neither a referee script nor a half's length in seconds" >&2
    return 2
  fi
}

# Runs COMMAND here (a launcher: exec, so the pid is the program's).
match_run_here() { exec "$@"; }

# Starts the referee box (petrel-referee, docs/referee.md) on the game
# match_game set, through LAUNCHER (a function that execs its arguments, e.g.
# on another host); it kicks off once the world is up and one bridge has
# connected; logs to LOGS/referee.jsonl and .log. Waits for it to listen and
# sets match_referee_port and match_referee_pid; returns 1 if it did not start.
match_start_referee() {  # LAUNCHER BIN LOGS [more petrel-referee options]
  local launcher=$1 bin=$2 logs=$3
  shift 3
  "$launcher" "$bin/petrel-referee" "${match_referee_args[@]}" \
    --wait-clients 1 --wait-s 300 "$@" > "$logs/referee.jsonl" 2> "$logs/referee.log" &
  match_referee_pid=$!
  match_pids+=("$match_referee_pid")
  match_referee_port=
  for _ in $(seq 1 100); do
    match_referee_port=$(sed -n 's/.*"event":"listening".*"port":\([0-9]*\).*/\1/p' \
      "$logs/referee.jsonl" 2> /dev/null)
    [ -n "$match_referee_port" ] && return 0
    kill -0 "$match_referee_pid" 2> /dev/null || break
    sleep 0.1
  done
  echo "match: petrel-referee did not start: $(tail -3 "$logs/referee.log")" >&2
  return 1
}

match_wait_referee() {
  [ -z "${match_referee_pid:-}" ] || wait "$match_referee_pid"
}

# The teams' bridges to the box at HOST:PORT, as at a tournament, each through
# its launcher (its team's base station): cyan's puts the box's commands onto
# the bus (both teams share the domain) and uplinks cyan's world state, once
# ROBOTS referee readers matched its writer (no robot misses the first
# commands); magenta's only uplinks (--no-relay: nothing is published twice).
# The referee kicks off at its first client: magenta's bridge joins after
# cyan's connected. Logs: LOGS/refbox.jsonl and refbox-magenta.jsonl (.log).
match_start_bridges() {  # BIN LOGS HOST:PORT ROBOTS CYAN_LAUNCHER MAGENTA_LAUNCHER [options]
  local bin=$1 logs=$2 box=$3 robots=$4 cyan=$5 magenta=$6
  shift 6
  "$cyan" "$bin/petrel-refbox" --bridge "$box" --wait-for "$robots" --wait-s 60 \
    --uplink-team cyan "$@" > "$logs/refbox.jsonl" 2> "$logs/refbox.log" &
  match_pids+=("$!")
  for _ in $(seq 1 900); do
    grep -q '"event":"connected"' "$logs/refbox.jsonl" 2> /dev/null && break
    sleep 0.1
  done
  "$magenta" "$bin/petrel-refbox" --bridge "$box" --uplink-team magenta --no-relay "$@" \
    > "$logs/refbox-magenta.jsonl" 2> "$logs/refbox-magenta.log" &
  match_pids+=("$!")
}

match_robot_here() {  # TEAM ROBOT COMMAND...: the robot on this host
  shift 2
  exec "$@"
}

match_stop_all() {
  local p
  for p in "${match_pids[@]}"; do kill "$p" 2>/dev/null || true; done
}

# The nets magenta plays with: OPPONENT ours (the team's, petrel-robot's
# default) or baseline (ROOT/cortex/nets/baseline, docs/baseline.md). Sets
# match_magenta_nets (empty for ours); returns 2 with a sentence for anything else.
match_magenta_nets=
match_opponent_nets() {  # ROOT OPPONENT
  case "$2" in
    ours) match_magenta_nets= ;;
    baseline) match_magenta_nets="$1/cortex/nets/baseline" ;;
    *)
      echo "match: opponent '$2' is neither ours nor baseline" >&2
      return 2
      ;;
  esac
}

# Starts one petrel-robot --sim per robot simworld places (--print-start-poses),
# each at its start pose, logging to LOGS/TEAM-ROBOT.jsonl (stdout) and .log.
# match_world_args: the world's options that place the robots (default
# --per-team PER_TEAM; e.g. --robots 8 --start-poses FILE); only the teams in
# match_playing_teams get processes (the others' bodies stand where they are).
# match_formation_args: when the world places the robots elsewhere than their
# kick-off formation, the world's options of the formation (e.g. --robots 5):
# each robot gets its formation pose as --start-pose and where it stands as
# --placed-at.
match_world_args=()
match_formation_args=()
match_playing_teams="cyan magenta"
# More petrel-robot options for cyan's robots alone (our team; e.g.
# --pass-choice short), set by the launcher before match_start_robots.
match_cyan_robot_args=()
match_start_robots() {  # BIN PER_TEAM LOGS [more petrel-robot options]
  local bin=$1 per_team=$2 logs=$3 team robot pose placed
  shift 3
  local world=("${match_world_args[@]}")
  [ ${#world[@]} -gt 0 ] || world=(--per-team "$per_team")
  local formation=("${match_formation_args[@]}")
  [ ${#formation[@]} -gt 0 ] || formation=("${world[@]}")
  while read -r team robot pose placed; do
    [[ " $match_playing_teams " == *" $team "* ]] || continue
    local where=() nets=()
    [ "$placed" = "$pose" ] || where=(--placed-at "$placed")
    # magenta on match_magenta_nets when set (match_opponent_nets).
    [ "$team" != magenta ] || [ -z "$match_magenta_nets" ] || nets=(--nets "$match_magenta_nets")
    [ "$team" != cyan ] || nets+=("${match_cyan_robot_args[@]}")
    "$match_robot_launcher" "$team" "$robot" "$bin/petrel-robot" --sim --team "$team" \
      --robot "$robot" --start-pose "$pose" "${where[@]}" --team-size "$per_team" \
      --goalkeeper 0 --report 5 "${nets[@]}" "$@" > "$logs/$team-$robot.jsonl" \
      2> "$logs/$team-$robot.log" &
    match_pids+=("$!")
    match_robots+=("$!")
    match_robot_names+=("$team-$robot")
  done < <(python3 -c '
import json, sys
def poses(path):
    return {(d["team"], d["robot"]): ",".join("%.4f" % v for v in d["pose"])
            for d in map(json.loads, open(path))}
formation, placed = poses(sys.argv[1]), poses(sys.argv[2])
for (team, robot), pose in placed.items():
    print(team, robot, formation.get((team, robot), pose), pose)' \
    <("$bin/simworld" "${formation[@]}" --print-start-poses) \
    <("$bin/simworld" "${world[@]}" --print-start-poses))
}

# Waits (at most 60 s) until COUNT robots have written a status line: they
# follow the world's clock. Sets match_ready (how many did) and match_ready_s
# (seconds since this shell started the wait's clock, match_clock_start), and
# writes both to LOGS/ready.json.
match_clock_start() { match_t0=$(date +%s.%N); }
match_wait_ready() {  # LOGS COUNT
  local logs=$1 count=$2 f
  [ -n "${match_t0:-}" ] || match_clock_start
  for _ in $(seq 1 120); do
    match_ready=0
    for f in "$logs"/cyan-*.jsonl "$logs"/magenta-*.jsonl; do
      grep -q '"event":"status"' "$f" 2>/dev/null && match_ready=$((match_ready + 1))
    done
    [ "$match_ready" -ge "$count" ] && break
    sleep 0.5
  done
  match_ready_s=$(awk -v a="$match_t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
  echo "{\"ready\": $match_ready, \"of\": $count, \"ready_s\": $match_ready_s}" > "$logs/ready.json"
}

# Waits for every robot; returns 1 (and names them) if any exited non-zero.
match_wait_robots() {
  local i rc status=0
  for i in "${!match_robots[@]}"; do
    rc=0
    wait "${match_robots[$i]}" || rc=$?
    if [ $rc -ne 0 ]; then
      echo "match: robot ${match_robot_names[$i]} failed (exit status $rc)"
      status=1
    fi
  done
  return $status
}

# The end of a match: every robot's exit, then the referee's (a second after
# END_GAME, with its summary), then the world is stopped (SIGTERM: its summary).
# Exits 1, naming LOGS, if a robot or the referee failed.
match_end() {  # WORLD_PID LOGS
  local status=0
  match_wait_robots || status=1
  match_wait_referee || status=1
  kill -TERM "$1" 2> /dev/null || true
  wait "$1" || true
  [ $status -eq 0 ] || { echo "match: a robot or the referee failed (see $2)"; exit 1; }
}

match_report() {  # LOGS PER_TEAM [match_report.py options]
  python3 "$match_lib_dir/match_report.py" "$@"
}
