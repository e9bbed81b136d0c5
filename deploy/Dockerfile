# floorwatch-server on Debian 12, from Debian's packages only. Built and
# checked at run time by deploy/smoke-test.sh (deploy/README.md has its
# figures). Two images:
#   (default)     floorwatch-server and floorwatch-health (the HEALTHCHECK):
#                 the server's runtime only, no PCL I/O, no VTK;
#   --target full the same plus the `floorwatch` client (sim, stream, watch,
#                 status, ...), whose PCD reader (libpcl_io) loads VTK 9.1.
# (Debian's docker.io has only the classic builder, which builds every stage
# up to the target: a plain build makes the full stage too, then tags the
# last, the server's.)
#
# Build from the repository root (the context is the whole checkout; the
# root's .dockerignore keeps build trees and out/ out of it):
#   docker build -f deploy/Dockerfile -t floorwatch-server .
#   docker build -f deploy/Dockerfile --target full -t floorwatch-server:full .
# Run (maps and the alert log in a volume; see deploy/README.md):
#   docker run -p 50051:50051 -v floorwatch:/var/lib/floorwatch floorwatch-server \
#       --site home=/var/lib/floorwatch/maps/home.yaml --allow-insecure-remote

FROM debian:12 AS build
COPY scripts/install-deps.sh /tmp/install-deps.sh
RUN bash /tmp/install-deps.sh && rm -rf /var/lib/apt/lists/*
COPY . /src
RUN cmake -S /src -B /build -G Ninja -DCMAKE_BUILD_TYPE=Release \
 && ninja -C /build floorwatch-server floorwatch-health floorwatch \
 && bash /src/deploy/runtime-packages.sh /build/server/floorwatch-server /build/client/floorwatch-health \
      > /build/server-packages.txt \
 && bash /src/deploy/runtime-packages.sh /build/client/floorwatch > /build/client-packages.txt

# The server's image. Exactly the packages whose libraries the programs
# load (ldd + dpkg in the build stage), so the list cannot drift.
FROM debian:12 AS runtime
COPY --from=build /build/server-packages.txt /tmp/runtime-packages.txt
RUN export DEBIAN_FRONTEND=noninteractive \
 && apt-get update \
 && xargs -a /tmp/runtime-packages.txt apt-get install -y --no-install-recommends \
 && rm -rf /var/lib/apt/lists/* /tmp/runtime-packages.txt \
 && useradd --system --home-dir /var/lib/floorwatch --shell /usr/sbin/nologin floorwatch \
 && mkdir -p /var/lib/floorwatch/maps \
 && chown -R floorwatch:floorwatch /var/lib/floorwatch
COPY --from=build /build/server/floorwatch-server /build/client/floorwatch-health /usr/local/bin/
COPY --from=build /src/models /opt/floorwatch/models
COPY deploy/container.yaml /etc/floorwatch/floorwatch-server.yaml
USER floorwatch
WORKDIR /var/lib/floorwatch
VOLUME /var/lib/floorwatch
EXPOSE 50051
# SIGTERM drains (in-flight frames finish, up to drain_timeout_s = 8 s in
# container.yaml), inside docker stop's default 10 s.
STOPSIGNAL SIGTERM
# The standard health service (no token needed); plaintext on loopback.
# With TLS, set FLOORWATCH_HEALTH_ARGS="--tls-ca /etc/floorwatch/tls/ca.crt"
# (the server certificate must then name 127.0.0.1).
ENV FLOORWATCH_HEALTH_ARGS=""
HEALTHCHECK --interval=30s --timeout=10s --start-period=60s --retries=3 \
  CMD floorwatch-health --timeout 5 --server 127.0.0.1:50051 $FLOORWATCH_HEALTH_ARGS
# Arguments given to `docker run` are added after the config (flags
# override the file): --site ID=MAP_YAML, --tls-cert/--tls-key,
# --tokens-file, --allow-insecure-remote, ...
ENTRYPOINT ["/usr/local/bin/floorwatch-server", "--config", "/etc/floorwatch/floorwatch-server.yaml"]

# --target full: the server's image plus the floorwatch client.
FROM runtime AS full
USER root
COPY --from=build /build/client-packages.txt /tmp/client-packages.txt
RUN export DEBIAN_FRONTEND=noninteractive \
 && apt-get update \
 && xargs -a /tmp/client-packages.txt apt-get install -y --no-install-recommends \
 && rm -rf /var/lib/apt/lists/* /tmp/client-packages.txt
COPY --from=build /build/client/floorwatch /usr/local/bin/
USER floorwatch

# The default (last) stage: the server's image alone.
FROM runtime AS server
