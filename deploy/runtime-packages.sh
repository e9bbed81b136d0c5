#!/usr/bin/env bash
# Prints, one per line, the Debian packages that ship the shared libraries
# the given programs load (as ldd resolves them), so an image or a host
# can install exactly the runtime of a build. Used by deploy/Dockerfile:
#
#   deploy/runtime-packages.sh build/server/floorwatch-server build/client/floorwatch
#
# Fails (exit 1, message on stderr) when a library is missing ("not found")
# or no installed package ships it. Needs ldd and dpkg-query (Debian).
set -euo pipefail
if [ $# -eq 0 ]; then
  echo "usage: runtime-packages.sh PROGRAM..." >&2
  exit 2
fi
libs="$(for program in "$@"; do
  ldd "$program" || { echo "runtime-packages: ldd failed on $program" >&2; exit 1; }
done | awk '
  /=> not found/ { print "runtime-packages: " $1 " is not found" > "/dev/stderr"; bad = 1 }
  $2 == "=>" && $3 ~ /^\// { print $3 }
  END { exit bad }' | sort -u)"
# Merged /usr: dpkg may have a file under /lib or under /usr/lib; ask for
# every spelling at once (one dpkg-query, unknown spellings are ignored).
declare -A spellings
candidates=()
for lib in $libs; do
  real="$(realpath "$lib")"
  spellings[$lib]="$lib $real ${real#/usr} /usr$real"
  candidates+=($lib "$real" "${real#/usr}" "/usr$real")
done
declare -A owner
while IFS= read -r line; do
  path="${line##*: }"
  pkgs="${line%: *}"
  owner[$path]="${pkgs//,/ }"
done < <(dpkg-query -S "${candidates[@]}" 2>/dev/null || true)
for lib in $libs; do
  found=""
  for path in ${spellings[$lib]}; do
    if [ -n "${owner[$path]:-}" ]; then found="${owner[$path]}"; break; fi
  done
  if [ -z "$found" ]; then
    echo "runtime-packages: no installed package ships $lib" >&2
    exit 1
  fi
  for pkg in $found; do echo "${pkg%%:*}"; done
done | sort -u
