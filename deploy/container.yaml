# floorwatch-server configuration inside the container (deploy/Dockerfile
# copies it to /etc/floorwatch/floorwatch-server.yaml). Every key is a
# field of server/config.proto; flags given to `docker run` override it.
#
# No site is listed: give each one with --site ID=MAP_YAML (a nav2 map in
# the /var/lib/floorwatch volume). The server listens on every interface of
# the container, so it refuses to start without TLS (--tls-cert/--tls-key,
# files mounted read-only) unless told --allow-insecure-remote (for a
# private network only).
listen_address: "0.0.0.0:50051"
models_dir: "/opt/floorwatch/models/default"
alert_db: "/var/lib/floorwatch/alerts.db"
workers: 2
max_queue: 32
max_sessions: 16
max_frame_bytes: 8388608
max_fps: 30
drain_timeout_s: 8        # docker stop waits 10 s before SIGKILL
