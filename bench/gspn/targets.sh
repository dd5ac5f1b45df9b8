#!/usr/bin/env bash
# The solver and simulator targets of docs/measurements-gspn.md, one run each
# as a user would make it (the default `--steady`, progress on): the stiff
# polling system of PRISM's examples (15 stations, 737 280 states), Kanban
# N = 5 and N = 6 (2.5 M and 11.3 M states), and `pnet simulate` on Kanban
# N = 8 (133.9 M states, too many to solve). Prints per run the wall and CPU
# seconds, the peak RSS, the method path, the sweeps and the residual
# ||pi Q||_inf divided by the largest exit rate (which the solver bounds by
# the tolerance, 1e-10).
# Usage: bench/gspn/targets.sh [BUILD_DIR (Release)] [quick]
#   quick: polling 10 and Kanban 4 only (a minute on a loaded machine).
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
pnet="${1:-$root/build-release}/bin/pnet"
quick="${2:-}"
nets="$root/cortex/nets/analysis"
out=$(mktemp)
times=$(mktemp)
trap 'rm -f "$out" "$times"' EXIT

steady() {  # label, net, measure
  local label="$1" net="$2" measure="$3"
  /usr/bin/time -f "%e %U %S %M" -o "$times" "$pnet" solve "$net" --steady --measure "$measure" \
    --json > "$out" 2> >(grep -E "warning|stalls" >&2 || true)
  read -r wall user sys kb < "$times"
  python3 - "$out" "$label" "$wall" "$user" "$sys" "$kb" <<'EOF'
import json, sys
d = json.load(open(sys.argv[1]))
label, wall, user, system, kb = sys.argv[2:]
(name, value), = d["steady"].items()
print("%-22s wall %6.2f s  cpu %6.2f s  peak RSS %5d MB  %s %.10f  %s, %d sweeps, "
      "residual/max exit %.2g, %d states (explore %.2f s, solve %.2f s)"
      % (label, float(wall), float(user) + float(system), int(kb) // 1024, name, value,
         d["method"], d["iterations"], d["residual"] / d["max_exit_rate"], d["tangible_states"],
         d["seconds"]["explore"], d["seconds"]["steady"]))
EOF
}

simulate() {  # label, net, measure, until, runs
  local label="$1" net="$2" measure="$3" until="$4" runs="$5"
  /usr/bin/time -f "%e %U %S %M" -o "$times" "$pnet" simulate "$net" --measure "$measure" \
    --until "$until" --runs "$runs" --batches 20 --json --quiet > "$out"
  read -r wall user sys kb < "$times"
  python3 - "$out" "$label" "$wall" "$user" "$sys" "$kb" <<'EOF'
import json, sys
d = json.load(open(sys.argv[1]))
label, wall, user, system, kb = sys.argv[2:]
(name, e), = d["steady"].items()
print("%-22s wall %6.2f s  cpu %6.2f s  peak RSS %5d MB  %s %.6f +- %.2g (%.2f %% at 95 %%), "
      "%d batches, %d events, %d threads"
      % (label, float(wall), float(user) + float(system), int(kb) // 1024, name, e["mean"],
         e["half_width"], 100 * e["half_width"] / e["mean"], e["samples"], d["events"],
         d["threads"]))
EOF
}

echo "load average: $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) cores"
waiting='waiting=prob(full1 && serve1==0)'
steady "polling N=10" "$nets/polling/polling-10.pnml" "$waiting"
steady "kanban N=4" "$nets/kanban/kanban-4.pnml" 'in=throughput(in1)'
if [ "$quick" != quick ]; then
  steady "polling N=15" "$nets/polling/polling-15.pnml" "$waiting"
  steady "kanban N=5" "$nets/kanban/kanban-5.pnml" 'in=throughput(in1)'
  steady "kanban N=6" "$nets/kanban/kanban-6.pnml" 'in=throughput(in1)'
fi
simulate "simulate kanban N=8" "$nets/kanban/kanban-8.pnml" 'in=throughput(in1)' 200000 2
