#!/usr/bin/env bash
# The README's test command: installs dependencies, builds everything, runs every test through CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
bash scripts/build.sh
# The service tests pick a free DDS domain each (lock files), so parallel tests keep apart; a C2G_DOMAIN_ID set
# here would put them all on one domain.
unset C2G_DOMAIN_ID

# Fast DDS shared memory that appeared in /dev/shm during the run and that no live process owns: a participant keeps
# <name>_el open while it lives, so a file without a live holder of its lock file was left by a process that died
# without deleting its participant (a SIGKILLed test server leaves 32 MB; the test helpers remove what they kill).
shm_left_since() {
  local before=$1 held f base
  held=$(find /proc/[0-9]*/fd -lname '/dev/shm/fastrtps_*_el' -printf '%l\n' 2>/dev/null | sort -u || true)
  comm -13 "$before" <(ls /dev/shm | sort) | while read -r f; do
    base=${f#sem.}
    base=${base%_mutex}
    base=${base%_el}
    [[ $base == fastrtps_* ]] || continue
    grep -qxF "/dev/shm/${base}_el" <<<"$held" || echo "$f"
  done
}
shm_before=$(mktemp)
trap 'rm -f "$shm_before"' EXIT
ls /dev/shm | sort >"$shm_before"

status=0
(cd build && ctest --output-on-failure -j"${C2G_TEST_JOBS:-2}" --timeout 900) || status=$?

# The container test (scripts/test_container.sh: builds docker/Dockerfile with podman, about 15-30 min on 2 cores)
# where containers can run; it exits 77, saying why, where they cannot. C2G_SKIP_CONTAINER=1 skips it.
if [ "${C2G_SKIP_CONTAINER:-0}" = 1 ]; then
  echo "test.sh: container test skipped (C2G_SKIP_CONTAINER=1)"
else
  container=0
  bash scripts/test_container.sh || container=$?
  if [ "$container" = 77 ]; then
    echo "test.sh: container test not run: containers cannot run on this machine (the reason is above)"
  elif [ "$container" != 0 ]; then
    echo "test.sh: container test failed (exit $container)" >&2
    status=1
  fi
fi
left=$(shm_left_since "$shm_before")
if [ -n "$left" ]; then
  echo "test.sh: the run left Fast DDS shared memory in /dev/shm (no live owner):" >&2
  echo "$left" | sed 's/^/  /' >&2
  status=1
fi
# The fuzz harnesses' short form: the committed corpora (every past finding), then a fixed-seed walk of about 15 s
# each (scripts/fuzz.sh: its own clang build in build-fuzz/, about 5 min the first time). C2G_FUZZ_SECONDS=N runs
# the random long form for N s each instead; C2G_FUZZ_SECONDS=0 skips them.
if [ -z "${C2G_FUZZ_SECONDS:-}" ]; then
  bash scripts/fuzz.sh || status=1
elif [ "$C2G_FUZZ_SECONDS" != 0 ]; then
  bash scripts/fuzz.sh "$C2G_FUZZ_SECONDS" || status=1
fi
exit "$status"
