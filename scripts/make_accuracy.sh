#!/bin/sh
# Regenerates docs/accuracy/: the sweep's CSVs and the error-against-cost plot
# (docs/accuracy.md). Takes about a minute on two shared cores. The plot needs
# python3-matplotlib (scripts/setup.sh).
#   scripts/make_accuracy.sh [BUILD_DIR]     (default: build)
set -eu
cd "$(dirname "$0")/.."
build="${1:-build}"
cmake --build "$build" -j2 --target msdsynth
out=docs/accuracy
mkdir -p "$out"
"$build/msdsynth" accuracy -o "$out/table.csv" --prewarp "$out/prewarp.csv" \
  --divergence "$out/divergence.csv"
/usr/bin/python3 scripts/plot_accuracy.py "$out/table.csv" "$out/error_vs_cost.png" "$out/summary.md"
echo "wrote $out/table.csv, prewarp.csv, divergence.csv, error_vs_cost.png, summary.md"
