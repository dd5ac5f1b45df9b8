#!/usr/bin/env bash
# The main demo: a simulated match. simworld (MuJoCo) serves every robot's
# devices over DDS; each robot is its own petrel-robot --sim process (atlas on
# the simulated devices, the team's Petri nets deciding, the team bus between
# teammates). The automatic referee (petrel-referee) watches the world and
# referees, as an MSL RefBox on TCP; the bridges (petrel-refbox --bridge)
# connect to it as at a tournament: one puts its commands on the bus, each
# uplinks its team's world state (MSLWMD). All on
# one DDS domain on this host. At the end: the score and what every robot did.
#   deploy/launch/sim-match.sh [BUILD_DIR] [DOMAIN] [PER_TEAM] [GAME]
# GAME: the length of a half in sim seconds (default 50; two halves), or a
# referee script (e.g. deploy/games/sim-match.txt) the box plays instead of
# refereeing (petrel-referee --script: given set pieces; nobody keeps score).
# Environment: PETREL_TRANSPORT (default shm: every process is on this host,
# and Fast DDS 2.9 would send each sample a second time over UDP with
# "loopback"), PETREL_SENSOR_HZ (default 50: odometry and the clock at the
# robots' control rate, one sample per tick), PETREL_SIMWORLD_ARGS (more
# simworld options). docs/measurements-robot.md says what each costs.
# PETREL_RTF (default 0: as fast as the machine allows) paces the world to that
# many sim seconds per second at most; PETREL_LOCKSTEP (default 1) has the world
# step on only when every robot is done with the clock's tick (simworld
# --lockstep, docs/sim.md), so robots keep 50 ticks per sim second at any pace;
# PETREL_LOCKSTEP_SLACK (default 0.02: the world steps the next period while
# the robots tick) how far the world may run ahead of them.
# PETREL_OPPONENT (default ours): magenta's nets, ours (cortex/nets/team) or
# baseline (cortex/nets/baseline: every field player runs to the ball and
# shoots, docs/baseline.md). PETREL_REFEREE_ARGS: more petrel-referee options
# (e.g. --first-kickoff magenta). PETREL_CYAN_ROBOT_ARGS: more petrel-robot
# options for cyan's robots (our team), e.g. "--pass-choice short".
# PETREL_RECORD=FILE.mcap records the whole match (petrel-record, every topic;
# docs/recording.md) and says how to watch it afterwards. PETREL_LOGS=DIR keeps
# the logs there (default: a new temporary folder).
set -euo pipefail
build=${1:-build/release}
domain=${2:-${PETREL_DOMAIN:-0}}
per_team=${3:-5}
here=$(cd "$(dirname "$0")/../.." && pwd)
game=${4:-50}
bin="$build/bin"
# shellcheck source=deploy/launch/match-lib.sh
source "$here/deploy/launch/match-lib.sh"
logs=$(match_logs_dir)
trap match_stop_all EXIT

# Secured (PETREL_SECURITY=DIR, docs/security.md): UDP on loopback, since
# Fast DDS 2.9.1's security over shared memory alone leaves pairs unauthenticated.
if [ -n "${PETREL_SECURITY:-}" ]; then
  export PETREL_TRANSPORT=${PETREL_TRANSPORT:-udp-loopback}
else
  export PETREL_TRANSPORT=${PETREL_TRANSPORT:-shm}
fi
sensor_hz=${PETREL_SENSOR_HZ:-50}
pacing=(--rtf "${PETREL_RTF:-0}")
[ "${PETREL_LOCKSTEP:-1}" = 0 ] || pacing+=(--lockstep --lockstep-slack "${PETREL_LOCKSTEP_SLACK:-0.02}")

match_game "$game" || exit 2
opponent=${PETREL_OPPONENT:-ours}
match_opponent_nets "$here" "$opponent" || exit 2
game_s=$match_game_s
referee=$match_game_what
echo "match: cyan vs magenta ($opponent), $per_team robots each, about ${game_s} s, $referee, domain $domain (logs in $logs)"
recorder=
if [ -n "${PETREL_RECORD:-}" ]; then
  # Before the world: the recording holds the match from its first sample.
  "$bin/petrel-record" --domain "$domain" --transport "$PETREL_TRANSPORT" --out "$PETREL_RECORD" \
    --progress 30 > "$logs/record.jsonl" 2> "$logs/record.log" &
  recorder=$!
  match_pids+=("$recorder")
  for _ in $(seq 1 100); do grep -q '"event":"ready"' "$logs/record.jsonl" 2>/dev/null && break; sleep 0.1; done
fi
match_clock_start
# --seconds only bounds a match whose robots never end it: in lockstep the
# world's clock runs at several times real time before the box's first
# command (the bridges wait for every reader), so no tight budget.
"$bin/simworld" --per-team "$per_team" --camera synthetic "${pacing[@]}" \
  --transport "$PETREL_TRANSPORT" --sensor-hz "$sensor_hz" ${PETREL_SIMWORLD_ARGS:-} \
  --seconds $((game_s + 600)) --domain "$domain" > "$logs/simworld.jsonl" 2> "$logs/simworld.log" &
world=$!
match_pids+=("$world")
# The referee box listens at once (any free port); it kicks off when the
# world is up and the bridge has connected.
match_start_referee match_run_here "$bin" "$logs" --domain "$domain" \
  --transport "$PETREL_TRANSPORT" --listen 0 --bind 127.0.0.1 ${PETREL_REFEREE_ARGS:-} || exit 1

read -r -a match_cyan_robot_args <<< "${PETREL_CYAN_ROBOT_ARGS:-}"
match_start_robots "$bin" "$per_team" "$logs" --domain "$domain"

# The referee starts when every robot follows the world's clock.
match_wait_ready "$logs" $((2 * per_team))
echo "match: $match_ready robots ready in $match_ready_s s; kick-off"
# The teams' bridges to the box, as at a tournament (match-lib.sh).
# The recorder reads the referee topic too: the bridge waits for every robot
# and it.
readers=$((2 * per_team))
[ -z "$recorder" ] || readers=$((readers + 1))
match_start_bridges "$bin" "$logs" "127.0.0.1:$match_referee_port" "$readers" \
  match_run_here match_run_here --domain "$domain" --transport "$PETREL_TRANSPORT"

match_end "$world" "$logs"

report=0
match_report "$logs" "$per_team" || report=$?

if [ -n "$recorder" ]; then
  kill -INT "$recorder" 2>/dev/null || true
  wait "$recorder" || true
  if grep -q '"event":"closed"' "$logs/record.jsonl"; then
    file=$(cd "$(dirname "$PETREL_RECORD")" && pwd)/$(basename "$PETREL_RECORD")
    echo
    echo "recorded: $file ($(du -h "$file" | cut -f1); every topic of the match)"
    echo "  what it holds:    $bin/petrel-record --info $file"
    echo "  watch it:         $bin/petrel-view --mcap $file --port 8080, then open http://localhost:8080"
    echo "  replay it on DDS: $bin/petrel-replay $file --domain $domain --transport $PETREL_TRANSPORT"
    echo "  Foxglove:         open the file (omgidl schemas: every topic decodes); docs/recording.md"
  else
    echo "match: the recorder did not close its file (see $logs/record.log)"
  fi
fi
exit $report
