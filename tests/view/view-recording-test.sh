#!/usr/bin/env bash
# tests/view: petrel-view --mcap in a real browser: a 10 s recording written by
# view_write_recording is played, sped up, paused and sought
# (view-recording-test.mjs); a screenshot is saved.
#   tests/view/view-recording-test.sh BUILD_DIR SCREENSHOT
# Exit 77 (skipped) when chromium, node or tests/js/node_modules/puppeteer-core
# is missing.
set -euo pipefail
build=$1
screenshot=$2
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
chromium=${CHROMIUM:-/usr/bin/chromium}

skip() { echo "SKIPPED: $*"; exit 77; }
[ -x "$chromium" ] || skip "no Chromium at $chromium (apt-get install chromium)"
command -v node > /dev/null || skip "no node (apt-get install nodejs)"
[ -d "$root/tests/js/node_modules/puppeteer-core" ] ||
  skip "no $root/tests/js/node_modules/puppeteer-core (cd tests/js && npm ci)"

logs=$(mktemp -d -t petrel-view-recording.XXXXXX)
view=
cleanup() { [ -z "$view" ] || { kill "$view" 2> /dev/null || true; wait "$view" 2> /dev/null || true; }; }
trap cleanup EXIT

"$build/bin/tests/view_write_recording" "$logs/match.mcap"
"$build/bin/petrel-view" --mcap "$logs/match.mcap" --port 0 > "$logs/view.jsonl" \
  2> "$logs/view.log" &
view=$!
deadline=$((SECONDS + 20))
until grep -q '"event":"listening"' "$logs/view.jsonl" 2> /dev/null; do
  kill -0 "$view" 2> /dev/null || { echo "petrel-view ended:"; cat "$logs/view.log"; exit 1; }
  [ $SECONDS -lt $deadline ] || { echo "petrel-view did not listen"; cat "$logs/view.log"; exit 1; }
  sleep 0.2
done
url=$(python3 -c 'import json,sys; print(json.loads(open(sys.argv[1]).readline())["url"])' \
  "$logs/view.jsonl")
echo "petrel-view --mcap at $url (logs in $logs)"
status=0
node "$here/view-recording-test.mjs" --url "$url" --chromium "$chromium" \
  --screenshot "$screenshot" || status=$?
[ $status -eq 0 ] || { echo "--- petrel-view's log"; cat "$logs/view.log"; }
exit $status
