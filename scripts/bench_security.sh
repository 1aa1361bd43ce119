#!/usr/bin/env bash
# The cost of DDS Security (docs/benchmarks.md): `c2g bench-service` without and with it, alternating, ROUNDS
# times each, on the same machine in one run; warm round trips with 1 and 16 clients (medians) and throughput.
#
#   bash scripts/bench_security.sh [OUT] [ROUNDS]     # OUT default bench-security/, ROUNDS default 2
#
# The keystore (OUT/keys, identities "server" and "client") is made with scripts/make_security.sh on first use.
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-bench-security}
ROUNDS=${2:-2}
C2G=${C2G_BIN:-build/bin/c2g}
QUERIES=${C2G_BENCH_QUERIES:-400}
mkdir -p "$OUT"
[ -d "$OUT/keys/server" ] || bash scripts/make_security.sh "$OUT/keys" server:server client:client
for round in $(seq 1 "$ROUNDS"); do
  for mode in plain secured; do
    extra=()
    [ "$mode" = secured ] && extra=(--security "$OUT/keys")
    "$C2G" bench-service --robot models/robots/planar2.yaml --model models/planar2 --out "$OUT/$mode-$round" \
      --clients 1,16 --queries "$QUERIES" --sizes 64 --loads 1 --goals 1 --repeats 1 "${extra[@]}" \
      > "$OUT/$mode-$round.log" 2>&1 || { cat "$OUT/$mode-$round.log" >&2; exit 1; }
  done
done
# The service rows of each run's warm table: | clients | path | ok | median | p90 | p99 | throughput |
echo "| run | clients | ok | median ms | p90 ms | p99 ms | throughput q/s |"
echo "|---|---|---|---|---|---|---|"
for round in $(seq 1 "$ROUNDS"); do
  for mode in plain secured; do
    grep -E '^\| [0-9]+ clients? \| service \|' "$OUT/$mode-$round/summary.md" |
      awk -F'|' -v run="$mode $round" '{printf "| %s |%s|%s|%s|%s|%s|%s|\n", run, $2, $4, $5, $6, $7, $8}'
  done
done
