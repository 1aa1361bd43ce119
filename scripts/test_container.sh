#!/usr/bin/env bash
# The container test (docs/service.md, "Container"): builds docker/Dockerfile with Debian's podman, starts
# `c2g serve` in a container (host network and IPC, a DDS domain of its own, loopback DDS as the defaults), plans
# from the host through the C++ client library (client/example's plan_remote) and through `build/bin/c2g plan`,
# checks the replies (ok, verified), waits for the image's HEALTHCHECK to report healthy, stops the container with
# SIGTERM and checks its exit code; then runs docker/compose.yaml's two services the same way with `podman run`
# (podman-compose is not in Debian 12). Prints the build time, the image size and the first-plan time.
#
#   bash scripts/test_container.sh          # needs root (apt-get, rootful podman) and a built build/ tree
#
# Exit status: 0 passed, 1 failed, 77 containers cannot run on this machine (the reason is printed; test.sh then
# skips). Without a reachable registry the base images debian:12 and debian:12-slim are made from Debian packages
# (mmdebstrap | podman import). Everything this run creates (containers, the image and its layers, base images it
# made) is removed at the end, by name or id; C2G_KEEP_IMAGE=1 keeps the images for a faster second run, and
# C2G_REUSE_IMAGE=1 with C2G_IMAGE naming a kept image skips the build.
# Environment: C2G_BUILD_DIR (default build), C2G_IMAGE (default localhost/c2g:test-PID), CONTAINERS_CONF (default: one
# written here: runtime runc, ulimits within this machine's hard limits; docs/design.md section 5).
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
BUILD_DIR=$(cd "${C2G_BUILD_DIR:-build}" 2>/dev/null && pwd) || BUILD_DIR=${C2G_BUILD_DIR:-build}
IMAGE=${C2G_IMAGE:-localhost/c2g:test-$$}
NAME=c2g-test-$$
WORK=$(mktemp -d /tmp/c2g-container.XXXXXX)

say() { echo "test_container: $*"; }
fail() {
  echo "test_container: FAILED: $*" >&2
  exit 1
}
cannot() {
  echo "test_container: cannot run containers here: $*" >&2
  exit 77
}
now() { date +%s.%N; }
secs() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", b - a }'; }

# --- Clean-up: only what this run created -------------------------------------------------------------------------
containers=()
made_images=() # ids or names, in the order made
domain_fd=
cleanup() {
  local c
  for c in "${containers[@]}"; do
    if podman container exists "$c" 2>/dev/null; then
      timeout 30 podman stop -t 10 "$c" >/dev/null 2>&1 || true
      timeout 30 podman rm -f "$c" >/dev/null 2>&1 || true
    fi
  done
  if [ "${C2G_KEEP_IMAGE:-0}" != 1 ] && ((${#made_images[@]})); then
    # Never forced: podman refuses an image that a container (another build's, say) uses or that has children, so
    # a few passes remove children before their parents and leave everything else alone.
    local pass img left=("${made_images[@]}") next
    for pass in 1 2 3 4 5 6; do
      next=()
      for img in "${left[@]}"; do
        timeout 60 podman rmi "$img" >/dev/null 2>&1 || ! podman image exists "$img" || next+=("$img")
      done
      left=("${next[@]}")
      ((${#left[@]})) || break
    done
  fi
  rm -rf "$WORK"
}
trap cleanup EXIT

image_ids() { podman images -a -q --no-trunc 2>/dev/null | sort -u; }
# Records the images that appeared since the list in file $1 as made by this run.
record_new_images() {
  local id
  while read -r id; do
    [ -n "$id" ] && made_images+=("$id")
  done < <(comm -13 "$1" <(image_ids))
}

# --- Packages ---------------------------------------------------------------------------------------------------
need=()
command -v podman >/dev/null || need+=(podman)
command -v runc >/dev/null || need+=(runc)
command -v mmdebstrap >/dev/null || need+=(mmdebstrap)
if [ "$(id -u)" != 0 ]; then
  command -v newuidmap >/dev/null || need+=(uidmap)
  command -v slirp4netns >/dev/null || need+=(slirp4netns)
fi
if ((${#need[@]})); then
  [ "$(id -u)" = 0 ] || cannot "missing ${need[*]} and not root (apt-get install them)"
  say "installing ${need[*]}"
  { timeout 300 apt-get update -qq && timeout 600 apt-get install -y -qq --no-install-recommends "${need[@]}"; } \
    >"$WORK/apt.log" 2>&1 || cannot "apt-get install ${need[*]} failed: $(tail -n 3 "$WORK/apt.log")"
fi

# --- containers.conf: runc (crun fails with cgroups v1/hybrid) and ulimits this machine allows -------------------
if [ -z "${CONTAINERS_CONF:-}" ]; then
  limit() { # min(wanted, hard limit)
    local hard
    hard=$(ulimit -H "$1")
    if [ "$hard" = unlimited ] || [ "$hard" -gt "$2" ]; then echo "$2"; else echo "$hard"; fi
  }
  nofile=$(limit -n 16384)
  nproc=$(limit -u 4096)
  export CONTAINERS_CONF=$WORK/containers.conf
  cat >"$CONTAINERS_CONF" <<EOF
[containers]
default_ulimits = ["nofile=$nofile:$nofile", "nproc=$nproc:$nproc"]
[engine]
runtime = "runc"
EOF
fi
timeout 60 podman info >"$WORK/info.log" 2>&1 || cannot "podman info failed: $(tail -n 3 "$WORK/info.log")"

# --- Base images ------------------------------------------------------------------------------------------------
base_ok() { podman image exists docker.io/library/debian:12 && podman image exists docker.io/library/debian:12-slim; }
if ! base_ok; then
  if timeout 5 bash -c ': </dev/tcp/registry-1.docker.io/443' 2>/dev/null; then
    say "pulling debian:12 and debian:12-slim"
    for tag in 12 12-slim; do
      podman image exists "docker.io/library/debian:$tag" && continue
      timeout 600 podman pull -q "docker.io/library/debian:$tag" >/dev/null || fail "podman pull debian:$tag"
      made_images+=("docker.io/library/debian:$tag")
    done
  else
    say "no registry reachable: making debian:12 (and debian:12-slim, the same image) from Debian packages"
    t=$(now)
    timeout 900 mmdebstrap --quiet --variant=minbase --include=ca-certificates bookworm "$WORK/rootfs.tar" \
      "deb http://deb.debian.org/debian bookworm main" "deb http://deb.debian.org/debian bookworm-updates main" \
      "deb http://deb.debian.org/debian-security bookworm-security main" >"$WORK/mmdebstrap.log" 2>&1 ||
      cannot "mmdebstrap failed: $(tail -n 3 "$WORK/mmdebstrap.log")"
    timeout 300 podman import -q "$WORK/rootfs.tar" docker.io/library/debian:12 >/dev/null || fail "podman import"
    timeout 60 podman tag docker.io/library/debian:12 docker.io/library/debian:12-slim
    made_images+=(docker.io/library/debian:12 docker.io/library/debian:12-slim) # by name: one image, two tags
    rm -f "$WORK/rootfs.tar"
    say "base image made in $(secs "$t" "$(now)") s"
  fi
fi
timeout 120 podman run --rm --network host docker.io/library/debian:12 true >"$WORK/probe.log" 2>&1 ||
  cannot "podman run of debian:12 failed: $(tail -n 3 "$WORK/probe.log")"

# --- Image ------------------------------------------------------------------------------------------------------
before=$WORK/images.before
image_ids >"$before"
if [ "${C2G_REUSE_IMAGE:-0}" = 1 ] && podman image exists "$IMAGE"; then
  say "reusing $IMAGE (C2G_REUSE_IMAGE=1): not built"
  BUILD_S="not built"
else
  say "building $IMAGE from docker/Dockerfile (podman build --format docker: the OCI format drops HEALTHCHECK)"
  t=$(now)
  timeout 3000 nice -n 10 podman build --format docker --network host --layers -f docker/Dockerfile -t "$IMAGE" . \
    >"$WORK/build.log" 2>&1 || {
    record_new_images "$before"
    fail "podman build: $(tail -n 40 "$WORK/build.log")"
  }
  BUILD_S="$(secs "$t" "$(now)") s"
  record_new_images "$before"
  cached=$(grep -c 'Using cache' "$WORK/build.log" || true)
  say "image built in $BUILD_S ($cached steps from the layer cache)"
fi
SIZE_MB=$(($(podman image inspect --format '{{.Size}}' "$IMAGE") / 1000000))
say "runtime image $SIZE_MB MB"

# --- Host side: the tool and the client library's example -------------------------------------------------------
C2G=$BUILD_DIR/bin/c2g
[ -x "$C2G" ] || fail "no $C2G: build the project first (bash scripts/build.sh)"
say "building client/example (plan_remote) against the installed client library of $BUILD_DIR"
{
  cmake --install "$BUILD_DIR" --prefix "$WORK/prefix" --component c2g_client &&
    cmake -S client/example -B "$WORK/example" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$WORK/prefix" &&
    nice -n 10 cmake --build "$WORK/example"
} >"$WORK/example.log" 2>&1 || fail "client example build: $(tail -n 20 "$WORK/example.log")"
PLAN_REMOTE=$WORK/example/plan_remote
# The test workspace: 1 m x 1 m (256 px), free but for one block that the test queries' paths bend around.
WS=$WORK/block.pgm
python3 - "$WS" <<'EOF' || fail "writing the test workspace"
import sys
w = h = 256
rows = [bytes(0 if 100 <= y < 140 and 200 <= x < 230 else 255 for x in range(w)) for y in range(h)]
open(sys.argv[1], "wb").write(b"P5\n%d %d\n255\n" % (w, h) + b"".join(rows))
EOF

# A DDS domain of our own: the service tests' lock files (/tmp/c2g-domain-N.lock), searched from the top, and no
# participant of that domain bound on this machine.
for d in $(seq 200 -1 1); do
  exec {domain_fd}>"/tmp/c2g-domain-$d.lock"
  if flock -n "$domain_fd"; then
    lo=$(printf '%04X' $((7400 + 250 * d + 10)))
    hi=$(printf '%04X' $((7400 + 250 * d + 249)))
    # local_address is HEXIP:HEXPORT; the ports are 4 hex digits, so strings compare as numbers.
    if ! awk -v lo="$lo" -v hi="$hi" 'NR > 1 { split($2, a, ":"); if (a[2] >= lo && a[2] <= hi) f = 1 }
        END { exit !f }' /proc/net/udp /proc/net/udp6 2>/dev/null; then
      DOMAIN=$d
      break
    fi
  fi
  exec {domain_fd}>&-
done
[ -n "${DOMAIN:-}" ] || fail "no free DDS domain in 1..200"
export C2G_DOMAIN_ID=$DOMAIN
say "DDS domain $DOMAIN"

# One-off commands in the image (no health check: podman schedules those with systemd timers, absent here).
crun_img() { timeout 120 podman run --rm --no-healthcheck --network host --ipc host -e C2G_DOMAIN_ID="$DOMAIN" "$@"; }
uid=$(crun_img "$IMAGE" id -u) || fail "podman run id -u"
[ "$uid" != 0 ] || fail "the image runs as root"
compilers=$(crun_img --entrypoint /bin/sh "$IMAGE" -c 'for c in cc gcc g++ c++ clang cpp ld; do command -v $c; done' ||
  true)
[ -z "$compilers" ] || fail "the runtime image has compilers: $compilers"
say "runs as uid $uid; no compiler in the runtime image"
# The query path has no LibTorch, oneDNN, OpenBLAS or OpenCV imgcodecs (GDAL): neither loaded by the binaries nor
# installed in the image.
# Nor Mesa's GLX vendor, DRI drivers or LLVM (scripts/install_deps.sh: OpenCV's core needs only libglvnd's GLX
# dispatcher), and every library the binaries need resolves.
libs=$(crun_img --entrypoint /bin/sh "$IMAGE" -c 'for b in /opt/c2g/bin/c2g /opt/c2g/bin/c2g-server /opt/c2g/bin/c2g-discovery \
  /opt/c2g/lib/libc2g_render.so.0; do ldd $b; done; ls /usr/lib/x86_64-linux-gnu; ls /usr/lib/x86_64-linux-gnu/dri 2>/dev/null; true') || fail "ldd in the image"
unresolved=$(grep 'not found' <<<"$libs" | sort -u || true)
[ -z "$unresolved" ] || fail "libraries of the binaries not found in the runtime image: $unresolved"
heavy=$(grep -E 'libtorch|libc10|libdnnl|libopenblas|libopencv_imgcodecs|libgdal|libLLVM|libGLX_mesa|_dri\.so|libz3' \
  <<<"$libs" | sort -u || true)
[ -z "$heavy" ] || fail "the runtime image has heavy libraries the query path does not use: $heavy"
say "every library resolves; no LibTorch, oneDNN, OpenBLAS, OpenCV imgcodecs, Mesa or LLVM in the runtime image"
# The tool draws through the render library it opens on demand (render_functions.hpp): a PNG with the PNG signature.
crun_img --entrypoint /bin/sh "$IMAGE" -c 'c2g robot show /opt/c2g/share/c2g/models/robots/desk6.yaml --png /tmp/r.png \
  >/dev/null && od -An -c -N4 /tmp/r.png' >"$WORK/draw.log" 2>&1 || fail "c2g cannot draw in the image: $(cat "$WORK/draw.log")"
grep -q 'P   N   G' "$WORK/draw.log" || fail "c2g robot show --png wrote no PNG in the image: $(cat "$WORK/draw.log")"
say "c2g draws in the image (libc2g_render opened on demand)"
# The health check's command fails when no server answers (nothing runs on our domain yet).
if crun_img "$IMAGE" c2g status --timeout 2 >"$WORK/status0.log" 2>&1; then
  fail "c2g status succeeded with no server: $(cat "$WORK/status0.log")"
fi

# --- Server in a container, plans from the host ----------------------------------------------------------------
wait_for() { # SECS CMD...: runs CMD until it succeeds, at most SECS seconds
  local end=$(($(date +%s) + $1))
  shift
  until "$@"; do
    (($(date +%s) < end)) || return 1
    sleep 0.5
  done
}
# Stops container $1 with SIGTERM and checks that it exited 0 and said it was shutting down.
stop_clean() {
  local t rc
  t=$(now)
  timeout 30 podman kill --signal TERM "$1" >/dev/null || fail "podman kill --signal TERM $1"
  rc=$(timeout 30 podman wait "$1") || fail "$1 still running 30 s after SIGTERM"
  podman logs "$1" >"$WORK/$1.log" 2>&1 || true
  [ "$rc" = 0 ] || fail "$1 exited $rc after SIGTERM: $(tail -n 20 "$WORK/$1.log")"
  grep -q "shutting down" "$WORK/$1.log" || fail "$1: no shutdown in its log: $(tail -n 20 "$WORK/$1.log")"
  say "$1 stopped by SIGTERM in $(secs "$t" "$(now)") s, exit code 0"
}
healthy() { timeout 30 podman healthcheck run "$1" >/dev/null 2>&1; }
# plan_remote's reply line: "ok (R ms): N waypoints, length L, verified"
plan_ok() { grep -Eq '^ok \(.* ms\): [0-9]+ waypoints, length [0-9.e+-]+, verified' "$1"; }

server=$NAME-server
containers+=("$server")
t0=$(now)
# podman logs "unable to get systemd connection to add healthchecks" where systemd is not PID 1: the check then
# runs only when asked (podman healthcheck run), as below.
timeout 120 podman run -d --name "$server" --network host --ipc host -e C2G_DOMAIN_ID="$DOMAIN" "$IMAGE" \
  >/dev/null 2>"$WORK/run-server.log" || fail "podman run $server: $(cat "$WORK/run-server.log")"
first_plan() {
  # plan_remote waits 10 s for a server and 30 s for the reply: it ends by itself (a killed participant would
  # leave its shared memory behind).
  timeout 60 "$PLAN_REMOTE" planar2 "$WS" 1.57,0 -1.57,0.5 c2g >"$WORK/plan1.log" 2>&1 && plan_ok "$WORK/plan1.log"
}
wait_for 90 first_plan || fail "no ok, verified plan through the client library within 90 s: $(cat "$WORK/plan1.log")
server: $(podman logs "$server" 2>&1 | tail -n 20)"
FIRST_S=$(secs "$t0" "$(now)")
FIRST_RT=$(sed -nE 's/^ok \(([0-9.e+-]+) ms\).*/\1/p' "$WORK/plan1.log")
say "client library: $(cat "$WORK/plan1.log")"
say "first plan from the host $FIRST_S s after podman run (its round trip $FIRST_RT ms)"

timeout 60 "$C2G" plan --remote --connect-timeout 20 --robot models/robots/planar2.yaml --workspace "$WS" \
  --start 0.5,0.3 --goal -2.0,1.0 --planner c2g --json >"$WORK/plan2.json" 2>"$WORK/plan2.err" ||
  fail "c2g plan --remote: $(cat "$WORK/plan2.json" "$WORK/plan2.err")"
summary=$(python3 - "$WORK/plan2.json" <<'EOF'
import json, sys
r = json.load(open(sys.argv[1]))
r = r["results"][0] if "results" in r else r
assert r["status"] == "ok" and r["verified"] is True and len(r["trajectory"]) >= 2, r
print(r["status"], "verified,", len(r["trajectory"]), "waypoints, round trip", r["time_ms"].get("round_trip"), "ms")
EOF
) || fail "c2g plan --remote reply: $(cat "$WORK/plan2.json")"
say "c2g plan: $summary"

wait_for 60 healthy "$server" || fail "HEALTHCHECK did not report healthy within 60 s"
say "HEALTHCHECK: $(podman inspect --format '{{.State.Health.Status}}' "$server"); c2g status: $(crun_img "$IMAGE" \
  c2g status --timeout 5 2>&1 | head -n 1)"
stop_clean "$server"

# --- docker/compose.yaml: its server and demo services, run as `docker compose up` would -----------------------
compose_server=$NAME-compose-server
compose_demo=$NAME-compose-demo
containers+=("$compose_server" "$compose_demo")
timeout 120 podman run -d --name "$compose_server" --network host --ipc host -e C2G_DOMAIN_ID="$DOMAIN" \
  -v "$ROOT/docker/server.yaml:/etc/c2g/server.yaml:ro" \
  -v "$ROOT/docker/fastdds_discovery_client.xml:/etc/c2g/fastdds_discovery_client.xml:ro" \
  "$IMAGE" c2g serve --robots-dir /opt/c2g/share/c2g/models/robots --models-dir /opt/c2g/share/c2g/models \
  --config /etc/c2g/server.yaml >/dev/null 2>"$WORK/run-compose.log" ||
  fail "podman run $compose_server: $(cat "$WORK/run-compose.log")"
timeout 180 podman run --no-healthcheck --name "$compose_demo" --network host --ipc host -e C2G_DOMAIN_ID="$DOMAIN" \
  "$IMAGE" /opt/c2g/share/c2g/demo.sh >"$WORK/demo.log" 2>&1 ||
  fail "compose demo service: $(tail -n 20 "$WORK/demo.log")"
grep -q "^3 of 3 demo motions planned" "$WORK/demo.log" || fail "compose demo: $(tail -n 20 "$WORK/demo.log")"
grep -q '"verified":true' "$WORK/demo.log" || fail "compose demo: no verified plan: $(tail -n 20 "$WORK/demo.log")"
say "compose demo: $(grep -E 'demo motions planned' "$WORK/demo.log")"
wait_for 60 healthy "$compose_server" || fail "compose server: HEALTHCHECK did not report healthy within 60 s"
stop_clean "$compose_server"

say "PASSED: build $BUILD_S, runtime image $SIZE_MB MB, first plan ${FIRST_S} s after podman run (round trip" \
  "$FIRST_RT ms)"
