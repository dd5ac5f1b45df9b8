#!/usr/bin/env bash
# simworld --start-poses (services/simworld/start_poses.h): robots placed from
# a file, the ones it does not name in the formation, and every bad line
# refused with its file:line, exit 2, nothing printed.
#   tests/sim/start_poses_test.sh BIN_DIR
set -euo pipefail
simworld=${1:?bin directory}/simworld
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

printf '# a comment\n{"team":"cyan","robot":1,"pose":[1,2,0.5]}\n\n{"team":"magenta","robot":0,"pose":[-3,0.5,0]}\n' > "$dir/ok.jsonl"
out=$("$simworld" --per-team 2 --start-poses "$dir/ok.jsonl" --print-start-poses)
formation=$("$simworld" --per-team 2 --print-start-poses)
python3 - "$out" "$formation" <<'PY' || fail "the placed poses: $out"
import json, sys
got = {(d["team"], d["robot"]): d["pose"] for d in map(json.loads, sys.argv[1].splitlines())}
base = {(d["team"], d["robot"]): d["pose"] for d in map(json.loads, sys.argv[2].splitlines())}
assert got[("cyan", 1)] == [1.0, 2.0, 0.5], got
# magenta's own frame: given there, printed back there
assert [round(v, 9) for v in got[("magenta", 0)]] == [-3.0, 0.5, 0.0], got
assert got[("cyan", 0)] == base[("cyan", 0)] and got[("magenta", 1)] == base[("magenta", 1)]
PY

bad() {  # EXPECTED_MESSAGE LINE...
  local expected=$1 rc=0 err
  shift
  printf '%s\n' "$@" > "$dir/bad.jsonl"
  err=$("$simworld" --per-team 2 --start-poses "$dir/bad.jsonl" --print-start-poses 2>&1 >/dev/null) || rc=$?
  [ $rc -eq 2 ] || fail "exit $rc (expected 2) for: $* ($err)"
  [[ "$err" == *"$dir/bad.jsonl:"*"$expected"* ]] || fail "'$err' does not name the line and say '$expected'"
}
bad "not JSON" '{"team":"cyan",'
bad "expected {" '[1,2,3]'
bad "no team \"green\"" '{"team":"green","robot":0,"pose":[0,0,0]}'
bad "cyan has robots 0..1, not 2" '{"team":"cyan","robot":2,"pose":[0,0,0]}'
bad "given twice" '{"team":"cyan","robot":0,"pose":[0,0,0]}' '{"team":"cyan","robot":0,"pose":[1,0,0]}'
bad "off the field" '{"team":"cyan","robot":0,"pose":[12,0,0]}'
bad "pose is not [x, y, theta]" '{"team":"cyan","robot":0,"pose":[1,2]}'
bad "x is not a number" '{"team":"cyan","robot":0,"pose":["a",2,0]}'
bad "2: not JSON" '{"team":"cyan","robot":0,"pose":[0,0,0]}' 'garbage'
echo "PASSED"
