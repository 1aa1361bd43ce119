#!/usr/bin/env bash
# The service across a network, without writing Fast DDS XML: test hosts made by scripts/netns.sh (network
# namespaces on this machine, 198.18.0.0/15 inside them only), a server on host 1 (`--listen`, `--peer`), fresh CLI
# calls from host 2, then the same with 10% of UDP dropped at random both ways on both hosts (nftables), plain and
# with DDS Security (and 30% secured in the long form, CALLS >= 20, or with C2G_NET_HEAVY_LOSS=1); then a long-lived
# secured Python client (partition_client.py) through a 5 s partition of host 2 and through 6 s of 10% and of 30%
# loss both ways; a lone secured server SIGKILLed and restarted under such a client (restart_client.py); and two
# secured servers (hosts 1 and 3) of which the one serving that client is SIGKILLed (failover_client.py).
# Every call is bounded (timeout); the hosts and the server (by its pid) are removed at exit. Exit 77 (skipped) where
# namespaces cannot be made; the fault parts are skipped without nftables.
#   tests/service/network_test.sh BIN_DIR SOURCE_DIR [CALLS]
set -euo pipefail
BIN=$(cd "${1:?BIN_DIR}" && pwd)
SRC=$(cd "${2:?SOURCE_DIR}" && pwd)
CALLS=${3:-10}
NAME="c2g$$"
NETNS=(bash "$SRC/scripts/netns.sh")
WORK=$(mktemp -d /tmp/c2g-network-test-XXXXXX)
SERVER_PID=""

cleanup() {
  stop_server
  if [[ -n ${SERVER2_PID:-} ]]; then kill -9 "$SERVER2_PID" 2> /dev/null || true; fi
  "${NETNS[@]}" down "$NAME" || true
  rm -rf "$WORK"
}
trap cleanup EXIT

rc=0
"${NETNS[@]}" up "$NAME" 3 || rc=$?
if ((rc == 77)); then exit 77; fi
((rc == 0)) || { echo "network_test: netns.sh up failed ($rc)"; exit 1; }
A=$("${NETNS[@]}" addr 1)
B=$("${NETNS[@]}" addr 2)
C=$("${NETNS[@]}" addr 3)

/usr/bin/python3 - "$WORK/free.pgm" << 'EOF'
import sys
with open(sys.argv[1], "wb") as f:
    f.write(b"P5\n256 256\n255\n" + bytes([255]) * (256 * 256))
EOF

# A server on host 1; "$1" = its DDS Security folder ("" = none).
start_server() {
  local sec=()
  [[ -n $1 ]] && sec=(--security "$1")
  # From a folder without robots or models: the server finds the shipped ones beside its binary.
  (cd "$WORK" && exec ip netns exec "$NAME-h1" "$BIN/c2g-server" --id net-a --domain 7 --listen "$A" --peer "$B" \
    "${sec[@]}" --status-period 0.5 > "$WORK/server.log" 2>&1) &
  SERVER_PID=$!
}
stop_server() {  # SIGTERM, then at most 10 s for it to stop by itself
  [[ -n $SERVER_PID ]] || return 0
  kill "$SERVER_PID" 2> /dev/null || true
  for _ in $(seq 1 100); do
    kill -0 "$SERVER_PID" 2> /dev/null || break
    sleep 0.1
  done
  SERVER_PID=""
}
CLIENT_SEC=()

# One fresh CLI call from host 2: prints "ok MS" or "fail: REASON".
call() {
  local t0 t1 out
  t0=$(date +%s%N)
  if out=$(timeout 60 ip netns exec "$NAME-h2" "$BIN/c2g" plan --remote --domain 7 --listen "$B" --peer "$A" "${CLIENT_SEC[@]}" \
    --robot planar2 --workspace "$WORK/free.pgm" --start 0.5,0.3 --goal -2.0,1.0 --planner astar --json 2>&1); then
    t1=$(date +%s%N)
    if grep -q '"status":"ok"' <<< "$out"; then
      echo "ok $(((t1 - t0) / 1000000))"
      return
    fi
  fi
  echo "fail: $(tail -c 300 <<< "$out" | tr '\n' ' ')"
}

run_calls() {  # label
  local ok=0 ms=()
  for i in $(seq 1 "$CALLS"); do
    r=$(call)
    if [[ $r == ok* ]]; then
      ok=$((ok + 1))
      ms+=("${r#ok }")
    else
      echo "network_test: $1 call $i: $r"
    fi
  done
  local median="-"
  if ((${#ms[@]})); then median=$(printf '%s\n' "${ms[@]}" | sort -n | sed -n "$(((${#ms[@]} + 1) / 2))p"); fi
  echo "network_test: $1: $ok of $CALLS fresh CLI calls ok, median $median ms per call (discovery included)"
  ((ok == CALLS))
}

# At most 60 s for a fault client (pid $1) to name the server to kill in $WORK/kill.
await_kill_file() {
  for _ in $(seq 1 600); do
    [[ -s $WORK/kill ]] && break
    kill -0 "$1" 2> /dev/null || break
    sleep 0.1
  done
}

failed=0
loss() {  # PERCENT on both hosts; 77 without nftables
  local rc=0
  "${NETNS[@]}" loss "$NAME" 1 "$1" || rc=$?
  ((rc == 0)) && { "${NETNS[@]}" loss "$NAME" 2 "$1" || rc=$?; }
  return $rc
}

start_server ""
run_calls "no loss" || failed=1
kill -0 "$SERVER_PID" 2> /dev/null || { echo "network_test: the server died"; cat "$WORK/server.log"; exit 1; }
robots=$(timeout 60 ip netns exec "$NAME-h2" "$BIN/c2g" status --domain 7 --listen "$B" --peer "$A" --timeout 20 --json 2>&1 || true)
if ! grep -q '"planar2"' <<< "$robots"; then
  echo "network_test: the server started in $WORK lists no shipped planar2: $robots"
  failed=1
fi
# The server's sockets are on its listen address only.
bad=$(ip netns exec "$NAME-h1" ss -H -ulnp | grep "pid=$SERVER_PID," | awk '{print $4}' | grep -v "^$A:" || true)
if [[ -n $bad ]]; then
  echo "network_test: server sockets outside $A: $bad"
  failed=1
fi

have_nft=1
rc=0
loss 10 || rc=$?
if ((rc == 77)); then
  have_nft=0
  echo "network_test: no nftables here: the loss parts are skipped"
elif ((rc != 0)); then
  echo "network_test: netns.sh loss failed ($rc)"
  exit 1
else
  run_calls "10% UDP loss both ways" || failed=1
  loss 0
fi

# The same with DDS Security (keys made here by scripts/make_security.sh).
bash "$SRC/scripts/make_security.sh" "$WORK/keys" server:net-a server:net-c client:alice > /dev/null
stop_server
start_server "$WORK/keys/net-a"
CLIENT_SEC=(--security "$WORK/keys/alice")
run_calls "secured, no loss" || failed=1
if ((have_nft)); then
  loss 10
  run_calls "secured, 10% UDP loss both ways" || failed=1
  # The long form (20 calls or more) adds 30% loss: fresh secured calls there take tens of seconds each.
  if ((CALLS >= 20)) || [[ -n ${C2G_NET_HEAVY_LOSS:-} ]]; then
    loss 30
    run_calls "secured, 30% UDP loss both ways" || failed=1
  fi
  loss 0
fi
# A long-lived secured Python client on host 2 planning at 4 Hz (40 calls) through a fault window that starts 2.5 s
# in: "$1" = label, "$2" = seconds, "$3" / "$4" = the shell commands that start and end it.
# Every call must be answered with none crossed.
fault_window() {
  local label=$1 secs=$2 on=$3 off=$4
  rm -f "$WORK/healed"
  (
    sleep 2.5
    eval "$on"
    sleep "$secs"
    eval "$off"
    date +%s.%N > "$WORK/healed"
  ) &
  local toggler=$!
  local summary
  summary=$(timeout 300 ip netns exec "$NAME-h2" env PYTHONPATH="$BIN/../python" /usr/bin/python3 \
    "$SRC/tests/service/partition_client.py" 7 "$B" "$A" "$WORK/keys/alice" "$WORK/free.pgm" "$WORK/healed" 40 2>&1 |
    tail -n 1 || true)
  wait "$toggler" || true
  eval "$off"
  echo "network_test: secured, $label, under a long-lived 4 Hz client: $summary"
  /usr/bin/python3 -c 'import json,sys; r=json.loads(sys.argv[1]); sys.exit(0 if r["answers"] == r["calls"] and r["crossed"] == 0 else 1)' \
    "$summary" 2> /dev/null || failed=1
}
if ((have_nft)) && [[ -d $BIN/../python/c2g ]]; then
  fault_window "a 5 s partition of the client's host, then healed" 5 '"${NETNS[@]}" partition "$NAME" 2 on' \
    '"${NETNS[@]}" partition "$NAME" 2 off'
  # Loss on both hosts once connected: what a running client sees on a bad link (fresh calls at 30% are above).
  fault_window "6 s of 10% UDP loss both ways" 6 'loss 10' 'loss 0'
  fault_window "6 s of 30% UDP loss both ways" 6 'loss 30' 'loss 0'
fi
# A lone secured server SIGKILLed under a long-lived client on host 2 planning at 4 Hz, and started again 1 s later
# (a new participant, an empty cache): the client finds it, reloads its workspace, and every one of the last ten calls
# is answered.
if [[ -d $BIN/../python/c2g ]]; then
  rm -f "$WORK/kill"
  ip netns exec "$NAME-h2" env PYTHONPATH="$BIN/../python" timeout 300 /usr/bin/python3 \
    "$SRC/tests/service/restart_client.py" 7 "$B" "$A" "$WORK/keys/alice" "$WORK/free.pgm" "$WORK/kill" 60 \
    > "$WORK/restart.out" 2>&1 &
  client_pid=$!
  await_kill_file "$client_pid"
  if [[ -s $WORK/kill ]]; then
    { kill -9 "$SERVER_PID" && wait "$SERVER_PID"; } 2> /dev/null || true
    SERVER_PID=""
    sleep 1
    start_server "$WORK/keys/net-a"
  else
    echo "network_test: the restart client named no server: $(tail -c 300 "$WORK/restart.out")"
  fi
  wait "$client_pid" || true
  summary=$(tail -n 1 "$WORK/restart.out")
  echo "network_test: secured, the lone server SIGKILLed and restarted 1 s later under a 4 Hz client: $summary"
  /usr/bin/python3 -c 'import json,sys; r=json.loads(sys.argv[1]); sys.exit(0 if r["last_ok"] == 10 and r["crossed"] == 0 and r["killed"] and r["after_kill"] >= 10 else 1)' \
    "$summary" 2> /dev/null || failed=1
fi
# Two secured servers (hosts 1 and 3); a long-lived client on host 2 plans at 4 Hz, and the server that answers
# it is SIGKILLed after a quarter of the calls: the client moves to the other and reloads the workspace.
if [[ -d $BIN/../python/c2g ]]; then
  (cd "$WORK" && exec ip netns exec "$NAME-h3" "$BIN/c2g-server" --id net-c --domain 7 --listen "$C" --peer "$B" \
    --security "$WORK/keys/net-c" --status-period 0.5 > "$WORK/server2.log" 2>&1) &
  SERVER2_PID=$!
  rm -f "$WORK/kill"
  ip netns exec "$NAME-h2" env PYTHONPATH="$BIN/../python" timeout 300 /usr/bin/python3 \
    "$SRC/tests/service/failover_client.py" 7 "$B" "$WORK/keys/alice" "$WORK/free.pgm" "$WORK/kill" 40 "$A" "$C" \
    > "$WORK/failover.out" 2>&1 &
  client_pid=$!
  await_kill_file "$client_pid"
  victim=$(cat "$WORK/kill" 2> /dev/null || true)
  case $victim in
    net-a) { kill -9 "$SERVER_PID" && wait "$SERVER_PID"; } 2> /dev/null || true; SERVER_PID="" ;;
    net-c) { kill -9 "$SERVER2_PID" && wait "$SERVER2_PID"; } 2> /dev/null || true; SERVER2_PID="" ;;
    *) echo "network_test: the failover client named no server: $(tail -c 300 "$WORK/failover.out")" ;;
  esac
  wait "$client_pid" || true
  summary=$(tail -n 1 "$WORK/failover.out")
  echo "network_test: secured, two servers, $victim SIGKILLed under a 4 Hz client: $summary"
  /usr/bin/python3 -c 'import json,sys; r=json.loads(sys.argv[1]); sys.exit(0 if r["answers"] == r["calls"] and r["crossed"] == 0 and r["killed"] not in r["after"] else 1)' \
    "$summary" 2> /dev/null || failed=1
fi
if ((failed)); then
  echo "--- server log"
  tail -n 30 "$WORK/server.log"
  exit 1
fi
echo "network_test: passed"
