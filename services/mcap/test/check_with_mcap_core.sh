#!/usr/bin/env bash
# check_with_mcap_core.sh WRITE_SAMPLE COMPRESSION OUTDIR JSDIR
# Writes the sample file (complete, and cut off after a Flush by a crash) with
# Petrel's Writer and reads both with @mcap/core (tests/js/check-mcap.mjs):
# schemas, channels, counts, time order. Exits 77 (skipped) without node or
# tests/js/node_modules.
set -euo pipefail
write_sample=$1 compression=$2 out=$3 js=$4

if ! command -v node >/dev/null 2>&1; then
  echo "SKIPPED: node is not installed (scripts/install-deps.sh installs it)"
  exit 77
fi
if [ ! -d "$js/node_modules/@mcap/core" ]; then
  echo "SKIPPED: $js/node_modules/@mcap/core is missing (scripts/install-deps.sh runs npm ci there)"
  exit 77
fi

mkdir -p "$out"
complete=$out/sample-$compression.mcap
crashed=$out/sample-$compression-crashed.mcap
"$write_sample" "$complete" "$compression"
"$write_sample" "$crashed" "$compression" --crash

schemas='[{"name":"petrel/Pose","encoding":"jsonschema"},{"name":"petrel/Ball","encoding":"ros2msg"}]'
channels() {  # pose ball log counts
  echo "[{\"topic\":\"/robot1/pose\",\"message_encoding\":\"json\",\"schema\":\"petrel/Pose\",\"metadata\":{\"robot\":\"1\"},\"messages\":$1},
        {\"topic\":\"/ball\",\"message_encoding\":\"cdr\",\"schema\":\"petrel/Ball\",\"metadata\":{},\"messages\":$2},
        {\"topic\":\"/log\",\"message_encoding\":\"text\",\"schema\":\"\",\"metadata\":{},\"messages\":$3}]"
}
node "$js/check-mcap.mjs" "$complete" --expect "{\"schemas\":$schemas,\"channels\":$(channels 50 26 10),
  \"messages\":86,\"time_ordered\":true,\"indexed\":true,
  \"start_ns\":\"1699999999975000000\",\"end_ns\":\"1700000000490000000\"}"
node "$js/check-mcap.mjs" "$crashed" --expect "{\"schemas\":$schemas,\"channels\":$(channels 30 16 6),
  \"messages\":52,\"indexed\":false,
  \"start_ns\":\"1699999999975000000\",\"end_ns\":\"1700000000290000000\"}"
echo "check_with_mcap_core: $compression: @mcap/core reads both files as expected"
