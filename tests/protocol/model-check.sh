#!/bin/sh
# Model check of the static-pass commitment protocol (docs/protocol-model-check.md):
# composes the team's nets for two robots (--receivers 2: three, the pass with a
# fallback receiver) with channels between them, explores every interleaving with
# pnet reach and prints one JSON line (states, deadlocks, one_sided_reachable,
# agree_without_loss, ...). Exits non-zero when a property fails.
#
#   tests/protocol/model-check.sh BUILD_DIR [compose_commitment.py options]
#
# e.g. a deliberately broken receiver that never leaves its relational behaviour
# when the taker stops (property (b) must fail):
#   tests/protocol/model-check.sh build --drop ReceiveFoul:event.PartnerStoppedCommitment \
#       --drop ReceiveFoul:T5
# or three robots, lossless (complete) and lossy (bounded: docs):
#   tests/protocol/model-check.sh build --receivers 2 --compositions noloss
#   tests/protocol/model-check.sh build --receivers 2 --compositions lossy --no-stop \
#       --stale '' --fifo
set -eu
if [ $# -lt 1 ]; then
  echo "usage: $0 BUILD_DIR [compose_commitment.py options]" >&2
  exit 2
fi
build=$1
shift
here=$(cd "$(dirname "$0")" && pwd)
pnet=${PNET:-$build/bin/pnet}
exec "${PYTHON:-python3}" "$here/compose_commitment.py" --pnet "$pnet" \
  --out "$build/tests/protocol/model-check" "$@"
