#!/usr/bin/env bash
# Configures, builds and runs the whole test suite (benchmarks are built, not run).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${SRPS_BUILD_DIR:-build}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --parallel "$(nproc)"
ctest --test-dir "$build" --output-on-failure --parallel "$(nproc)"
