# floorwatch-server on Debian 12 with the distribution's packages only.
# Not built by the tests; the runtime package list follows Debian 12 names.
FROM debian:12 AS build
COPY scripts/install-deps.sh /tmp/install-deps.sh
RUN bash /tmp/install-deps.sh
COPY . /src
RUN cmake -S /src -B /build -G Ninja -DCMAKE_BUILD_TYPE=Release \
 && ninja -C /build floorwatch-server floorwatch

FROM debian:12
RUN apt-get update && apt-get install -y --no-install-recommends \
      libgrpc++1.51 libprotobuf32 libsqlite3-0 libyaml-cpp0.7 libpcl-common1.13 \
      libpcl-io1.13 libpcl-filters1.13 libpcl-segmentation1.13 libpcl-features1.13 \
      libpcl-kdtree1.13 libpcl-search1.13 libpcl-sample-consensus1.13 libpcl-octree1.13 \
      libsvm3 libpng16-16 libembree3-3 \
 && rm -rf /var/lib/apt/lists/*
COPY --from=build /build/server/floorwatch-server /build/client/floorwatch /usr/local/bin/
COPY --from=build /src/models /opt/floorwatch/models
# Listens on all interfaces inside the container: put TLS in the config, or
# pass --allow-insecure-remote only on a private network.
EXPOSE 50051
ENTRYPOINT ["/usr/local/bin/floorwatch-server"]
CMD ["--config", "/etc/floorwatch/floorwatch-server.yaml"]
