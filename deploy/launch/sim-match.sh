#!/usr/bin/env bash
# The main demo: a simulated match. simworld (MuJoCo) serves every robot's
# devices over DDS; each robot is its own petrel-robot --sim process (atlas on
# the simulated devices, the team's Petri nets deciding, the team bus between
# teammates); the referee box plays deploy/games/sim-match.txt. All on one DDS
# domain on this host. At the end: the score and what every robot did.
#   deploy/launch/sim-match.sh [BUILD_DIR] [DOMAIN] [PER_TEAM] [GAME]
# Environment: PETREL_TRANSPORT (default shm: every process is on this host,
# and Fast DDS 2.9 would send each sample a second time over UDP with
# "loopback"), PETREL_SENSOR_HZ (default 50: odometry and the clock at the
# robots' control rate, one sample per tick), PETREL_SIMWORLD_ARGS (more
# simworld options). docs/measurements-robot.md says what each costs.
# PETREL_RECORD=FILE.mcap records the whole match (petrel-record, every topic;
# docs/recording.md) and says how to watch it afterwards.
set -euo pipefail
build=${1:-build/release}
domain=${2:-${PETREL_DOMAIN:-0}}
per_team=${3:-5}
here=$(cd "$(dirname "$0")/../.." && pwd)
game=${4:-$here/deploy/games/sim-match.txt}
bin="$build/bin"
logs=$(mktemp -d -t petrel-match.XXXXXX)
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; }
trap cleanup EXIT

export PETREL_TRANSPORT=${PETREL_TRANSPORT:-shm}
sensor_hz=${PETREL_SENSOR_HZ:-50}

game_s=$(awk '!/^#/ && NF { t = $1 } END { print int(t) + 1 }' "$game")
echo "match: cyan vs magenta, $per_team robots each, ${game_s} s, domain $domain (logs in $logs)"
recorder=
if [ -n "${PETREL_RECORD:-}" ]; then
  # Before the world: the recording holds the match from its first sample.
  "$bin/petrel-record" --domain "$domain" --transport "$PETREL_TRANSPORT" --out "$PETREL_RECORD" \
    --progress 30 > "$logs/record.jsonl" 2> "$logs/record.log" &
  recorder=$!
  pids+=($recorder)
  for _ in $(seq 1 100); do grep -q '"event":"ready"' "$logs/record.jsonl" 2>/dev/null && break; sleep 0.1; done
fi
"$bin/simworld" --per-team "$per_team" --camera synthetic --rtf 1 --goals \
  --transport "$PETREL_TRANSPORT" --sensor-hz "$sensor_hz" ${PETREL_SIMWORLD_ARGS:-} \
  --seconds $((game_s + 60)) --domain "$domain" > "$logs/simworld.jsonl" 2> "$logs/simworld.log" &
world=$!
pids+=($world)

robots=()
while read -r line; do
  read -r team robot pose < <(python3 -c 'import json,sys; d=json.loads(sys.argv[1]); print(d["team"], d["robot"], ",".join("%.4f" % v for v in d["pose"]))' "$line")
  "$bin/petrel-robot" --sim --domain "$domain" --team "$team" --robot "$robot" \
    --start-pose "$pose" --team-size "$per_team" --goalkeeper 0 --report 5 \
    > "$logs/$team-$robot.jsonl" 2> "$logs/$team-$robot.log" &
  pids+=($!)
  robots+=($!)
done < <("$bin/simworld" --per-team "$per_team" --print-start-poses)

# The referee starts when every robot follows the world's clock.
for _ in $(seq 1 120); do
  ready=0
  for f in "$logs"/cyan-*.jsonl "$logs"/magenta-*.jsonl; do
    grep -q '"event":"status"' "$f" 2>/dev/null && ready=$((ready + 1))
  done
  [ "$ready" -ge $((2 * per_team)) ] && break
  sleep 0.5
done
echo "match: $ready robots ready; kick-off"
"$bin/petrel-refbox" --domain "$domain" --script "$game" --exit-when-done \
  > "$logs/refbox.jsonl" 2> "$logs/refbox.log" &
pids+=($!)

status=0
for p in "${robots[@]}"; do wait "$p" || status=1; done
kill -TERM "$world" 2>/dev/null || true
wait "$world" || true
[ $status -eq 0 ] || { echo "match: a robot failed (see $logs)"; exit 1; }

report=0
python3 "$here/deploy/launch/match_report.py" "$logs" "$per_team" || report=$?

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
