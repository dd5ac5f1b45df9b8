#!/usr/bin/env bash
# tests/fuzz/run.sh BUILD_DIR SECONDS [TARGET...]
# PETREL_FUZZ_RUNS=N: each target also stops after N inputs (whichever comes
# first; issue 15's run: PETREL_FUZZ_RUNS=1000000 ... 600).
#
# Fuzzes every input Petrel reads (docs/hardening.md): configures the fuzz
# build (clang, libFuzzer, ASan + UBSan; PETREL_FUZZ=ON) into BUILD_DIR when it
# is not configured there yet, builds the targets, and runs each (or only the
# TARGETs named) for SECONDS. Prints one JSON line per target:
#   {"target": ..., "runs": N, "crashes": C, "seconds": S, "corpus": DIR, "artifacts": DIR}
# and exits 1 if any target crashed, hung, leaked or hit undefined behaviour;
# the input that did it is left in BUILD_DIR/fuzz/artifacts/<target>/.
# The corpus of each target grows in BUILD_DIR/fuzz/corpus/<target>/ from
# seeds taken from the repository's own files (nets, manifests, robot files,
# games, scripts) and tests/fuzz/seeds/. Exits 77 (a skip for ctest) when clang
# or libFuzzer is not installed.
set -euo pipefail

if [[ $# -lt 2 ]]; then
  echo "usage: $0 BUILD_DIR SECONDS [TARGET...]" >&2
  exit 2
fi
build=$(realpath -m "$1")
seconds=$2
shift 2
if ! [[ $seconds =~ ^[0-9]+$ ]] || [[ $seconds -lt 1 ]]; then
  echo "$0: SECONDS '$seconds' is not a whole number >= 1" >&2
  exit 2
fi
if [[ -n ${PETREL_FUZZ_RUNS:-} ]] && ! [[ $PETREL_FUZZ_RUNS =~ ^[1-9][0-9]*$ ]]; then
  echo "$0: PETREL_FUZZ_RUNS '$PETREL_FUZZ_RUNS' is not a whole number >= 1" >&2
  exit 2
fi
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)

cxx=${PETREL_FUZZ_CXX:-clang++}
cc=${PETREL_FUZZ_CC:-clang}
if ! command -v "$cxx" >/dev/null || ! command -v "$cc" >/dev/null; then
  echo "skipped: $cxx or $cc not found (the fuzz targets need clang and libFuzzer;" \
       "apt-get install clang)" >&2
  exit 77
fi
if ! "$cxx" -print-file-name=libclang_rt.fuzzer-x86_64.a | grep -q /; then
  echo "skipped: $cxx has no libFuzzer (libclang_rt.fuzzer-x86_64.a)" >&2
  exit 77
fi

# The build's output goes to a log (its tail is printed when it fails), so that
# what a run prints - in ctest's output too - is the targets' results.
mkdir -p "$build/fuzz/logs"
build_log=$build/fuzz/logs/build.log
: >"$build_log"
quiet() {
  if ! "$@" >>"$build_log" 2>&1; then
    tail -n 40 "$build_log" >&2
    echo "$0: '$*' failed; the whole output is in $build_log" >&2
    exit 2
  fi
}

if [[ ! -f $build/CMakeCache.txt ]]; then
  launcher=()
  if command -v ccache >/dev/null; then
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  fi
  quiet cmake -S "$src" -B "$build" -G Ninja -DPETREL_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_C_COMPILER="$cc" -DPETREL_BUILD_TESTS=OFF \
    -DPETREL_BUILD_BENCH=OFF -DPETREL_BUILD_SIM=OFF "${launcher[@]}"
fi
quiet cmake --build "$build" --target petrel_fuzz_targets -j "${PETREL_FUZZ_JOBS:-2}"

# The seeds of each target: the repository's files of its format, and the
# hand-made ones of tests/fuzz/seeds/<target>/. Files over 64 KiB are left out
# (they slow every run and add no construct the smaller ones lack).
seed_globs() {
  case $1 in
    fuzz_pnml_iso) echo "cortex/test/data/hierarchy/nets/*.pnml cortex/test/data/mcc/*.pnml" ;;
    fuzz_pnml_pipe2) echo "cortex/nets/team/*.pnml cortex/nets/analysis/*/*.pnml" ;;
    fuzz_hierarchy_manifest) echo "cortex/nets/team/*.yaml cortex/test/data/hierarchy/*.yaml" ;;
    fuzz_robot_file) echo "deploy/robots/*.yaml" ;;
    fuzz_referee_script) echo "deploy/games/*.txt tests/deploy/games/*.txt" ;;
    fuzz_tick_script) echo "tests/nets/scripts/*.script cortex/test/data/hierarchy/*.script" ;;
    *) echo "" ;;
  esac
}
dict_of() {
  case $1 in
    fuzz_pnml_iso) echo pnml_iso ;;
    fuzz_pnml_pipe2) echo pnml_pipe2 ;;
    fuzz_refbox_frame) echo refbox_frame ;;
    *) echo "${1#fuzz_}" ;;
  esac
}

if [[ $# -gt 0 ]]; then
  targets=("$@")
else
  mapfile -t targets <"$build/fuzz_targets.txt"
fi

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
failed=0
series_start=$(date +%s)
done_targets=0
for target in "${targets[@]}"; do
  # Progress on stderr: each target runs at most SECONDS, so what is left is
  # at most (targets left) x SECONDS.
  left=$(((${#targets[@]} - done_targets) * seconds))
  echo "run.sh: $target ($((done_targets + 1))/${#targets[@]}, $((100 * done_targets / ${#targets[@]})) %" \
       "done after $(($(date +%s) - series_start)) s; at most $left s left)" >&2
  done_targets=$((done_targets + 1))
  bin=$build/bin/fuzz/$target
  if [[ ! -x $bin ]]; then
    echo "$0: no fuzz target '$target' in $build/bin/fuzz" >&2
    exit 2
  fi
  work=$build/fuzz
  corpus=$work/corpus/$target
  seeds=$work/seeds/$target
  artifacts=$work/artifacts/$target
  log=$work/logs/$target.log
  mkdir -p "$corpus" "$artifacts" "$(dirname "$log")"
  rm -rf "$seeds"
  mkdir -p "$seeds"
  (
    cd "$src"
    for f in $(seed_globs "$target"); do
      [[ -f $f && $(stat -c %s "$f") -le 65536 ]] && cp "$f" "$seeds/$(echo "$f" | tr / _)"
    done
    true
  )
  if [[ -d $here/seeds/$target ]]; then cp "$here"/seeds/"$target"/* "$seeds"/; fi
  args=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
        -artifact_prefix="$artifacts/")
  if [[ -n ${PETREL_FUZZ_RUNS:-} ]]; then args+=(-runs="$PETREL_FUZZ_RUNS"); fi
  dict=$here/dict/$(dict_of "$target").dict
  if [[ -f $dict ]]; then args+=(-dict="$dict"); fi
  before=$(find "$artifacts" -type f | wc -l)
  touch "$log.start"
  status=0
  "$bin" "${args[@]}" "$corpus" "$seeds" >"$log" 2>&1 || status=$?
  after=$(find "$artifacts" -type f | wc -l)
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  crashes=$((after - before))
  if [[ $status -ne 0 && $crashes -eq 0 ]]; then crashes=1; fi  # died without an artifact
  if [[ $crashes -ne 0 ]]; then
    failed=1
    echo "$target: see $log; the input is in $artifacts/" >&2
    grep -m 3 -E "ERROR|runtime error|fuzz check failed" "$log" >&2 || true
    # The input itself, so a CI log alone tells what it was.
    for a in $(find "$artifacts" -type f -newer "$log.start" 2>/dev/null | head -3); do
      echo "$target: input $a ($(stat -c %s "$a") bytes): $(head -c 512 "$a" | od -An -v -tx1 | tr -d '\n' | head -c 1600)" >&2
    done
  fi
  printf '{"target": "%s", "runs": %s, "crashes": %d, "seconds": %d, "corpus": "%s", "artifacts": "%s"}\n' \
    "$target" "${runs:-0}" "$crashes" "$seconds" "$corpus" "$artifacts"
done
exit $failed
