#!/usr/bin/env bash
# A few seeds of one of the thesis' tests (deploy/launch/thesis-test.sh) for
# the test suite: every run is judged from its recording, at least MIN_PASSED
# pass, and the world ran faster than real time (every run above MIN_RTF, default
# 1; a sanitizer tree gives 0: its instrumented processes are several times
# slower, and the lockstep keeps the runs alike at any pace). The 50-seed
# series and its rates are docs/thesis-tests.md's.
#   tests/deploy/thesis-test-short.sh BUILD_DIR LOGS_DIR DOMAIN TEST SEEDS FIRST_SEED MIN_PASSED [MIN_RTF]
set -euo pipefail
build=${1:?build directory} logs=${2:?logs} domain=${3:?domain} test=${4:?test}
seeds=${5:?seeds} first=${6:?first seed} min=${7:?minimum passed} min_rtf=${8:-1}
here=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$logs"
out=$(BUILD_DIR="$build" PETREL_LOGS="$logs" PETREL_DOMAIN="$domain" \
  "$here/deploy/launch/thesis-test.sh" "$test" --seeds "$seeds" --first-seed "$first" --json)
echo "$out"
python3 - "$out" "$seeds" "$min" "$min_rtf" <<'PY'
import json, sys
r, seeds, need = json.loads(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3])
min_rtf = float(sys.argv[4])
wrong = []
if r["runs"] != seeds:
    wrong.append(f"{r['runs']} runs, not {seeds}")
harness = [f for f in r["failures"] if f["reason"].startswith(("no recording", "the judge failed",
                                                                 "START never", "DROP_BALL never"))]
wrong += [f"seed {f['seed']}: {f['reason']} (logs in {f['logs']})" for f in harness]
if r["passed"] < need:
    wrong.append(f"{r['passed']} of {r['runs']} passed, fewer than {need}: "
                 + "; ".join(f"seed {f['seed']}: {f['reason']}" for f in r["failures"]))
rtf = r.get("real_time_factor") or {}
if not rtf or rtf["min"] <= min_rtf:
    wrong.append(f"the world was not faster than {min_rtf:g}x real time: {rtf}")
for w in wrong:
    print("WRONG:", w)
sys.exit(1 if wrong else 0)
PY
