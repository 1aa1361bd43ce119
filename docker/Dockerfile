# c2g: build on Debian 12 with the project's install script, then a runtime stage with the shared libraries only.
#   docker build -f docker/Dockerfile -t c2g .
#   docker run --rm --network host --ipc host -e C2G_DOMAIN_ID=0 c2g c2g serve
# (--ipc host lets Fast DDS use shared memory between containers and the host; without it, UDP is used.)

FROM debian:12 AS build
ENV DEBIAN_FRONTEND=noninteractive
COPY scripts/install_deps.sh /tmp/install_deps.sh
# The same script as the README (build dependencies, cmake, g++, ninja, Java for fastddsgen).
RUN bash /tmp/install_deps.sh && rm -rf /var/lib/apt/lists/*
WORKDIR /src
COPY . .
RUN cmake -S . -B /build -G Ninja -DCMAKE_BUILD_TYPE=Release -DC2G_BUILD_TESTS=OFF -DC2G_BUILD_BENCHMARKS=OFF \
    && cmake --build /build -j"$(nproc)" --target c2g c2g-server c2g-discovery \
    && cmake --install /build --prefix /opt/c2g --component c2g_client \
    && install -D /build/bin/c2g /opt/c2g/bin/c2g && install -D /build/bin/c2g-server /opt/c2g/bin/c2g-server \
    && install -D /build/bin/c2g-discovery /opt/c2g/bin/c2g-discovery \
    && mkdir -p /opt/c2g/share/c2g && cp -r models /opt/c2g/share/c2g/models \
    && install -m 755 docker/demo.sh /opt/c2g/share/c2g/demo.sh

FROM debian:12-slim AS runtime
ENV DEBIAN_FRONTEND=noninteractive
COPY scripts/install_deps.sh /tmp/install_deps.sh
# Runtime libraries only (Fast DDS, LibTorch, FCL, OctoMap, OpenCV core/imgproc/imgcodecs, OMPL, yaml-cpp, spdlog).
RUN bash /tmp/install_deps.sh --runtime && rm -rf /var/lib/apt/lists/* /tmp/install_deps.sh
COPY --from=build /opt/c2g /opt/c2g
ENV PATH=/opt/c2g/bin:$PATH LD_LIBRARY_PATH=/opt/c2g/lib \
    GLIBC_TUNABLES=glibc.malloc.mmap_threshold=4294967296:glibc.malloc.trim_threshold=4294967296
WORKDIR /opt/c2g/share/c2g
EXPOSE 7400-7500/udp
CMD ["c2g", "serve", "--robots-dir", "/opt/c2g/share/c2g/models/robots", "--models-dir", "/opt/c2g/share/c2g/models"]
