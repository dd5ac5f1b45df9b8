#!/usr/bin/env bash
# scripts/sanitize.sh address|thread [BUILD_DIR] [--targets "T..."] [-- CTEST_ARGS...]
#
# Builds Petrel with a sanitizer into BUILD_DIR (default build/asan or
# build/tsan): 'address' is AddressSanitizer + UndefinedBehaviorSanitizer (any
# undefined behaviour is an error), 'thread' is ThreadSanitizer. Then runs
# ctest there, by default every test but the ones that build or fuzz another
# tree (-LE 'fuzz' -E 'find_package|clang_format'); CTEST_ARGS replace that
# selection, e.g. `-- -L unit`. --targets builds only those targets (and what
# they need) and, without CTEST_ARGS, runs each of them that is a test program
# (bin/tests/NAME) instead of ctest. Our code and tests are instrumented, the Debian
# libraries (Fast DDS, MuJoCo, OpenCV) are not: reports inside them are
# suppressed (tests/sanitize/*.supp), reports in Petrel's frames are errors.
# Exits with ctest's status; the reports are in BUILD_DIR/Testing/Temporary
# and each failing test's output. docs/hardening.md has the runs and costs.
set -euo pipefail

usage() {
  echo "usage: $0 address|thread [BUILD_DIR] [--targets \"T...\"] [-- CTEST_ARGS...]" >&2
  exit 2
}
[[ $# -ge 1 ]] || usage
kind=$1
shift
case $kind in
  address) default_dir=build/asan ;;
  thread) default_dir=build/tsan ;;
  *) echo "$0: sanitizer '$kind' is not one of: address, thread" >&2; usage ;;
esac
src=$(cd "$(dirname "$0")/.." && pwd)
build=$default_dir
if [[ $# -gt 0 && $1 != -- && $1 != --targets ]]; then build=$1; shift; fi
[[ $build = /* ]] || build=$src/$build
targets=()
if [[ $# -gt 0 && $1 == --targets ]]; then
  [[ $# -ge 2 ]] || usage
  read -r -a targets <<<"$2"
  shift 2
fi
ctest_args=(-LE fuzz -E 'find_package|clang_format')
ctest_given=0
if [[ $# -gt 0 ]]; then
  [[ $1 == -- ]] || usage
  shift
  if [[ $# -gt 0 ]]; then ctest_args=("$@"); ctest_given=1; fi
fi

launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
mkdir -p "$build/Testing"
cmake -S "$src" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPETREL_SANITIZE="$kind" \
  -DPETREL_BUILD_TESTS=ON -DPETREL_BUILD_BENCH=OFF "${launcher[@]}" >/dev/null
if [[ ${#targets[@]} -gt 0 ]]; then
  cmake --build "$build" -j "${PETREL_JOBS:-$(nproc)}" --target "${targets[@]}"
else
  cmake --build "$build" -j "${PETREL_JOBS:-$(nproc)}"
fi

supp=$src/tests/sanitize
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# fast_unwind_on_malloc=0: the Debian libraries have no frame pointers, so the
# fast unwinder stops at their first frame and a leak in OpenCV's video
# plugins shows only libusb or an unloaded module; the full unwinder reaches
# the libopencv_ frame lsan.supp names. new_delete_type_mismatch=0: Fast DDS
# 2.9 deletes its statistics writer's 88-byte listener as the 56-byte base
# (allocated in StatisticsWriterImpl(), freed in ~RTPSWriter(), no Petrel
# frame between), in every test that deletes a DataWriter or DataReader;
# ASan cannot suppress this by library. Petrel's own code is held to it by
# -Wdelete-non-virtual-dtor (in -Wall, an error in CI).
export ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:detect_stack_use_after_return=0:fast_unwind_on_malloc=0:new_delete_type_mismatch=0
# With fast_unwind_on_malloc=0, ASan's malloc unwinds through libgcc; Mesa's
# llvmpipe JIT allocates while it registers its EH frames under libgcc's
# unwinder lock, and the unwind inside that allocation waits for the same
# lock: the renderers (sim-camera-video, simworld's cameras) hang. softpipe
# renders without a JIT (slower, the same pixels).
if [[ $kind == address ]]; then export GALLIUM_DRIVER=softpipe; fi
export LSAN_OPTIONS=suppressions=$supp/lsan.supp:print_suppressions=0
# ignore_noninstrumented_modules=1: Fast DDS's own threads (started by
# create_participant) write and read std::string storage through libstdc++'s
# out-of-line code; uninstrumented, TSan sees only those libstdc++ frames and
# reports races with no Petrel frame (11 in record_replay_test's robots and
# recorder). Interceptors called from uninstrumented modules are not checked;
# Petrel's instrumented code is.
export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=$supp/tsan.supp:print_suppressions=0:ignore_noninstrumented_modules=1
cd "$build"
if [[ ${#targets[@]} -gt 0 && $ctest_given -eq 0 ]]; then
  failed=()
  for t in "${targets[@]}"; do
    [[ -x bin/tests/$t ]] || continue
    if bin/tests/"$t" >"Testing/$t.log" 2>&1; then
      echo "$t: passed ($(grep -m1 -o '[0-9]* tests\? from [0-9]* test suites\? ran' "Testing/$t.log"))"
    else
      failed+=("$t")
      echo "$t: FAILED (Testing/$t.log)"
      grep -m 5 -E "ERROR: |runtime error|SUMMARY|WARNING: ThreadSanitizer" "Testing/$t.log" || true
    fi
  done
  echo "${#failed[@]} of the test programs failed: ${failed[*]}"
  [[ ${#failed[@]} -eq 0 ]]
  exit
fi
ctest --output-on-failure --timeout 1500 -j "${PETREL_TEST_JOBS:-2}" "${ctest_args[@]}"
