#!/usr/bin/env bash
# Builds deploy/Dockerfile and checks the images at run time, with their
# own programs only (nothing built on the host is used): the server runs
# from the default image, the clients from --target full.
#
#   1. both images build from the repository root (the default, the server's
#      alone, and --target full, with the client) and run as `floorwatch`;
#      the server's holds no client and no VTK;
#   2. without TLS and without --allow-insecure-remote it refuses to start
#      (exit 2, naming the reason);
#   3. `floorwatch sim` in the image makes the demo patrol (seed 1) into the
#      volume, and the server starts on it as site `demo`: the health check
#      answers SERVING and the published port accepts connections;
#   4. a `watch` subscriber and a `stream` of the whole patrol: every frame
#      is processed, at least one person is validated, and the subscriber
#      sees a CONFIRMED event for each validated person;
#   5. Docker's HEALTHCHECK turns the container `healthy`;
#   6. `docker stop` (SIGTERM) drains and stops within Docker's 10 s, exit 0;
#   7. started again, the server takes the active alerts over from the
#      alert log in the volume;
#   8. the systemd unit, installed by deploy/README.md's commands in a
#      container with systemd as PID 1: it serves and streams, `systemctl
#      stop` stops it, a SIGKILL is restarted, a configuration error fails
#      at once without restarts. (Where Docker cannot run systemd, this step
#      says UNAVAILABLE and the rest still counts.)
#
# Usage: deploy/smoke-test.sh [--keep-image]
#
# Installs docker.io (Debian's Docker) when docker is missing and, as root,
# starts dockerd when no daemon answers (and stops it again at the end).
# The base image debian:12 is used when present, else pulled; where no
# container registry is reachable it is made with debootstrap from the
# Debian archive (minbase, with the host's apt sources). Debian's docker.io
# has no BuildKit (no buildx package), so the classic builder runs and the
# context is filtered by the repository's .dockerignore.
# Everything the test makes (containers, the volume, the images unless
# --keep-image) is removed at the end, but for what serves the next run:
# the base image debian:12 (made or pulled) and the build stage as Docker's
# cache (an untagged 3.8 GB image: `docker image prune` removes it).
# Exit 0 when every check passed, 1
# when one failed, 2 on a bad argument, 3 when no Docker daemon can run here
# (docker.io cannot be installed, dockerd does not start, or not root and
# none answers): the image was then not checked.
set -Eeuo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
keep_image=0
for arg in "$@"; do
  case "$arg" in
    --keep-image) keep_image=1 ;;
    -h|--help) sed -n '2,43p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "smoke-test: unknown argument '$arg' (see --help)" >&2; exit 2 ;;
  esac
done

tag="floorwatch-server:smoke-$$"
name="floorwatch-smoke-$$"
vol="floorwatch-smoke-$$"
work="$(mktemp -d)"
dockerd_pid=""
step() { printf '\n== %s\n' "$*"; }
unavailable() { printf 'smoke-test UNAVAILABLE (the image was not checked): %s\n' "$*" >&2; exit 3; }
ok() { printf 'ok: %s\n' "$*"; }
fail() {
  printf 'smoke-test FAILED: %s\n' "$*" >&2
  if docker inspect "$name" >/dev/null 2>&1; then
    echo "--- server log:" >&2
    docker logs "$name" 2>&1 | tail -n 30 >&2
  fi
  exit 1
}
# A command that fails outside a check is a failure too (exit 1, with the
# line), not its own exit status.
trap 'fail "line $LINENO: a command exited $?"' ERR
cleanup() {
  docker rm -f -v "$name" "$name-watch" "$name-systemd" >/dev/null 2>&1 || true
  docker volume rm "$vol" >/dev/null 2>&1 || true
  docker image rm "$tag-systemd" >/dev/null 2>&1 || true
  if [ "$keep_image" = 0 ]; then docker image rm "$tag" "$tag-full" >/dev/null 2>&1 || true; fi
  if [ -n "$dockerd_pid" ]; then
    kill "$dockerd_pid" 2>/dev/null || true
    wait "$dockerd_pid" 2>/dev/null || true
  fi
  rm -rf "$work" || true
}
trap cleanup EXIT

as_root() { if [ "$(id -u)" = 0 ]; then "$@"; else sudo "$@"; fi; }

step "docker"
install_docker() {
  echo "installing docker.io (Debian's Docker)"
  { as_root apt-get update -q && as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -q docker.io; } \
    >"$work/apt.log" 2>&1 ||
    { tail -n 20 "$work/apt.log" >&2; unavailable "apt-get install docker.io failed"; }
}
command -v docker >/dev/null 2>&1 || install_docker
if ! docker info >/dev/null 2>&1; then
  [ "$(id -u)" = 0 ] || unavailable "no Docker daemon answers; start one (systemctl start docker) or run as root"
  command -v dockerd >/dev/null 2>&1 || [ -x /usr/sbin/dockerd ] || install_docker
  echo "starting dockerd (log: $work/dockerd.log)"
  "$(command -v dockerd || echo /usr/sbin/dockerd)" >"$work/dockerd.log" 2>&1 &
  dockerd_pid=$!
  for _ in $(seq 1 60); do docker info >/dev/null 2>&1 && break; sleep 0.5; done
  docker info >/dev/null 2>&1 || { tail -n 20 "$work/dockerd.log" >&2; unavailable "dockerd did not start"; }
fi
ok "$(docker version --format 'Docker client {{.Client.Version}}, daemon {{.Server.Version}}')"

step "base image debian:12"
if docker image inspect debian:12 >/dev/null 2>&1; then
  ok "debian:12 is present"
elif timeout 120 docker pull -q debian:12 >"$work/pull.log" 2>&1; then
  ok "debian:12 pulled"
else
  echo "no registry answered ($(tail -n 1 "$work/pull.log")); making debian:12 with debootstrap"
  command -v debootstrap >/dev/null 2>&1 ||
    { as_root apt-get update -q && as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -q debootstrap; } \
      >"$work/apt.log" 2>&1 ||
    fail "apt-get install debootstrap failed"
  rootfs="$work/rootfs"
  as_root debootstrap --variant=minbase bookworm "$rootfs" http://deb.debian.org/debian \
    >"$work/debootstrap.log" 2>&1 || { tail -n 20 "$work/debootstrap.log" >&2; fail "debootstrap failed"; }
  # The host's apt sources (the archive, updates and security), as in
  # Docker's own debian:12; no package lists or downloaded packages.
  if [ -f /etc/apt/sources.list.d/debian.sources ]; then
    as_root cp /etc/apt/sources.list.d/debian.sources "$rootfs/etc/apt/sources.list.d/"
    as_root rm -f "$rootfs/etc/apt/sources.list"
  fi
  as_root rm -rf "$rootfs/var/lib/apt/lists/"* "$rootfs/var/cache/apt/archives/"*.deb
  as_root tar -C "$rootfs" -c . | docker import - debian:12 >/dev/null
  as_root rm -rf "$rootfs"
  ok "debian:12 made with debootstrap and imported"
fi

step "1. build"
start=$SECONDS
docker build -f "$here/deploy/Dockerfile" -t "$tag" "$here" >"$work/build.log" 2>&1 ||
  { tail -n 40 "$work/build.log" >&2; fail "docker build failed"; }
context="$(grep -m1 'Sending build context' "$work/build.log" | sed 's/.*Docker daemon *//' || true)"
docker build -f "$here/deploy/Dockerfile" --target full -t "$tag-full" "$here" >"$work/build-full.log" 2>&1 ||
  { tail -n 40 "$work/build-full.log" >&2; fail "docker build --target full failed"; }
size="$(docker image inspect --format '{{.Size}}' "$tag")"
size_full="$(docker image inspect --format '{{.Size}}' "$tag-full")"
ok "built in $((SECONDS - start)) s (context ${context:-?}): the server's image $((size / 1000000)) MB, --target full $((size_full / 1000000)) MB"
for image in "$tag" "$tag-full"; do
  user="$(docker image inspect --format '{{.Config.User}}' "$image")"
  [ "$user" = floorwatch ] || fail "$image runs as '$user', not floorwatch"
done
ok "both run as user floorwatch"
# The server's image has the server and its health check, not the client
# nor the VTK that the client's PCD reader loads.
docker run --rm --entrypoint sh "$tag" -c \
  'command -v floorwatch-server && command -v floorwatch-health && ! command -v floorwatch &&
   ! ls /usr/lib/*/libvtk* >/dev/null 2>&1 && ! ls /usr/lib/*/libpcl_io* >/dev/null 2>&1 &&
   ls /usr/lib/*/libpcl_common* >/dev/null' >/dev/null ||
  fail "the server's image holds the client or VTK, or lacks floorwatch-health"
ok "the server's image: floorwatch-server and floorwatch-health, no client, no VTK, no PCL I/O"

step "2. no TLS, no --allow-insecure-remote"
rc=0
docker run --rm "$tag" >"$work/insecure.log" 2>&1 || rc=$?
[ "$rc" = 2 ] || { cat "$work/insecure.log" >&2; fail "expected exit 2, got $rc"; }
grep -q "is not loopback and TLS is off" "$work/insecure.log" ||
  { cat "$work/insecure.log" >&2; fail "the refusal does not name the reason"; }
ok "refused, exit 2: $(tail -n 1 "$work/insecure.log" | cut -c1-120)..."

step "3. the demo patrol and the server"
docker volume create "$vol" >/dev/null
client() {  # runs the image's floorwatch client in the server's network namespace
  docker run --rm --network "container:$name" -v "$vol:/var/lib/floorwatch" --entrypoint floorwatch "$tag-full" "$@"
}
# The simulator's body mesh is the shared MakeHuman one (not in the image).
mesh="$here/../shared/data/meshes/makehuman"
[ -f "$mesh/base.obj" ] || fail "no $mesh/base.obj (../shared beside the checkout)"
docker run --rm -v "$vol:/var/lib/floorwatch" -v "$(realpath "$mesh"):/mesh:ro" --entrypoint sh "$tag-full" -c \
  'echo "body: {mesh_dir: /mesh}" >/tmp/sim.yaml &&
   floorwatch sim --preset demo --seed 1 --frames 450 --config /tmp/sim.yaml --out /var/lib/floorwatch/demo' \
  >"$work/sim.log" 2>&1 ||
  { tail -n 20 "$work/sim.log" >&2; fail "floorwatch sim in the image failed"; }
ok "demo patrol simulated in the volume ($(docker run --rm -v "$vol:/d" --entrypoint sh "$tag" -c 'grep -vc "^#" /d/demo/people.txt') people)"
docker run -d --name "$name" -p 127.0.0.1::50051 -v "$vol:/var/lib/floorwatch" "$tag" \
  --site demo=/var/lib/floorwatch/demo/map.yaml --allow-insecure-remote >/dev/null
up=0
for _ in $(seq 1 60); do
  if client status --health --timeout 2 --server 127.0.0.1:50051 >"$work/health.log" 2>&1; then up=1; break; fi
  [ "$(docker inspect --format '{{.State.Running}}' "$name")" = true ] || fail "the server exited"
  sleep 1
done
[ "$up" = 1 ] || fail "no SERVING within 60 s: $(cat "$work/health.log")"
ok "health: $(cat "$work/health.log")"
# Through the published port, from the host's network (Docker's proxy
# accepts TCP on it even with nothing behind, so a real call is made).
hostport="$(docker port "$name" 50051/tcp | head -n 1)"
docker run --rm --network host --entrypoint floorwatch-health "$tag" --timeout 5 --server "$hostport" \
  >"$work/hostport.log" 2>&1 || fail "the published port $hostport: $(cat "$work/hostport.log")"
ok "through the published port $hostport: $(cat "$work/hostport.log")"

step "4. watch and stream"
docker run -d --name "$name-watch" --network "container:$name" --entrypoint floorwatch "$tag-full" \
  watch --server 127.0.0.1:50051 --site demo >/dev/null
sleep 1
client stream /var/lib/floorwatch/demo --server 127.0.0.1:50051 --site demo --rate max 2>/dev/null |
  tr '\r' '\n' | grep -v '^\[' >"$work/stream.log" || { cat "$work/stream.log" >&2; fail "stream failed"; }
grep -q '^streamed 450/450 frames' "$work/stream.log" || { cat "$work/stream.log" >&2; fail "not every frame was streamed"; }
validated="$(sed -n 's/^validated people: \([0-9]*\).*/\1/p' "$work/stream.log")"
[ "${validated:-0}" -ge 1 ] || { cat "$work/stream.log" >&2; fail "no person validated"; }
ok "$(grep '^streamed' "$work/stream.log")"
ok "validated people: $validated"
# Each validated person (an alert id of stream's summary) reaches the
# subscriber as a CONFIRMED event of that id (waiting up to 15 s for it).
ids="$(sed -n 's/^  \([^ ]*\) at (.*detections$/\1/p' "$work/stream.log")"
[ "$(echo "$ids" | grep -c . || true)" = "$validated" ] || { cat "$work/stream.log" >&2; fail "the summary lists no alert id per person"; }
missing="$ids"
for _ in $(seq 1 30); do
  docker logs "$name-watch" >"$work/watch.log" 2>&1
  missing="$(for id in $ids; do grep -q " CONFIRMED $id " "$work/watch.log" || echo "$id"; done)"
  [ -z "$missing" ] && break
  sleep 0.5
done
[ -z "$missing" ] || { cat "$work/watch.log" >&2; fail "the subscriber saw no CONFIRMED event of: $missing"; }
ok "the subscriber saw a CONFIRMED event of each: $(echo $ids)"
docker rm -f -v "$name-watch" >/dev/null

step "5. Docker's health check"
health=""
for _ in $(seq 1 50); do  # the first check runs 30 s after the start
  health="$(docker inspect --format '{{.State.Health.Status}}' "$name")"
  [ "$health" = healthy ] && break
  [ "$health" = unhealthy ] && break
  sleep 1
done
[ "$health" = healthy ] || fail "container health is '$health'"
ok "container healthy"

step "6. docker stop"
start_ms=$(($(date +%s%N) / 1000000))
docker stop "$name" >/dev/null
took="$(awk -v ms="$(($(date +%s%N) / 1000000 - start_ms))" 'BEGIN {printf "%.1f", ms / 1000}')"
code="$(docker inspect --format '{{.State.ExitCode}}' "$name")"
[ "$code" = 0 ] || fail "exit code $code after docker stop"
docker logs "$name" 2>&1 | grep -q 'draining' || fail "the server did not drain"
awk -v t="$took" 'BEGIN {exit !(t < 10)}' || fail "docker stop took $took s (docker kills at 10 s)"
ok "stopped in $took s, exit 0, drained"

step "7. restart on the same volume"
docker start "$name" >/dev/null
up=0
for _ in $(seq 1 60); do
  if client status --server 127.0.0.1:50051 >"$work/status.log" 2>&1; then up=1; break; fi
  sleep 1
done
[ "$up" = 1 ] || fail "the restarted server does not answer"
taken="$(sed -n 's/^alerts taken over from an earlier server run.*: \([0-9]*\)$/\1/p' "$work/status.log")"
[ "${taken:-0}" -ge "$validated" ] || { cat "$work/status.log" >&2; fail "alerts taken over: ${taken:-none}"; }
ok "alerts taken over from the log in the volume: $taken"

step "8. the systemd unit, installed as deploy/README.md says, under systemd"
docker stop "$name" >/dev/null
# The image plus systemd as PID 1: a Debian 12 host with the runtime
# packages, the programs in /usr/local/bin and the models in
# /opt/floorwatch/models, as the README's install commands leave them.
docker build -t "$tag-systemd" - >"$work/systemd-build.log" 2>&1 <<DOCKERFILE ||
FROM $tag-full
USER root
RUN export DEBIAN_FRONTEND=noninteractive && apt-get update \\
 && apt-get install -y --no-install-recommends systemd systemd-sysv && rm -rf /var/lib/apt/lists/*
ENTRYPOINT []
CMD ["/lib/systemd/systemd"]
DOCKERFILE
  { tail -n 20 "$work/systemd-build.log" >&2; fail "the image with systemd did not build"; }
systemd_ok=0
# systemd needs the cgroup tree: read-only under cgroup v1 (as measured
# here); under v2 the host's namespace, writable (not measured here).
if [ "$(docker info --format '{{.CgroupVersion}}' 2>/dev/null)" = 2 ]; then
  cgroup_opts=(--cgroupns=host -v /sys/fs/cgroup:/sys/fs/cgroup:rw)
else
  cgroup_opts=(-v /sys/fs/cgroup:/sys/fs/cgroup:ro)
fi
if docker run -d --name "$name-systemd" --cap-add SYS_ADMIN --security-opt seccomp=unconfined \
     "${cgroup_opts[@]}" --tmpfs /run --tmpfs /run/lock \
     -v "$vol:/smoke:ro" -v "$here/deploy:/deploy:ro" "$tag-systemd" >"$work/systemd-run.log" 2>&1; then
  # Until systemd has made its bus, systemctl says "Failed to connect to bus".
  for _ in $(seq 1 60); do
    state="$(timeout 10 docker exec "$name-systemd" systemctl is-system-running --wait 2>&1 || true)"
    case "$state" in running|degraded) systemd_ok=1; break ;; esac
    sleep 1
  done
else
  state="$(cat "$work/systemd-run.log")"
fi
if [ "$systemd_ok" = 0 ]; then
  # Not a failure of the unit: this machine's Docker cannot run systemd as
  # a container's PID 1 (it needs CAP_SYS_ADMIN and the cgroup tree).
  echo "UNAVAILABLE: systemd does not run in a container here ($state); the unit was not checked"
  systemd_checked=0
else
  systemd_checked=1
  sd() { docker exec "$name-systemd" sh -c "$1"; }
  sd 'set -e
    install -D -m 644 /deploy/floorwatch-server.yaml /etc/floorwatch/floorwatch-server.yaml
    id floorwatch >/dev/null 2>&1 || useradd --system --home-dir /var/lib/floorwatch --shell /usr/sbin/nologin floorwatch
    install -d -o floorwatch -g floorwatch /var/lib/floorwatch/maps
    install -o floorwatch -g floorwatch -m 644 /smoke/demo/map.yaml /var/lib/floorwatch/maps/home.yaml
    install -o floorwatch -g floorwatch -m 644 /smoke/demo/$(sed -n "s/^image: *//p" /smoke/demo/map.yaml) /var/lib/floorwatch/maps/
    install -m 644 /deploy/floorwatch-server.service /etc/systemd/system/
    systemctl daemon-reload && systemctl enable --now floorwatch-server' >"$work/systemd-install.log" 2>&1 ||
    { cat "$work/systemd-install.log" >&2; fail "the README's install commands failed"; }
  up=0
  for _ in $(seq 1 60); do
    sd 'floorwatch status --health --timeout 2 --server 127.0.0.1:50051' >/dev/null 2>&1 && { up=1; break; }
    sleep 1
  done
  [ "$up" = 1 ] || { sd 'systemctl status floorwatch-server --no-pager' >&2 || true; fail "the unit's server does not answer"; }
  ok "systemctl enable --now: $(sd 'systemctl is-active floorwatch-server'), SERVING on 127.0.0.1:50051 as $(sd 'stat -c %U /proc/$(systemctl show -p MainPID --value floorwatch-server)')"
  sd 'floorwatch stream /smoke/demo --server 127.0.0.1:50051 --site home --rate max 2>/dev/null' |
    tr '\r' '\n' | grep '^validated people' >"$work/systemd-stream.log" || fail "stream to the unit's server failed"
  n="$(sed -n 's/^validated people: \([0-9]*\).*/\1/p' "$work/systemd-stream.log")"
  [ "${n:-0}" -ge 1 ] || fail "the unit's server validated nobody: $(cat "$work/systemd-stream.log")"
  ok "stream: $(cat "$work/systemd-stream.log")"
  sd 'systemctl stop floorwatch-server'
  [ "$(sd 'systemctl is-active floorwatch-server' || true)" = inactive ] || fail "systemctl stop left it $(sd 'systemctl is-active floorwatch-server')"
  sd 'journalctl -u floorwatch-server --no-pager' | grep -q 'floorwatch-server: stopped' || fail "no 'stopped' in the journal"
  ok "systemctl stop: inactive, the journal says it stopped"
  sd 'systemctl start floorwatch-server; sleep 2; kill -9 $(systemctl show -p MainPID --value floorwatch-server)'
  restarted=0
  for _ in $(seq 1 20); do
    [ "$(sd 'systemctl show -p NRestarts --value floorwatch-server')" -ge 1 ] &&
      [ "$(sd 'systemctl is-active floorwatch-server' || true)" = active ] && { restarted=1; break; }
    sleep 1
  done
  [ "$restarted" = 1 ] || fail "not restarted after kill -9"
  ok "killed (SIGKILL): restarted by systemd (Restart=on-failure)"
  # A configuration error (exit 2) is not retried: failed at once, with the
  # server's message in the journal.
  sd 'sed -i "s/^max_fps: .*/max_fps: 1e300/" /etc/floorwatch/floorwatch-server.yaml; systemctl reset-failed floorwatch-server;
      systemctl restart floorwatch-server || true; sleep 3'
  state="$(sd 'systemctl is-active floorwatch-server' || true)"
  restarts="$(sd 'systemctl show -p NRestarts --value floorwatch-server')"
  [ "$state" = failed ] && [ "$restarts" = 0 ] || fail "a bad config left the unit $state after $restarts restarts"
  sd 'journalctl -u floorwatch-server --no-pager' >"$work/journal.log"
  grep -q 'INVALID_ARGUMENT: config: max_fps = 1e+300' "$work/journal.log" ||
    { tail -n 5 "$work/journal.log" >&2; fail "the journal does not give the config error"; }
  ok "a bad config: failed at once (no restart, RestartPreventExitStatus=2), the journal names max_fps"
fi

if [ "$systemd_checked" = 1 ]; then
  printf '\nsmoke-test: every check passed (images %s, %s-full)\n' "$tag" "$tag"
else
  printf '\nsmoke-test: every check passed but the systemd unit, which could not run here (images %s, %s-full)\n' "$tag" "$tag"
fi
