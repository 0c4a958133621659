# gyrocompass container image (docs/deploy.md).
#
#   docker build -f docker/Dockerfile -t gyrocompass .
#   podman build --isolation chroot --pull=never --format docker -f docker/Dockerfile -t gyrocompass .
#
# Stage 1 builds the gyrocompass executable (Release, no tests, -j$(nproc) unless JOBS is given)
# with the project's own scripts/setup.sh (--build-only: no test tools); stage 2 carries only the runtime libraries, the binary, the IDL, the default
# configuration and the tether profile, and runs as the unprivileged user "gyrocompass".
ARG BASE_IMAGE=debian:bookworm

FROM ${BASE_IMAGE} AS build
ARG JOBS=
ENV DEBIAN_FRONTEND=noninteractive
# Dependencies first (their layer is reused while only the sources change).
COPY scripts/setup.sh /src/scripts/setup.sh
RUN /src/scripts/setup.sh --build-only && rm -rf /var/lib/apt/lists/*
COPY . /src
RUN cmake -S /src -B /build -DCMAKE_BUILD_TYPE=Release -DGYROCOMPASS_BUILD_TESTS=OFF \
 && cmake --build /build --parallel "${JOBS:-$(nproc)}" --target gyrocompass \
 && strip /build/bin/gyrocompass

FROM ${BASE_IMAGE} AS runtime
ENV DEBIAN_FRONTEND=noninteractive
# Runtime libraries of the executable (ldd build/bin/gyrocompass | dpkg -S, Debian 12).
RUN apt-get update \
 && apt-get install -y --no-install-recommends \
      libddsc0debian libgeographiclib23 libyaml-cpp0.7 libspdlog1.10 libfmt9 libstdc++6 \
 && rm -rf /var/lib/apt/lists/* \
 && useradd --system --uid 10001 --user-group --groups dialout --home-dir /var/lib/gyrocompass \
      --create-home --shell /usr/sbin/nologin gyrocompass
COPY --from=build /build/bin/gyrocompass /usr/bin/gyrocompass
COPY idl/gyrocompass.idl /usr/share/gyrocompass/idl/gyrocompass.idl
COPY component/config/gyrocompass.example.yaml /etc/gyrocompass/gyrocompass.yaml
COPY packaging/cyclonedds-tether.xml /usr/share/gyrocompass/cyclonedds-tether.xml
COPY docker/entrypoint.sh /usr/bin/gyrocompass-entrypoint
COPY docker/healthcheck.sh /usr/bin/gyrocompass-healthcheck

# GYROCOMPASS_CONFIG  configuration file (mount your own over it, or point elsewhere)
# GYROCOMPASS_SOURCE  IMU source URI, overrides the config's "source" (e.g. serial:///dev/ttyUSB0)
# GYROCOMPASS_DOMAIN  DDS domain, overrides dds.domain_id
# GYROCOMPASS_TETHER  1: use the tether profile (unicast discovery to GYROCOMPASS_PEER)
# CYCLONEDDS_URI      any Cyclone configuration; wins over GYROCOMPASS_TETHER
ENV GYROCOMPASS_CONFIG=/etc/gyrocompass/gyrocompass.yaml \
    GYROCOMPASS_SOURCE= \
    GYROCOMPASS_DOMAIN= \
    GYROCOMPASS_TETHER=0 \
    GYROCOMPASS_PEER=localhost
USER gyrocompass
WORKDIR /var/lib/gyrocompass
# Healthy = this container's Health topic is seen on DDS within 5 s (end to end: process alive,
# participant up, sample loop publishing). Honoured by Docker and by podman with --format docker.
HEALTHCHECK --interval=30s --timeout=10s --start-period=10s --retries=3 \
  CMD ["/usr/bin/gyrocompass-healthcheck"]
ENTRYPOINT ["/usr/bin/gyrocompass-entrypoint"]
CMD []
