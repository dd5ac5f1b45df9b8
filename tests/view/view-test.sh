#!/usr/bin/env bash
# tests/view: petrel-view in a real browser on a short simulated match.
# Starts simworld, two field players a team (petrel-robot --sim, no keeper: one
# attacks, so the ball moves), the referee box and
# petrel-view on their own DDS domain over shared memory, then drives headless
# Chromium with puppeteer-core (view-test.mjs): robots, ball and a net's
# marking must appear and move; a screenshot is saved. petrel-record records
# the match meanwhile; then petrel-view --mcap must show the recording
# (view-recording-test.mjs --recorded; a second screenshot, *-recorded.png).
#   tests/view/view-test.sh BUILD_DIR DOMAIN SCREENSHOT
# Exit 77 (skipped) when chromium, node or tests/js/node_modules/puppeteer-core
# is missing.
set -euo pipefail
build=$1
domain=$2
screenshot=$3
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
bin="$build/bin"
chromium=${CHROMIUM:-/usr/bin/chromium}

skip() { echo "SKIPPED: $*"; exit 77; }
[ -x "$chromium" ] || skip "no Chromium at $chromium (apt-get install chromium)"
command -v node > /dev/null || skip "no node (apt-get install nodejs)"
[ -d "$root/tests/js/node_modules/puppeteer-core" ] ||
  skip "no $root/tests/js/node_modules/puppeteer-core (cd tests/js && npm install)"

logs=$(mktemp -d -t petrel-view-test.XXXXXX)
pids=()
recorder=
cleanup() {
  [ -z "$recorder" ] || kill "$recorder" 2> /dev/null || true
  for p in "${pids[@]}"; do kill "$p" 2> /dev/null || true; done
  for p in "${pids[@]}" $recorder; do wait "$p" 2> /dev/null || true; done
}
trap cleanup EXIT
export PETREL_TRANSPORT=shm
per_team=2

# Waits up to $2 seconds for the file $1 to hold a line matching $3.
await_line() {
  local deadline=$((SECONDS + $2))
  until grep -q "$3" "$1" 2> /dev/null; do
    [ $SECONDS -lt $deadline ] || return 1
    sleep 0.2
  done
}

"$bin/simworld" --per-team $per_team --camera synthetic --rtf 1 --transport shm \
  --sensor-hz 50 --seconds 120 --domain "$domain" > "$logs/simworld.jsonl" 2> "$logs/simworld.log" &
pids+=($!)
"$bin/petrel-record" --domain "$domain" --transport shm --out "$logs/match.mcap" \
  > "$logs/record.jsonl" 2> "$logs/record.log" &
recorder=$!
robots=0
while read -r line; do
  read -r team robot pose < <(python3 -c 'import json,sys; d=json.loads(sys.argv[1]); print(d["team"], d["robot"], ",".join("%.4f" % v for v in d["pose"]))' "$line")
  "$bin/petrel-robot" --sim --domain "$domain" --team "$team" --robot "$robot" \
    --start-pose "$pose" --team-size $per_team --goalkeeper -1 --report 5 \
    > "$logs/$team-$robot.jsonl" 2> "$logs/$team-$robot.log" &
  pids+=($!)
  robots=$((robots + 1))
done < <("$bin/simworld" --per-team $per_team --print-start-poses)

"$bin/petrel-view" --domain "$domain" --transport shm --port 0 > "$logs/view.jsonl" \
  2> "$logs/view.log" &
pids+=($!)
await_line "$logs/view.jsonl" 20 '"event":"listening"' ||
  { echo "petrel-view did not listen:"; cat "$logs/view.log"; exit 1; }
url=$(python3 -c 'import json,sys; print(json.loads(open(sys.argv[1]).readline())["url"])' \
  "$logs/view.jsonl")
echo "petrel-view at $url (logs in $logs)"

# The referee starts when every robot follows the world's clock.
for f in "$logs"/cyan-*.jsonl "$logs"/magenta-*.jsonl; do
  await_line "$f" 40 '"event":"status"' || { echo "robot $f not ready"; exit 1; }
done
# It starts its script once every robot's referee reader has matched its
# writer: a robot matched late gets only the newest command (keep last 1), and
# one that missed START stands still (seen on a loaded CI machine: every robot
# heard one command and the ball never moved). The view and the recorder read
# the referee too: every robot is among robots + 2 readers.
"$bin/petrel-refbox" --domain "$domain" --transport shm --script "$here/view-game.txt" \
  --wait-for $((robots + 2)) --wait-s 60 \
  > "$logs/refbox.jsonl" 2> "$logs/refbox.log" &
pids+=($!)

status=0
node "$here/view-test.mjs" --url "$url" --chromium "$chromium" --robots "$robots" \
  --screenshot "$screenshot" || status=$?
if [ $status -ne 0 ]; then
  echo "--- petrel-view's log"
  cat "$logs/view.log"
  exit $status
fi

# The match as petrel-record kept it, in petrel-view --mcap.
kill -INT "$recorder"
wait "$recorder" || { recorder=; echo "petrel-record failed:"; cat "$logs/record.log"; exit 1; }
recorder=
"$bin/petrel-view" --mcap "$logs/match.mcap" --port 0 > "$logs/view-mcap.jsonl" \
  2> "$logs/view-mcap.log" &
pids+=($!)
await_line "$logs/view-mcap.jsonl" 30 '"event":"listening"' ||
  { echo "petrel-view --mcap did not listen:"; cat "$logs/view-mcap.log"; exit 1; }
head -1 "$logs/view-mcap.jsonl"
url=$(python3 -c 'import json,sys; print(json.loads(open(sys.argv[1]).readline())["url"])' \
  "$logs/view-mcap.jsonl")
node "$here/view-recording-test.mjs" --url "$url" --chromium "$chromium" --recorded "$robots" \
  --screenshot "${screenshot%.png}-recorded.png" || status=$?
[ $status -eq 0 ] || { echo "--- petrel-view --mcap's log"; cat "$logs/view-mcap.log"; }
exit $status
