#!/usr/bin/env bash
# Test hosts on this machine: network namespaces joined by veth pairs to a bridge that lives in a namespace of its
# own, with addresses from 198.18.0.0/15 (set aside for network benchmarks, RFC 2544) inside them and nowhere else.
# Nothing is added to the machine's own namespace. Faults are nftables rules inside a host's namespace.
#
#   scripts/netns.sh up NAME N               # NAME-sw (the bridge) and hosts NAME-h1..NAME-hN at 198.18.0.1..N/24
#   scripts/netns.sh down NAME               # removes every namespace NAME-* made by `up`
#   scripts/netns.sh loss NAME K PERCENT     # host K drops PERCENT% of its UDP, in and out, at random (0: none)
#   scripts/netns.sh partition NAME K on|off # host K drops every packet (on) or none (off)
#   scripts/netns.sh addr K                  # prints host K's address
#
# Exit 77 with the reason on stderr when namespaces cannot be made here (no root, no iproute2) or, for loss and
# partition, when nftables is missing: the tests that call it skip then.
set -euo pipefail

die77() {
  echo "netns.sh: $*" >&2
  exit 77
}
addr() { echo "198.18.0.$1"; }

cmd=${1:-}
case $cmd in
  addr)
    addr "$2"
    exit 0
    ;;
  up | down | loss | partition) ;;
  *)
    sed -n '2,13p' "$0" >&2
    exit 2
    ;;
esac
name=${2:?NAME}
[[ $name =~ ^[a-z0-9-]{1,12}$ ]] || { echo "netns.sh: NAME must be 1-12 of a-z 0-9 -" >&2; exit 2; }
command -v ip > /dev/null || die77 "no ip command (Debian package iproute2)"
[[ $(id -u) == 0 ]] || die77 "making network namespaces needs root"

# A step of `up`: on failure the hosts made so far are removed and the caller is told to skip (77).
try() {
  "$@" 2> /dev/null || {
    bash "$0" down "$name" > /dev/null 2>&1 || true
    die77 "cannot make the test hosts here: '$*' failed"
  }
}

case $cmd in
  up)
    n=${3:?N}
    ((n >= 1 && n <= 8)) || { echo "netns.sh: 1 to 8 hosts" >&2; exit 2; }
    try ip netns add "$name-sw"
    try ip -n "$name-sw" link add br0 type bridge
    try ip -n "$name-sw" link set br0 up
    for k in $(seq 1 "$n"); do
      h="$name-h$k"
      try ip netns add "$h"
      try ip -n "$h" link set lo up
      # The pair is made inside the host and its other end moved to the bridge's namespace.
      try ip -n "$h" link add eth0 type veth peer name "p$k"
      try ip -n "$h" link set "p$k" netns "$name-sw"
      try ip -n "$name-sw" link set "p$k" master br0 up
      try ip -n "$h" addr add "$(addr "$k")/24" dev eth0
      try ip -n "$h" link set eth0 up
    done
    # Fast DDS drops an interface that is not running yet ("All whitelist interfaces were filtered out"): wait
    # (at most 5 s) until every host's link has its carrier.
    for k in $(seq 1 "$n"); do
      for _ in $(seq 1 50); do
        ip -n "$name-h$k" link show eth0 | grep -q LOWER_UP && break
        sleep 0.1
      done
      ip -n "$name-h$k" link show eth0 | grep -q LOWER_UP || die77 "host $k's link did not come up"
    done
    ;;
  down)
    for ns in $(ip netns list | awk '{print $1}' | grep -E "^$name-(sw|h[0-9]+)$" || true); do
      ip netns pids "$ns" 2> /dev/null | xargs -r kill -9 2> /dev/null || true
      ip netns del "$ns"
    done
    ;;
  loss | partition)
    k=${3:?K}
    h="$name-h$k"
    command -v nft > /dev/null || die77 "no nft command (Debian package nftables)"
    ip netns list | grep -q "^$h\b" || { echo "netns.sh: no host $h (run up first)" >&2; exit 2; }
    ip netns exec "$h" nft delete table inet c2gfault 2> /dev/null || true
    rule=""
    if [[ $cmd == loss ]]; then
      p=${4:?PERCENT}
      [[ $p =~ ^[0-9]+$ ]] && ((p <= 100)) || { echo "netns.sh: PERCENT 0-100" >&2; exit 2; }
      if ((p > 0)); then rule="meta l4proto udp numgen random mod 100 < $p drop"; fi
    else
      [[ ${4:?on|off} == on ]] && rule="drop"
    fi
    if [[ -n $rule ]]; then
      ip netns exec "$h" nft -f - 2> /dev/null << EOF || die77 "nftables rules cannot be loaded here (no nf_tables?)"
table inet c2gfault {
  chain in { type filter hook input priority 0; iifname "eth0" $rule; }
  chain out { type filter hook output priority 0; oifname "eth0" $rule; }
}
EOF
    fi
    ;;
esac
