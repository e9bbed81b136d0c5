# floorwatch-server configuration for an installed server (the systemd unit
# deploy/floorwatch-server.service reads it as
# /etc/floorwatch/floorwatch-server.yaml; the layout is in deploy/README.md).
# Every key is a field of server/config.proto; an unknown key is an error.
# Relative paths are relative to this file. Flags on the command line
# override these values, except --site, which adds a site to `sites`.
listen_address: "127.0.0.1:50051"   # loopback unless TLS (or allow_insecure_remote)
models_dir: "/opt/floorwatch/models/default"
sites:
  - id: "home"
    map: "/var/lib/floorwatch/maps/home.yaml"
alert_db: "/var/lib/floorwatch/alerts.db"
workers: 2               # detector threads (one detector each)
max_queue: 32            # frames waiting for a worker, server-wide
max_sessions: 16         # concurrent Patrol streams
max_frame_bytes: 8388608 # largest request, bytes
max_fps: 30              # per session
session_idle_timeout_s: 300  # a Patrol stream silent this long is ended
drain_timeout_s: 10      # on SIGTERM
# tls:
#   cert_file: "/etc/floorwatch/server.crt"
#   key_file: "/etc/floorwatch/server.key"
#   client_ca_file: "/etc/floorwatch/clients-ca.crt"   # mTLS
# tokens_file: "/etc/floorwatch/tokens"
# Paper parameters (proto/floorwatch/v1/options.proto), only what changes:
# fusion:
#   validation_period_s: 10
#   min_detection_ratio: 0.25  # fewer false alarms for a few briefly seen people (docs/fusion.md)
# map_verification:
#   occupied_threshold: 0.30
