#!/usr/bin/env bash
# The test suite under AddressSanitizer + UndefinedBehaviorSanitizer: configures build-asan/ (g++, -O1 -g,
# -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer on the project's code, the
# DDS service and its child server processes included), builds the tests and runs CTest. A second full build
# (about 25 min on 2 cores), so it is not part of scripts/test.sh. Extra arguments go to ctest (e.g. -R test_cmap).
#
# Debian's LibTorch, Fast DDS, OpenCV, FCL and OMPL are not instrumented: ASan sees their malloc/free and memcpy
# only. LeakSanitizer runs at every process exit; scripts/sanitizers/lsan.supp names the allocations those
# libraries keep until exit by design (thread pools, registries, type-support singletons), nothing of ours.
# Skipped: service_client_example_builds (a build of the client alone, not a test of instrumented code) and the
# Python package (an ASan-instrumented extension needs the runtime preloaded into python3).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" -DC2G_SANITIZE=ON \
  -DC2G_BUILD_BENCHMARKS=OFF -DC2G_BUILD_PYTHON=OFF >/dev/null
cmake --build build-asan -j"${C2G_BUILD_JOBS:-2}"

supp=$PWD/scripts/sanitizers
# new_delete_type_mismatch=0: Fast DDS 2.9 itself deletes an RTPSReader member through a type of another size
# (RTPSReader::~RTPSReader, seen in every test that deletes a participant with readers); not our code.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:detect_odr_violation=0:strict_string_checks=1:new_delete_type_mismatch=0}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$supp/lsan.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1:suppressions=$supp/ubsan.supp}
export C2G_CACHE_DIR=none
unset C2G_DOMAIN_ID
# Instrumented code runs 2-5x slower: generous per-test timeouts, one test at a time per core.
cd build-asan
ctest --output-on-failure -j"${C2G_TEST_JOBS:-2}" --timeout 1800 -E '^service_client_example_builds$' "$@"
