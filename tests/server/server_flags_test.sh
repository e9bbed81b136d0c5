#!/usr/bin/env bash
# floorwatch-server's numeric flags out of range: each is refused before
# anything starts (exit 2, a usage or configuration error, with the flag
# and its range named; CLI11's own codes, 105 and up, are not used).
set -u
server="$1"
models="${2:?models folder}"
fail=0
expect_refused() {  # expect_refused PATTERN ARGS...
  local pattern="$1"; shift
  local out rc
  out="$(timeout 10 "$server" "$@" 2>&1)"; rc=$?
  if [ "$rc" -ne 2 ] || ! grep -q -- "$pattern" <<<"$out"; then
    echo "not refused as expected ($pattern, rc $rc): $server $*"; echo "$out"; fail=1
  fi
}
expect_refused "--workers: Value 0 not in range 1 to 256" --workers 0
expect_refused "--workers: Value -2 not in range 1 to 256" --workers -2
expect_refused "--max-sessions: Value 0 not in range" --max-sessions 0
expect_refused "--max-fps: Value -1 not in range" --max-fps -1
expect_refused "--max-frame-bytes: Value 10 not in range 1024" --max-frame-bytes 10
expect_refused "The following argument was not expected: --no-such-flag" --no-such-flag
if ! timeout 10 "$server" --help >/dev/null 2>&1; then echo "--help did not exit 0"; fail=1; fi
# The same limits from a config file: refused before the models load, the
# file, the key and the range named (once accepted: max_fps 1e300 was no
# limit at all).
cfg="$(mktemp -d)"
trap 'rm -rf "$cfg"' EXIT
printf 'max_fps: 1e300\n' > "$cfg/fps.yaml"
expect_refused "$cfg/fps.yaml (with the command line's flags): INVALID_ARGUMENT: config: max_fps = 1e+300, must be in 0..10000" \
  --config "$cfg/fps.yaml" --models /nonexistent
printf 'max_frame_bytes: 99999999999\n' > "$cfg/bytes.yaml"
expect_refused "max_frame_bytes = 99999999999, must be in 1024..2147483647" --config "$cfg/bytes.yaml"
mkdir "$cfg/folder.yaml"
expect_refused "folder.yaml: is a folder" --config "$cfg/folder.yaml"
# fusion: and map_verification: blocks out of range, with no site to make
# from them: refused before the models load (--models /nonexistent would
# fail later), exit 2 (they had started the server when no site was given).
printf 'fusion: {min_detection_ratio: 3}\n' > "$cfg/fusion.yaml"
expect_refused "config: fusion: FusionOptions.min_detection_ratio = 3, must be in 0..1" \
  --config "$cfg/fusion.yaml" --models /nonexistent
printf 'map_verification: {occupied_threshold: 2}\n' > "$cfg/map.yaml"
expect_refused "config: map_verification: MapVerificationOptions.occupied_threshold = 2" \
  --config "$cfg/map.yaml" --models /nonexistent
# A TLS file that is not PEM is a configuration error too (exit 2, before
# the models load; it was exit 1 after them, and the unit retried it); one
# that does not exist exits 1, as a map that cannot be opened.
: > "$cfg/empty.pem"
expect_refused "tls.cert_file '$cfg/empty.pem' is not a PEM file" \
  --tls-cert "$cfg/empty.pem" --tls-key "$cfg/empty.pem" --models /nonexistent
out="$(timeout 10 "$server" --tls-cert "$cfg/none.pem" --tls-key "$cfg/none.pem" --models /nonexistent 2>&1)"; rc=$?
if [ "$rc" -ne 1 ] || ! grep -q -- "tls.cert_file" <<<"$out"; then
  echo "a missing TLS file: expected exit 1 naming tls.cert_file (rc $rc)"; echo "$out"; fail=1
fi
# A detector: block out of range: named with its file, exit 2.
printf 'detector: {classifier: {cluster_threshold: 1e300}}\n' > "$cfg/detector.yaml"
out="$(timeout 20 "$server" --config "$cfg/detector.yaml" --models "$models" 2>&1)"; rc=$?
if [ "$rc" -ne 2 ] || ! grep -q -- "the detector: block of $cfg/detector.yaml" <<<"$out" ||
   ! grep -q -- "classifier.cluster_threshold" <<<"$out"; then
  echo "detector block not refused as expected (rc $rc)"; echo "$out"; fail=1
fi
exit $fail
