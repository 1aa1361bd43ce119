#!/bin/sh
# Demo client: writes a planar workspace (1 m x 1 m, 256 px, free but for one block that the motions bend around),
# uploads it to the running server and plans three motions on it there (c2g load / c2g plan --remote), each of
# which has a collision-free path. Works in the compose file and from a build tree:
#   C2G=build/bin/c2g MODELS=models docker/demo.sh
set -eu
C2G="${C2G:-c2g}"
MODELS="${MODELS:-/opt/c2g/share/c2g/models}"
OUT="${OUT:-/tmp/c2g-demo}"
ROBOT="$MODELS/robots/planar2.yaml"
mkdir -p "$OUT"
WS="$OUT/block.pgm"
# An ASCII PGM (P2) with awk, which even a minimal image has: black (occupied) block at rows 100-139, columns 200-229.
awk 'BEGIN { w = h = 256; print "P2"; print w, h; print 255
  for (y = 0; y < h; y++) { line = ""
    for (x = 0; x < w; x++) line = line ((y >= 100 && y < 140 && x >= 200 && x < 230) ? "0 " : "255 ")
    print line } }' >"$WS"
echo "workspace id: $("$C2G" load --robot "$ROBOT" --workspace "$WS" --connect-timeout "${C2G_CONNECT_TIMEOUT:-30}")"
ok=0
for pair in "1.57,0 -1.57,0.5" "0.5,0.3 -2.0,1.0" "-2.0,0.3 2.0,0.3"; do
  set -- $pair
  if "$C2G" plan --remote --robot "$ROBOT" --workspace "$WS" --start "$1" --goal "$2" --planner "${C2G_DEMO_PLANNER:-c2g}" \
      --connect-timeout 10 --json; then
    ok=$((ok + 1))
  fi
done
echo "$ok of 3 demo motions planned"
[ "$ok" -eq 3 ]
