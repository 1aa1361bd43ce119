#!/usr/bin/env bash
# Configures and builds c2g into build/ (Release, Ninja). Extra arguments go to cmake's configure step.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "$@"
# Two jobs: the LibTorch translation units need about 1.3 GB each.
cmake --build build -j"${C2G_BUILD_JOBS:-2}"
