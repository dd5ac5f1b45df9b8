#!/usr/bin/env bash
# A short series against the baseline opponent (deploy/launch/match_series.py,
# docs/baseline.md): two matches of 3 v 3, halves of 20 s (in 8 s halves a
# kick-off released by the timer could leave nobody on the ball), on domain
# 143, as fast as the machine allows. Passes when both ran to their end and were
# counted (one result each), their goals add up by the restart each followed,
# magenta's field players played the baseline's nets (BehaviorBaselineStrike)
# and the baseline, which does not pass, made no commitment.
#   tests/sim/match_series_test.sh BUILD_DIR
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
logs=$(mktemp -d -t petrel-series.XXXXXX)
out=$(python3 "$here/deploy/launch/match_series.py" --matches 2 --half-s 20 --per-team 3 \
  --opponent baseline --build "$1" --domain 143 --logs "$logs") || {
  echo "$out"
  exit 1
}
echo "$out"
python3 - "$logs" "$(echo "$out" | tail -1)" << 'PY'
import json, pathlib, sys
logs, r = pathlib.Path(sys.argv[1]), json.loads(sys.argv[2])
problems = []
if r["played"] != 2 or r["failed"]:
    problems.append(f"played {r['played']} of 2, failed {r['failed']}")
if r["wins"] + r["draws"] + r["losses"] != r["played"]:
    problems.append(f"results {r['wins']} W {r['draws']} D {r['losses']} L of {r['played']}")
# Every goal is counted after the restart before it (each match starts with one).
by_restart = r["goals_by_restart"]
if sum(x["cyan"] for x in by_restart) != r["goals_for"] or \
        sum(x["magenta"] for x in by_restart) != r["goals_against"]:
    problems.append(f"goals by restart {by_restart} do not add up to "
                    f"{r['goals_for']}-{r['goals_against']}")
if not any(x["restart"] == "KICKOFF" and x["restarts"] >= 2 for x in by_restart):
    problems.append(f"no kick-off among the restarts {by_restart}")
if r["opp_passes_tried"] != 0:
    problems.append(f"the baseline made {r['opp_passes_tried']} commitments")
for k in range(2):
    for robot in (1, 2):
        lines = (logs / f"match-{k}" / f"magenta-{robot}.jsonl").read_text().splitlines()
        s = [json.loads(l) for l in lines if '"summary"' in l][-1]
        if s["behavior_s"].get("BehaviorBaselineStrike", 0) <= 0:
            problems.append(f"match {k}: magenta {robot} never ran BehaviorBaselineStrike")
print("match series: " + ("; ".join(problems) if problems else "two matches against the baseline counted"))
sys.exit(1 if problems else 0)
PY
rm -rf "$logs"
