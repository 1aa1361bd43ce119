# c2g server + demo client. Both use host networking so that the loopback-only DDS defaults (docs/design.md section 5)
# work unchanged across containers and with the host: traffic stays on this machine (UDP on loopback; shared memory
# is off by default, see docker/Dockerfile; ipc: host lets C2G_DDS_SHM=1 use it between these containers).
#   docker compose -f docker/compose.yaml up --build
# Podman (no podman-compose in Debian 12): scripts/test_container.sh runs these two services with `podman run`.
# Optional discovery server (for networks without multicast, or across machines):
#   docker compose -f docker/compose.yaml --profile discovery up --build
# then both services read docker/fastdds_discovery_client.xml (see docs/service.md).
name: c2g
services:
  server:
    build: {context: .., dockerfile: docker/Dockerfile}
    image: c2g:latest
    network_mode: host
    ipc: host
    environment:
      C2G_DOMAIN_ID: "${C2G_DOMAIN_ID:-0}"
    command: ["c2g", "serve", "--robots-dir", "/opt/c2g/share/c2g/models/robots",
              "--models-dir", "/opt/c2g/share/c2g/models", "--config", "/etc/c2g/server.yaml"]
    volumes:
      - ./server.yaml:/etc/c2g/server.yaml:ro
      - ./fastdds_discovery_client.xml:/etc/c2g/fastdds_discovery_client.xml:ro
    stop_signal: SIGTERM
    stop_grace_period: 10s

  demo:
    image: c2g:latest
    depends_on: [server]
    network_mode: host
    ipc: host
    environment:
      C2G_DOMAIN_ID: "${C2G_DOMAIN_ID:-0}"
    # Writes a workspace with one block, uploads it to the server and plans on it there (waits up to 30 s for the server).
    command: ["/opt/c2g/share/c2g/demo.sh"]

  discovery:
    profiles: [discovery]
    image: c2g:latest
    network_mode: host
    # Fast DDS discovery server (Debian ships no `fastdds` tool: c2g-discovery is ours); server and demo then
    # start with FASTRTPS_DEFAULT_PROFILES_FILE=/etc/c2g/fastdds_discovery_client.xml (see docs/service.md).
    command: ["c2g-discovery", "--profile", "/etc/c2g/fastdds_discovery_server.xml"]
    volumes:
      - ./fastdds_discovery_server.xml:/etc/c2g/fastdds_discovery_server.xml:ro
