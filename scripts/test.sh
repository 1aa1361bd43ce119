#!/usr/bin/env bash
# The README's test command: installs dependencies, builds everything, runs every test through CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
bash scripts/build.sh
# The service tests pick a free DDS domain each (lock files), so parallel tests keep apart; a C2G_DOMAIN_ID set
# here would put them all on one domain.
unset C2G_DOMAIN_ID
cd build
ctest --output-on-failure -j"${C2G_TEST_JOBS:-2}" --timeout 900
