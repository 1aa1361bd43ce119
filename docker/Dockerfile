# c2g: build on Debian 12 with the project's install script, then a runtime stage with the shared libraries only
# (no compiler), run as the unprivileged user c2g. scripts/test_container.sh builds and runs it.
#   docker build -f docker/Dockerfile -t c2g .
#   podman build --format docker --network host -f docker/Dockerfile -t c2g .   # docker format keeps HEALTHCHECK
#   docker run --rm --network host -e C2G_DOMAIN_ID=0 c2g
# DDS stays on loopback UDP (shared memory is off by default; with it, Fast DDS 2.9's 0644 files would let the
# container's user and a host user discover each other but exchange no sample). Containers of this image share a uid
# and may use shared memory between them with -e C2G_DDS_SHM=1 --ipc host.

FROM debian:12 AS build
ENV DEBIAN_FRONTEND=noninteractive
COPY scripts/install_deps.sh /tmp/install_deps.sh
# The same script as the README (build dependencies, cmake, g++, ninja, Java for fastddsgen).
RUN bash /tmp/install_deps.sh && apt-get clean && rm -rf /var/lib/apt/lists/*
WORKDIR /src
# The context holds the sources the image needs only (.dockerignore): docs, tests and other helpers' edits there
# do not invalidate this layer.
COPY . .
RUN cmake -S . -B /build -G Ninja -DCMAKE_BUILD_TYPE=Release -DC2G_BUILD_TESTS=OFF -DC2G_BUILD_BENCHMARKS=OFF \
      -DC2G_BUILD_PYTHON=OFF -DC2G_BUILD_TRAINING=OFF \
    && cmake --build /build -j"$(nproc)" --target c2g c2g-server c2g-discovery \
    && cmake --install /build --prefix /opt/c2g --component c2g_client \
    && install -D -s /build/lib/libc2g_render.so.0 /opt/c2g/lib/libc2g_render.so.0 \
    && install -D -s /build/bin/c2g /opt/c2g/bin/c2g && install -D -s /build/bin/c2g-server /opt/c2g/bin/c2g-server \
    && install -D -s /build/bin/c2g-discovery /opt/c2g/bin/c2g-discovery \
    && mkdir -p /opt/c2g/share/c2g && cp -r models /opt/c2g/share/c2g/models \
    && install -m 755 docker/demo.sh /opt/c2g/share/c2g/demo.sh

FROM debian:12-slim AS runtime
ENV DEBIAN_FRONTEND=noninteractive
COPY scripts/install_deps.sh /tmp/install_deps.sh
# Runtime libraries only (Fast DDS, FCL, OctoMap, OpenCV core/imgproc, libpng, libjpeg, OMPL, yaml-cpp, spdlog; no
# LibTorch: the network runs in Eigen),
# and tini as PID 1: it forwards SIGTERM to c2g and reaps the health checks' processes.
RUN bash /tmp/install_deps.sh --runtime \
    && apt-get clean && rm -rf /var/lib/apt/lists/* /tmp/install_deps.sh \
    && useradd --system --uid 10001 --user-group --home-dir /var/lib/c2g --create-home --shell /usr/sbin/nologin c2g
COPY --from=build /opt/c2g /opt/c2g
ENV PATH=/opt/c2g/bin:$PATH LD_LIBRARY_PATH=/opt/c2g/lib HOME=/var/lib/c2g C2G_CACHE_DIR=/var/lib/c2g/cache \
    GLIBC_TUNABLES=glibc.malloc.mmap_threshold=4294967296:glibc.malloc.trim_threshold=4294967296
USER c2g
WORKDIR /var/lib/c2g
EXPOSE 7400-7500/udp
# Healthy while a server of the container's DDS domain (C2G_DOMAIN_ID) answers on the status topic and accepts work.
HEALTHCHECK --interval=30s --timeout=20s --start-period=20s --retries=3 CMD ["c2g", "status", "--timeout", "5"]
STOPSIGNAL SIGTERM
ENTRYPOINT ["/usr/bin/tini", "--"]
CMD ["c2g", "serve", "--robots-dir", "/opt/c2g/share/c2g/models/robots", "--models-dir", "/opt/c2g/share/c2g/models"]
