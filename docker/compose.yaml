# docker compose -f docker/compose.yaml up --build   (docs/deploy.md)
# The component reads the KVH 1750 on the host's serial port and publishes on DDS over the host
# network (discovery needs it); "echo" prints the Heading topic it receives.
name: gyrocompass
services:
  gyrocompass:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    image: gyrocompass:latest
    network_mode: host
    restart: on-failure
    devices:
      - "${GYROCOMPASS_DEVICE:-/dev/ttyUSB0}:/dev/ttyIMU"
    group_add:
      - dialout
    volumes:
      # your configuration (sensor_id, latitude, window, ...); read-only
      - "${GYROCOMPASS_CONFIG_FILE:-../component/config/gyrocompass.example.yaml}:/etc/gyrocompass/gyrocompass.yaml:ro"
    environment:
      GYROCOMPASS_SOURCE: "serial:///dev/ttyIMU?baud=921600"
      GYROCOMPASS_DOMAIN: "${GYROCOMPASS_DOMAIN:-0}"
      GYROCOMPASS_TETHER: "${GYROCOMPASS_TETHER:-1}"
      GYROCOMPASS_PEER: "${GYROCOMPASS_PEER:-topside.local}"
  echo:
    image: gyrocompass:latest
    depends_on:
      - gyrocompass
    network_mode: host
    entrypoint: ["/usr/bin/gyrocompass", "echo", "--topic", "Heading"]
    command: ["--domain", "${GYROCOMPASS_DOMAIN:-0}"]
    environment:
      # same tether profile; on one host the peer is this host
      CYCLONEDDS_URI: "file:///usr/share/gyrocompass/cyclonedds-tether.xml"
      GYROCOMPASS_PEER: "localhost"
    healthcheck:
      disable: true
