#!/usr/bin/env bash
# The whole test suite: install what is missing, build, run every test.
# Usage: scripts/test.sh [extra ctest arguments]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$here/scripts/build.sh"
build="${FLOORWATCH_BUILD_DIR:-$here/build}"
cd "$build"
ctest --output-on-failure -j "$(nproc)" --timeout 600 "$@"
