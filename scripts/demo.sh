#!/usr/bin/env bash
# The main job end to end on embedded defaults:
#   1. install what is missing and build (Release);
#   2. simulate the demo patrol (a Lab-B-like room, 4 people lying, seed 1,
#      30 s of sensor time so that the fusion validates every 10 s);
#   3. start floorwatch-server on loopback with models/default and the
#      patrol's occupancy map as site "demo";
#   4. stream the patrol to it, printing detections and the validated people,
#      and write a PNG of the map with the robot's path, the detections and
#      the validated people (out/demo/patrol.png);
#   5. stop the server (SIGTERM: drain, then stop).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$here/scripts/build.sh"
build="${FLOORWATCH_BUILD_DIR:-$here/build}"
fw="$build/client/floorwatch"
server="$build/server/floorwatch-server"
out="${FLOORWATCH_DEMO_DIR:-$here/out/demo}"

# Made again when the simulator's sources change (a stale patrol from an
# older simulator would show last revision's scenes).
sim_key="demo seed 1 frames 450 $(cat "$here"/core/sim/*.cc "$here"/core/sim/*.h \
  "$here"/proto/floorwatch/v1/sim_options.proto | sha256sum | cut -c1-16)"
if [ "$(cat "$out/.complete" 2>/dev/null)" != "$sim_key" ]; then
  rm -rf "$out"
  "$fw" sim --preset demo --seed 1 --frames 450 --out "$out"
  printf '%s\n' "$sim_key" > "$out/.complete"
fi

work="$(mktemp -d)"
cleanup() {
  if [ -n "${server_pid:-}" ] && kill -0 "$server_pid" 2>/dev/null; then
    kill -TERM "$server_pid" 2>/dev/null || true
    wait "$server_pid" 2>/dev/null || true
  fi
  rm -rf "$work"
}
trap cleanup EXIT

"$server" --listen 127.0.0.1:0 --port-file "$work/port" --models "$here/models/default" \
  --site "demo=$out/map.yaml" --alert-db "$work/alerts.db" >"$work/server.log" 2>&1 &
server_pid=$!
for _ in $(seq 1 300); do
  [ -s "$work/port" ] && break
  kill -0 "$server_pid" 2>/dev/null || { cat "$work/server.log" >&2; exit 1; }
  sleep 0.1
done
[ -s "$work/port" ] || { echo "demo: the server did not start" >&2; cat "$work/server.log" >&2; exit 1; }
port="$(cat "$work/port")"
echo "floorwatch-server listening on 127.0.0.1:$port (site demo, models/default)"

"$fw" stream "$out" --server "127.0.0.1:$port" --site demo --rate max --png "$out/patrol.png"
"$fw" status --server "127.0.0.1:$port" || true
echo "ground truth (people.txt):"
grep -v '^#' "$out/people.txt" | sed 's/^/  person /'
echo "picture: $out/patrol.png"
