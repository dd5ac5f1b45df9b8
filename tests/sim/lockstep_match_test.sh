#!/usr/bin/env bash
# The simulated match as fast as the machine allows: simworld --rtf 0
# --lockstep, three robots a team, two halves of 8 s, on domain 138. Passes when
# the match ran to its end (match_report.py), every robot kept its 50 control
# ticks per sim second (the gate held the world back for the slowest robot)
# and the run was faster than real time.
#   tests/sim/lockstep_match_test.sh BUILD_DIR
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
logs=$(mktemp -d -t petrel-lockstep.XXXXXX)
PETREL_LOGS=$logs PETREL_RTF=0 PETREL_LOCKSTEP=1 "$here/deploy/launch/sim-match.sh" "$1" 138 3 8
python3 - "$logs/report.json" << 'PY'
import json, sys
r = json.load(open(sys.argv[1]))
problems = []
if not r["lockstep"] or r["rtf_target"] != 0:
    problems.append(f"not the fast pacing: lockstep {r['lockstep']}, rtf {r['rtf_target']}")
if not 49.5 <= r["ticks_per_sim_s_min"] <= 50.5 or not 49.5 <= r["ticks_per_sim_s"] <= 50.5:
    problems.append(f"control ticks per sim second {r['ticks_per_sim_s']:.2f} "
                    f"(min {r['ticks_per_sim_s_min']:.2f}), expected 50")
if r["real_time_factor"] <= 1.0:
    problems.append(f"real-time factor {r['real_time_factor']:.2f}, expected > 1")
print("lockstep: " + ("; ".join(problems) if problems else
      f"real-time factor {r['real_time_factor']:.2f}, {r['ticks_per_sim_s_min']:.2f} ticks "
      "per sim second at least"))
sys.exit(1 if problems else 0)
PY
rm -rf "$logs"
