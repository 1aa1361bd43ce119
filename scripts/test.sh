#!/usr/bin/env bash
# The README's test command: installs dependencies, builds everything, runs every test through CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
bash scripts/build.sh
# Keep DDS traffic of parallel test runs apart (tests also pick their own domains where they start servers).
export C2G_DOMAIN_ID="${C2G_DOMAIN_ID:-$((RANDOM % 100 + 100))}"
cd build
ctest --output-on-failure -j"${C2G_TEST_JOBS:-2}" --timeout 900
