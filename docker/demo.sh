#!/bin/sh
# Demo client: makes a random planar workspace, uploads it to the running server and plans a few motions on it
# through the server (c2g load / c2g plan --remote). Works in the compose file and from a build tree:
#   C2G=build/bin/c2g MODELS=models docker/demo.sh
set -eu
C2G="${C2G:-c2g}"
MODELS="${MODELS:-/opt/c2g/share/c2g/models}"
OUT="${OUT:-/tmp/c2g-demo}"
ROBOT="$MODELS/robots/planar2.yaml"
"$C2G" dataset --robot "$ROBOT" --out "$OUT" --count 1 --seed "${C2G_DEMO_SEED:-7}" >/dev/null 2>&1
WS="$OUT/ws0000.png"
echo "workspace id: $("$C2G" load --robot "$ROBOT" --workspace "$WS" --connect-timeout "${C2G_CONNECT_TIMEOUT:-30}")"
ok=0
for pair in "1.57,0 -1.57,0.5" "0.5,1.0 2.5,-1.0" "-2.0,0.3 2.0,0.3"; do
  set -- $pair
  if "$C2G" plan --remote --robot "$ROBOT" --workspace "$WS" --start "$1" --goal "$2" --planner "${C2G_DEMO_PLANNER:-astar}" \
      --connect-timeout 10 --json; then
    ok=$((ok + 1))
  fi
done
echo "$ok of 3 demo motions planned"
[ "$ok" -gt 0 ]
