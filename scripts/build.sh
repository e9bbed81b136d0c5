#!/usr/bin/env bash
# Installs missing Debian packages, then configures and builds floorwatch in
# Release (same flags as Debian's PCL) into ${FLOORWATCH_BUILD_DIR:-build}.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$here/scripts/install-deps.sh"
build="${FLOORWATCH_BUILD_DIR:-$here/build}"
if [ ! -f "$build/build.ninja" ]; then
  cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release ${FLOORWATCH_CMAKE_ARGS:-} >/dev/null
fi
ninja -C "$build" -j "$(nproc)" ${FLOORWATCH_TARGETS:-}
