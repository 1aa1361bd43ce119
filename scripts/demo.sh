#!/usr/bin/env bash
# The README's main command: installs dependencies, builds, starts a c2g server on this machine (loopback only),
# and plans through it for both robots with the learned planner and the baselines; renders the results to demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
bash scripts/build.sh
C2G=build/bin/c2g
OUT=${C2G_DEMO_OUT:-demo}
mkdir -p "$OUT"
export C2G_DOMAIN_ID="${C2G_DOMAIN_ID:-$((RANDOM % 100 + 100))}"

echo "== workspaces (random, seed 424242: never used in training)"
$C2G dataset --robot models/robots/planar2.yaml --out "$OUT/planar2" --count 2 --seed 424242 --side 256
$C2G dataset --robot models/robots/arm3.yaml --out "$OUT/arm3" --count 1 --seed 424242

echo "== server on DDS domain $C2G_DOMAIN_ID (UDP on 127.0.0.1, no multicast)"
$C2G serve --log-level warn > "$OUT/server.log" 2>&1 &
SERVER=$!
trap 'kill -INT $SERVER 2>/dev/null || true; wait $SERVER 2>/dev/null || true' EXIT

# pixels N MM: N pixels reading MM millimetres (16-bit big-endian, as binary PGM stores them).
pixels() {
  (($1 > 0)) || return 0
  printf "$(printf '\\%03o\\%03o' $(($2 >> 8)) $(($2 & 255)))%.0s" $(seq "$1")
}
# depth_pgm OUT ROWS COLS TABLE_MM "ROW0 ROW1 COL0 COL1 MM"...: a 16-bit binary PGM (OpenCV reads it like a 16-bit
# PNG) reading TABLE_MM everywhere but in the boxes' pixel rectangles (rows ROW0..ROW1-1, columns COL0..COL1-1).
# Boxes sharing a row must be listed left to right and must not overlap.
depth_pgm() {
  local out=$1 rows=$2 cols=$3 table=$4 r c box r0 r1 c0 c1 mm key last=none
  shift 4
  printf 'P5\n%d %d\n65535\n' "$cols" "$rows" > "$out"
  for ((r = 0; r < rows; r++)); do
    key=
    for box in "$@"; do
      read -r r0 r1 c0 c1 mm <<< "$box"
      ((r >= r0 && r < r1)) && key="$key,$box"
    done
    if [[ "$key" != "$last" ]]; then  # a new row pattern: write it once, then repeat it
      c=0
      for box in "$@"; do
        read -r r0 r1 c0 c1 mm <<< "$box"
        if ((r >= r0 && r < r1)); then
          pixels $((c0 - c)) "$table"
          pixels $((c1 - c0)) "$mm"
          c=$c1
        fi
      done > "$out.row"
      pixels $((cols - c)) "$table" >> "$out.row"
      last=$key
    fi
    cat "$out.row" >> "$out"
  done
  rm -f "$out.row"
}

plan() {  # robot workspace start goal planner [extra options]
  local robot=$1 ws=$2 start=$3 goal=$4 planner=$5
  shift 5
  $C2G plan --remote --robot "models/robots/$robot.yaml" --workspace "$ws" --start "$start" --goal "$goal" \
    --planner "$planner" --json "$@" | tee -a "$OUT/plans.jsonl" |
    sed -E 's/"trajectory":\[[^]]*(\][^]]*)*\]\],?//' | cut -c1-220
}

echo "== planar2 through the server: learned planner and baselines on the same query"
for p in c2g c2g-raw astar astar-lazy rrtconnect; do
  plan planar2 "$OUT/planar2/ws0000.png" -2.0,-2.2 -1.4,2.6 $p || true
done
echo "== arm3 on an OctoMap through the server"
for p in c2g astar rrtconnect; do
  plan arm3 "$OUT/arm3/ws0000.bt" 0.3,0.6,-0.5 2.5,0.9,0.8 $p || true
done
echo "== arm3 from an overhead depth image (docs/depth_camera.md): camera 1 m above the table's centre looking down,"
echo "   200 x 200 px, fx = fy = 200 px, every pixel 1000 mm (the table) but two boxes 20 cm and 15 cm tall"
depth_pgm "$OUT/table_depth.pgm" 200 200 1000 "40 70 130 160 800" "120 160 40 70 850"
DEPTH=(--kind depth --fx 200 --fy 200 --cx 100 --cy 100 --cam-pos 0.5,0.5,1.0 --max-range 1.5)
plan arm3 "$OUT/table_depth.pgm" 0.0,0.1,-0.3 1.57,0.1,-0.3 c2g "${DEPTH[@]}" || true
echo "== a bad request gets a clear status (start outside the joint limits)"
plan planar2 "$OUT/planar2/ws0000.png" 9,0 0,0 c2g || true

echo "== pictures (workspace + robot poses, Dijkstra and learned cost-to-go, path) in $OUT/"
$C2G render --robot models/robots/planar2.yaml --workspace "$OUT/planar2/ws0000.png" --model models/planar2 \
  --start -2.0,-2.2 --goal -1.4,2.6 --planner c2g --out "$OUT/planar2_c2g.png"
$C2G render --robot models/robots/arm3.yaml --workspace "$OUT/arm3/ws0000.bt" --model models/arm3 \
  --start 0.3,0.6,-0.5 --goal 2.5,0.9,0.8 --planner c2g --out "$OUT/arm3_c2g.png"
$C2G cmap --robot models/robots/arm3.yaml --workspace "$OUT/arm3/ws0000.bt" --out "$OUT/arm3_cmap.npy" \
  --png "$OUT/arm3_cmap.png" --local
$C2G render --robot models/robots/arm3.yaml --workspace "$OUT/table_depth.pgm" "${DEPTH[@]}" --model models/arm3 \
  --start 0.0,0.1,-0.3 --goal 1.57,0.1,-0.3 --planner c2g --out "$OUT/arm3_depth_c2g.png"
echo "== your robot: desk6 from its URDF (six joints, three planned, a mesh forearm) on the same OctoMap, timed"
$C2G robot show models/robots/desk6.yaml --png "$OUT/desk6_robot.png"
$C2G plan --local --robot models/robots/desk6.yaml --workspace "$OUT/arm3/ws0000.bt" --start 0.3,0.6,-0.5 \
  --goal 2.5,0.9,0.8 --planner astar --timing --png "$OUT/desk6_astar.png" || true
echo "== side by side: every planner on 3 held-out workspaces x 5 queries (c2g bench --quick)"
$C2G bench --quick --robot models/robots/planar2.yaml --model models/planar2 --out "$OUT/bench_planar2" |
  sed -n '/| planner/,/^$/p'
echo "== the service against the in-process planner, learned planner (c2g bench-service --quick, its own server)"
$C2G bench-service --quick --domain $((C2G_DOMAIN_ID + 1)) --robot models/robots/planar2.yaml --model models/planar2 \
  --out "$OUT/bench_service" |
  sed -n '/| clients/,/^$/p'
echo "demo done: $(ls "$OUT" | tr '\n' ' ')"
