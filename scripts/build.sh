#!/usr/bin/env bash
# Configures and builds msdsynth into build/ (the command-line contract of docs/design.md).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release ${MSD_CMAKE_ARGS:-} >/dev/null
cmake --build build -j"$(nproc)"
