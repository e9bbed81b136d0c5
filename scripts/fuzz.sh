#!/usr/bin/env bash
# Fuzzes the decoders of outside input with libFuzzer (tests/fuzz/README.md).
#
#   scripts/fuzz.sh                      # every target, FUZZ_SECONDS (300) each
#   scripts/fuzz.sh pcd frame_request    # those targets
#   FUZZ_SECONDS=3600 scripts/fuzz.sh options
#
# Builds build-fuzz/ (or FLOORWATCH_FUZZ_BUILD_DIR) with clang, libFuzzer,
# AddressSanitizer and UBSan. Each target starts from its committed seeds
# (tests/fuzz/corpus/<target>) and grows a working corpus in
# build-fuzz/fuzz-corpus/<target>, which stays out of git; a crashing,
# leaking, timing-out (over 10 s) or memory-hungry (over 4 GiB) input is
# written to build-fuzz/fuzz-artifacts/<target>/ and fails the run. A found
# input, once fixed, is copied into tests/fuzz/corpus/<target>/ so that the
# ordinary test suite replays it (ctest -L fuzz).
# Not part of CI (the instrumented build of the targets takes about 5
# minutes on 2 cores, and a campaign as long as it is given);
# docs/service.md, "Fuzzing", has the last campaign.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
all=(sequence_files map_files image pcd model_files frame_request options patrol_stream alert_requests client_replies)
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=("${all[@]}")
for t in "${targets[@]}"; do
  case " ${all[*]} " in *" $t "*) ;; *) echo "fuzz.sh: unknown target '$t' (one of: ${all[*]})" >&2; exit 2 ;; esac
done
seconds="${FUZZ_SECONDS:-300}"
bash "$here/scripts/install-deps.sh"
if ! command -v clang++ >/dev/null || ! compgen -G "/usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a" >/dev/null; then
  sudo_cmd=""; [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get install -y --no-install-recommends clang libclang-rt-14-dev
fi
build="${FLOORWATCH_FUZZ_BUILD_DIR:-$here/build-fuzz}"
if [ ! -f "$build/build.ninja" ]; then
  CC=clang CXX=clang++ cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DFLOORWATCH_SANITIZE="address;undefined" -DFLOORWATCH_FUZZ=ON >/dev/null
fi
ninja -C "$build" -j "$(nproc)" "${targets[@]/%/_fuzz}"
export ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=1"
export LSAN_OPTIONS="suppressions=$here/tests/sanitizers/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
rc=0
for t in "${targets[@]}"; do
  work="$build/fuzz-corpus/$t"; artifacts="$build/fuzz-artifacts/$t"
  mkdir -p "$work" "$artifacts"
  echo "== $t: ${seconds} s"
  if ! (cd "$artifacts" && "$build/tests/fuzz/${t}_fuzz" -max_total_time="$seconds" -timeout=10 \
          -rss_limit_mb=4096 -print_final_stats=1 -artifact_prefix="$artifacts/" \
          "$work" "$here/tests/fuzz/corpus/$t" </dev/null 2>"$artifacts/log.txt"); then
    rc=1
  fi
  grep -E "^(stat::|Done|#[0-9]+.*DONE)|ERROR|SUMMARY" "$artifacts/log.txt" | tail -12 || true
  found=("$artifacts"/crash-* "$artifacts"/leak-* "$artifacts"/timeout-* "$artifacts"/oom-*)
  for f in "${found[@]}"; do [ -e "$f" ] && { echo "FOUND: $f"; rc=1; }; done
done
exit "$rc"
