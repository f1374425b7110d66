#!/usr/bin/env bash
# Configures and builds msdsynth into build/ (the command-line contract of docs/design.md).
set -euo pipefail
cd "$(dirname "$0")/.."
# shellcheck source=scripts/build_flags.sh
source scripts/build_flags.sh
# shellcheck disable=SC2086  # MSD_CMAKE_ARGS is a list of flags
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "${MSD_FAST_BUILD_FLAGS[@]}" ${MSD_CMAKE_ARGS:-} >/dev/null
cmake --build build -j"$(nproc)"
