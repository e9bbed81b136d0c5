#!/usr/bin/env bash
# Builds floorwatch with sanitizers and runs the test suite under them.
#
#   scripts/sanitize.sh address [CTEST_ARGS...]  # AddressSanitizer + UBSan, leaks checked
#   scripts/sanitize.sh thread  [CTEST_ARGS...]  # ThreadSanitizer
#   scripts/sanitize.sh thread -L 'server|client'   # the service's tests only
#
# Each has its own build folder (build-asan, build-tsan beside build/, or
# FLOORWATCH_SANITIZE_BUILD_DIR), RelWithDebInfo (-O2 -g, the flags of the
# Release build plus symbols). On the 2-core development machine a build
# takes about 25 minutes and the whole suite 15-20 minutes under ASan, so
# this is not part of CI; docs/service.md, "Sanitizers", has the last run.
# Under ASan/UBSan every report fails the test it comes from (halt_on_error;
# a leak makes the process exit non-zero); under TSan a race in the
# project's code fails the run (tests/sanitizers/tsan_triage.py).
# tests/sanitizers/*.supp hold the suppressions, each with its reason.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
kind="${1:-}"
case "$kind" in
  # gcc leaves float-cast-overflow out of -fsanitize=undefined (clang has
  # it in): a negative float converted to an unsigned type is undefined.
  address) san="address;undefined;float-cast-overflow"; dir_default="$here/build-asan" ;;
  thread)  san="thread";            dir_default="$here/build-tsan" ;;
  *) echo "usage: scripts/sanitize.sh address|thread [CTEST_ARGS...]" >&2; exit 2 ;;
esac
shift
bash "$here/scripts/install-deps.sh"
build="${FLOORWATCH_SANITIZE_BUILD_DIR:-$dir_default}"
# Configured every time, so that a folder made with other sanitizer flags
# is rebuilt with these.
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DFLOORWATCH_SANITIZE="$san" >/dev/null
# Set before the build too: gtest's test discovery runs each test binary.
supp="$here/tests/sanitizers"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# ThreadSanitizer writes its reports to files and leaves exit codes alone:
# tsan_triage.py fails the run on a race in the project's code and lists
# those wholly inside Debian's gRPC and Abseil, which are not instrumented.
tsan_logs="$build/tsan-logs"
export TSAN_OPTIONS="exitcode=0:second_deadlock_stack=1:suppressions=$supp/tsan.supp:log_path=$tsan_logs/tsan"
rm -rf "$tsan_logs"; mkdir -p "$tsan_logs"
ninja -C "$build" -j "$(nproc)"
cd "$build"
# Sanitized binaries run 2-15x slower: a longer per-test timeout.
rc=0
ctest -j "$(nproc)" --timeout 1800 --output-on-failure "$@" || rc=$?
if [ "$kind" = thread ]; then
  shopt -s nullglob
  logs=("$tsan_logs"/tsan.*)
  python3 "$supp/tsan_triage.py" "$here" "${logs[@]}" || rc=1
fi
exit "$rc"
