#!/usr/bin/env bash
# Builds the libFuzzer harnesses of fuzz/ into build-fuzz/ (clang 14, -fsanitize=fuzzer,address,undefined) and runs
# each from its seed corpus, one after another. Fails when a harness crashes, leaks, times out on one input or
# reports undefined behaviour; the input that did it is left in build-fuzz/findings/.
# Prints, per harness, the executions, coverage (cov: edges, ft: features) and corpus size.
#   scripts/fuzz.sh            # short form (scripts/test.sh): seed 1, a fixed count of inputs per harness
#   scripts/fuzz.sh 600        # long form: 10 minutes per harness, a new random seed each run
#   scripts/fuzz.sh 600 image  # one harness
# The short form is a regression check: it replays the committed corpus (every past finding is in it) and then
# mutates with a fixed seed for a fixed count (about 15 s each here), so a failure in CI is most likely a regression,
# not the luck of a new random walk (a clean-clone run and a CI run each failed on a fresh find that way). The walk
# is not exactly repeatable (coverage feedback varies a little between runs; the request harness's 20 ms plan
# budgets add timing). Exploring is the long form's job.
# Extra libFuzzer flags: C2G_FUZZ_FLAGS="-max_len=65536". C2G_FUZZ_SEED fixes the long form's seed.
# C2G_FUZZ_JOBS: build jobs (default 2).
set -euo pipefail
cd "$(dirname "$0")/.."
short=1
(($#)) && short=0
seconds=${1:-90}  # the short form's counts end well before this cap; on a slow machine it ends them
# The short form's input count per harness: about 15 s each on the 2-core VM.
declare -A short_runs=([image]=30000 [depth]=25000 [octomap]=15000 [robot_yaml]=60000 [model]=6000 [safetensors]=40000 [request]=2500)
shift || true
harnesses=("$@")
((${#harnesses[@]})) || harnesses=(image depth octomap robot_yaml model safetensors request)

# clang and libFuzzer from Debian (libclang-rt-14-dev holds libclang_rt.fuzzer and the sanitizer runtimes).
missing=()
for p in clang-14 libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "fuzz.sh: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# -O1 with assertions on (Eigen's index checks included); only the harnesses and the libraries they need.
cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" -DC2G_FUZZ=ON -DC2G_BUILD_TESTS=OFF -DC2G_BUILD_BENCHMARKS=OFF \
  -DC2G_BUILD_PYTHON=OFF -DC2G_BUILD_TRAINING=OFF >/dev/null
cmake --build build-fuzz -j"${C2G_FUZZ_JOBS:-2}" --target fuzz_all

# LibTorch, OpenCV and Fast DDS are not instrumented; ASan still checks their calls into malloc and memcpy.
# LibTorch's static initialisers leave allocations that LeakSanitizer cannot follow (one report at exit, none per
# input): leaks are checked per input only (detect_leaks=1 in libFuzzer, which ignores leaks at exit).
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# The fast C-map builder's per-robot tables (seconds each under the sanitizers) persist between runs here.
export C2G_CACHE_DIR=$PWD/build-fuzz/cmap-cache
findings=build-fuzz/findings
mkdir -p "$findings"
status=0
for h in "${harnesses[@]}"; do
  # New inputs go here; the committed seeds stay as they are. The short form starts from the committed seeds alone,
  # as a clean clone does; the long form keeps what earlier long runs found.
  work=build-fuzz/corpus/$h
  if ((short)); then
    work=build-fuzz/corpus-short/$h
    rm -rf "$work"
  fi
  mkdir -p "$work"
  log=build-fuzz/fuzz_$h.log
  if ((short)); then echo "fuzz.sh: $h, short form"; else echo "fuzz.sh: $h for ${seconds} s"; fi
  rc=0
  # -timeout: one input may take 10 s (an 8192 px image), a load with a new grid 60 s (its C-map table under the
  # sanitizers); -rss_limit_mb: LibTorch alone is ~1 GB.
  timeout=10
  [[ $h == request ]] && timeout=60
  if ((short)); then
    limits="-seed=1 -runs=${short_runs[$h]}"
  else
    limits="-seed=${C2G_FUZZ_SEED:-0}"  # 0: libFuzzer draws one (printed in the log as "Seed:")
  fi
  # shellcheck disable=SC2086
  build-fuzz/bin/fuzz_"$h" $limits -max_total_time="$seconds" -timeout=$timeout -rss_limit_mb=4096 -print_final_stats=1 \
    -artifact_prefix="$findings/$h-" ${C2G_FUZZ_FLAGS:-} "$work" "fuzz/corpus/$h" >"$log" 2>&1 || rc=$?
  last=$(grep -aE '^#[0-9]+' "$log" | tail -1 || true)
  execs=$(grep -aE '^stat::number_of_executed_units' "$log" | awk '{print $2}' | tail -1 || true)
  [[ -n $execs ]] || execs=$(sed -E 's/^#([0-9]+).*/\1/' <<<"$last")  # fork mode prints no final stats
  echo "  $h: ${execs:-?} executions; last status: ${last:-none}"
  if ((rc != 0)); then
    echo "fuzz.sh: $h FAILED (exit $rc); log $log, input in $findings/:" >&2
    grep -aE 'ERROR|runtime error|fuzz:|SUMMARY|Test unit written' "$log" | head -20 >&2 || true
    status=1
  fi
done
exit "$status"
