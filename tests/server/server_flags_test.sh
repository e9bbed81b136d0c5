#!/usr/bin/env bash
# floorwatch-server's numeric flags out of range: each is refused before
# anything starts (non-zero exit, the flag and its range named).
set -u
server="$1"
fail=0
expect_refused() {  # expect_refused PATTERN ARGS...
  local pattern="$1"; shift
  local out rc
  out="$(timeout 10 "$server" "$@" 2>&1)"; rc=$?
  if [ "$rc" -eq 0 ] || ! grep -q -- "$pattern" <<<"$out"; then
    echo "not refused as expected ($pattern, rc $rc): $server $*"; echo "$out"; fail=1
  fi
}
expect_refused "--workers: Value 0 not in range 1 to 256" --workers 0
expect_refused "--workers: Value -2 not in range 1 to 256" --workers -2
expect_refused "--max-sessions: Value 0 not in range" --max-sessions 0
expect_refused "--max-fps: Value -1 not in range" --max-fps -1
expect_refused "--max-frame-bytes: Value 10 not in range 1024" --max-frame-bytes 10
exit $fail
