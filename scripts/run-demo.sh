#!/usr/bin/env bash
# The main job: on a fresh Debian 12 machine (as root) install what is missing,
# build Petrel in Release, and run the current main demo.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DPETREL_BUILD_TESTS=OFF -DPETREL_BUILD_BENCH=OFF
cmake --build build/release -j"$(nproc)"
# A simulated match: simworld, ten petrel-robot --sim processes, the referee
# box (deploy/launch/sim-match.sh; about two minutes), recorded to MCAP.
export PETREL_RECORD=${PETREL_RECORD:-build/release/demo-match.mcap}
exec ./deploy/launch/sim-match.sh build/release "${PETREL_DOMAIN:-0}" "${PETREL_PER_TEAM:-5}"
