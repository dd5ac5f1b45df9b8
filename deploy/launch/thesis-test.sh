#!/usr/bin/env bash
# The thesis' chapter-4 tests (4.2.1) in the simulated world, on the full
# stack: per seed, simworld (MuJoCo, synthetic cameras with their range and
# occlusion), five petrel-robot --sim processes of cyan (the team's nets),
# the referee box playing the test's script over the MSL RefBox protocol
# (petrel-referee --script, the bridge relaying it onto the bus) and
# petrel-record; then the recording is judged (deploy/launch/thesis_tests.py,
# thesis_judge.py). docs/thesis-tests.md says what each test checks.
#   deploy/launch/thesis-test.sh TEST [--seeds N] [--first-seed S] [--json] [--keep]
# TEST: test01 (every foul, for us and for them), test02 (dropped ball, the
# short pass), test03 (only START, the long pass). Prints one line per run and
# at the end one JSON line (--json: only that line on stdout): test, runs,
# passed, pass_rate, failures [{seed, reason, logs}], real_time_factor (the
# world's sim seconds per wall second while the robots ran: min, mean, max
# over the runs), series_real_time_factor (game seconds per wall second, each
# run's start-up included) and exits 0; 2 for bad usage. LOGS/runs.jsonl has
# every run's result (thesis_judge.py: checks, and times from START).
# A failed run keeps its logs and recording in LOGS/seed-N; a passed one only
# its logs (--keep: the recording too).
# Environment: BUILD_DIR (default build/release), PETREL_LOGS (default a new
# temporary folder), PETREL_DOMAIN (default 201), PETREL_RTF (the world's
# real-time factor, default 0: as fast as it goes), PETREL_LOCKSTEP (default 1:
# the world waits for every robot's tick, so as fast as the robots keep up)
# and PETREL_LOCKSTEP_SLACK (default 0), docs/sim.md. PETREL_ROBOT_ARGS: more
# petrel-robot options for every robot (e.g. "--static-pass-receivers 2").
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
usage() {
  echo "usage: thesis-test.sh test01|test02|test03 [--seeds N] [--first-seed S] [--json] [--keep]" >&2
  exit 2
}
[ $# -ge 1 ] || usage
test=$1
shift
case "$test" in test01 | test02 | test03) ;; *) echo "thesis-test: TEST '$test' is not test01, test02 or test03" >&2; usage ;; esac
seeds=10 first=1 json=0 keep=0
while [ $# -gt 0 ]; do
  case "$1" in
    --seeds) seeds=${2:-}; shift 2 || usage ;;
    --first-seed) first=${2:-}; shift 2 || usage ;;
    --json) json=1; shift ;;
    --keep) keep=1; shift ;;
    *) echo "thesis-test: unknown option '$1'" >&2; usage ;;
  esac
done
[[ "$seeds" =~ ^[0-9]+$ ]] && [ "$seeds" -ge 1 ] || { echo "thesis-test: --seeds '$seeds' is not a count >= 1" >&2; exit 2; }
[[ "$first" =~ ^[0-9]+$ ]] || { echo "thesis-test: --first-seed '$first' is not a whole number >= 0" >&2; exit 2; }
build=${BUILD_DIR:-$here/build/release}
bin="$build/bin"
for p in simworld petrel-robot petrel-referee petrel-refbox petrel-record; do
  [ -x "$bin/$p" ] || { echo "thesis-test: no $p in $bin (set BUILD_DIR to a build directory)" >&2; exit 2; }
done
domain=${PETREL_DOMAIN:-201}
rtf=${PETREL_RTF:-0}
lockstep=()
[ "${PETREL_LOCKSTEP:-1}" = 0 ] || lockstep=(--lockstep --lockstep-slack "${PETREL_LOCKSTEP_SLACK:-0}" --lockstep-team cyan)
if [ -n "${PETREL_LOGS:-}" ]; then logs=$PETREL_LOGS; mkdir -p "$logs"; else logs=$(mktemp -d -t petrel-thesis.XXXXXX); fi
logs=$(cd "$logs" && pwd)
: > "$logs/runs.jsonl"
say() { if [ $json -eq 1 ]; then echo "$@" >&2; else echo "$@"; fi; }
say "thesis-test: $test, seeds $first..$((first + seeds - 1)), domain $domain, rtf $rtf (logs in $logs)"
export PETREL_TRANSPORT=shm

# One run: everything in a subshell of its own (match-lib's process lists),
# everything it starts ended when it returns.
run_one() {  # SEED DIR
  local seed=$1 dir=$2 world_args
  # shellcheck source=deploy/launch/match-lib.sh
  source "$here/deploy/launch/match-lib.sh"
  run_recorder=
  trap 'end_run "$run_recorder"' EXIT
  world_args=$(python3 "$here/deploy/launch/thesis_tests.py" plan "$test" "$seed" "$dir") || return 1
  # shellcheck disable=SC2206 # the planner prints plain words
  match_world_args=($world_args --start-poses "$dir/poses.jsonl")
  # Placed anywhere, the robots keep the team's kick-off formation as their start posture.
  match_formation_args=(--robots 5)
  match_playing_teams=cyan
  match_game "$dir/referee.txt" || return 1
  local robot_args=()
  [ "$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["long_passes"])' "$dir/plan.json")" = True ] &&
    robot_args+=(--long-passes)
  robot_args+=(--pass-choice "$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["pass_choice"])' "$dir/plan.json")")
  local extra_robot_args=()
  read -r -a extra_robot_args <<< "${PETREL_ROBOT_ARGS:-}"
  robot_args+=("${extra_robot_args[@]}")
  "$bin/petrel-record" --domain "$domain" --transport shm --out "$dir/record.mcap" \
    --topic world_info commitment referee ground_truth net_state ball_placement \
    > "$dir/record.out.jsonl" 2> "$dir/record.log" &
  run_recorder=$!
  match_pids+=("$run_recorder")
  for _ in $(seq 1 100); do grep -q '"event":"ready"' "$dir/record.out.jsonl" 2>/dev/null && break; sleep 0.1; done
  match_clock_start
  local game_s=$match_game_s
  # --seconds only bounds a run whose robots never end it: in lockstep the
  # world's clock runs at several times real time before the box's first
  # command (the bridge waits for every reader), so no tight budget.
  "$bin/simworld" "${match_world_args[@]}" --seed "$seed" --camera synthetic --rtf "$rtf" "${lockstep[@]}" \
    --transport shm --sensor-hz 50 --seconds $((game_s + 600)) --domain "$domain" \
    > "$dir/simworld.jsonl" 2> "$dir/simworld.log" &
  local world=$!
  match_pids+=("$world")
  match_start_referee match_run_here "$bin" "$dir" --domain "$domain" --transport shm \
    --listen 0 --bind 127.0.0.1 || return 1
  match_start_robots "$bin" 5 "$dir" --domain "$domain" --transport shm "${robot_args[@]}"
  match_wait_ready "$dir" 5
  # Every robot and the recorder hear the box's first command.
  match_start_bridges "$bin" "$dir" "127.0.0.1:$match_referee_port" 6 match_run_here match_run_here \
    --domain "$domain" --transport shm
  match_end "$world" "$dir"  # exits the run's subshell if a robot or the box failed
}

# The end of a run, whatever ended it: the recorder closes its file (SIGINT),
# then everything else still running is stopped.
end_run() {  # RECORDER_PID
  if [ -n "${1:-}" ]; then
    kill -INT "$1" 2>/dev/null || true
    wait "$1" 2>/dev/null || true
  fi
  match_stop_all
}

passed=0
runs=0
series_t0=$(date +%s.%N)
# "run K of N, ETA ...": the time left at the mean wall time of the runs so far.
progress() {
  awk -v a="$series_t0" -v b="$(date +%s.%N)" -v k="$runs" -v n="$seeds" 'BEGIN {
    left = (b - a) / k * (n - k)
    eta = left < 60 ? sprintf("%.0fs", left) : sprintf("%dm%02ds", int(left / 60), int(left % 60))
    printf "run %d of %d%s", k, n, k < n ? ", ETA " eta : "" }'
}
for seed in $(seq "$first" $((first + seeds - 1))); do
  dir="$logs/seed-$seed"
  rm -rf "$dir"
  mkdir -p "$dir"
  t0=$(date +%s.%N)
  (run_one "$seed" "$dir") > "$dir/run.log" 2>&1 || true
  "$bin/petrel-record" --dump "$dir/record.mcap" > "$dir/record.jsonl" 2> "$dir/dump.log" || true
  wall=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }')
  result=$(cd "$here/deploy/launch" && python3 thesis_tests.py judge "$dir" 2> "$dir/judge.log") ||
    result="{\"seed\": $seed, \"passed\": false, \"reason\": \"the judge failed: $(tail -1 "$dir/judge.log" | tr -d '"\\')\"}"
  result=$(python3 -c 'import json,sys; r=json.loads(sys.argv[1]); r.setdefault("seed", int(sys.argv[4])); r["wall_s"]=float(sys.argv[2]); r["logs"]=sys.argv[3]; print(json.dumps(r))' "$result" "$wall" "$dir" "$seed")
  echo "$result" >> "$logs/runs.jsonl"
  runs=$((runs + 1))
  if python3 -c 'import json,sys; sys.exit(0 if json.loads(sys.argv[1])["passed"] else 1)' "$result"; then
    passed=$((passed + 1))
    [ $keep -eq 1 ] || rm -f "$dir/record.mcap" "$dir/record.jsonl"
    say "  $(progress), seed $seed: passed $(python3 -c 'import json,sys; r=json.loads(sys.argv[1]); print(r.get("what",""), "(rtf %.2f)" % r.get("real_time_factor",0))' "$result")"
  else
    say "  $(progress), seed $seed: FAILED $(python3 -c 'import json,sys; r=json.loads(sys.argv[1]); print(r.get("what",""), "-", r["reason"])' "$result") (logs in $dir)"
  fi
done

python3 - "$test" "$logs/runs.jsonl" <<'PY'
import json, sys
test, path = sys.argv[1], sys.argv[2]
runs = [json.loads(l) for l in open(path) if l.strip()]
passed = sum(1 for r in runs if r["passed"])
rtf = [r.get("real_time_factor") for r in runs if r.get("real_time_factor")]
wall = sum(r.get("wall_s", 0) for r in runs)
game = sum(r.get("game_s", 0) for r in runs)
print(json.dumps({
    "test": test, "runs": len(runs), "passed": passed,
    "pass_rate": passed / len(runs) if runs else 0.0,
    "failures": [{"seed": r["seed"], "reason": r["reason"], "logs": r.get("logs", "")}
                 for r in runs if not r["passed"]],
    # The world's sim seconds per wall second while the robots ran, per run;
    # and the whole series' game seconds per wall second, start-up included.
    "real_time_factor": {"min": min(rtf), "mean": sum(rtf) / len(rtf), "max": max(rtf)} if rtf else None,
    "series_real_time_factor": game / wall if wall > 0 else None, "wall_s": wall,
    "runs_file": path}))
PY
