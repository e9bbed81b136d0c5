#!/usr/bin/env bash
# The main job end to end on embedded defaults: install what is missing,
# build, and run floorwatch over the data beside the checkout.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$here/scripts/build.sh"
build="${FLOORWATCH_BUILD_DIR:-$here/build}"
shared="${FLOORWATCH_SHARED_DIR:-$here/../shared}"
"$build/client/floorwatch" info "$shared/data/real"
