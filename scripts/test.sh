#!/usr/bin/env bash
# Installs dependencies, builds with warnings as errors, and runs the test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${MSD_SKIP_SETUP:-0}" != "1" ]; then bash scripts/setup.sh; fi
MSD_CMAKE_ARGS="-DMSD_WERROR=ON ${MSD_CMAKE_ARGS:-}" bash scripts/build.sh
# The soak runs (label `soak`) are left out: `ctest --test-dir build -L soak` runs them.
ctest --test-dir build --output-on-failure -j"$(nproc)" -LE soak "$@"
