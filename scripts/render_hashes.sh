#!/bin/bash
# The byte-identity check of a refactoring (issue 25): renders every bundled preset (float
# WAV, 256- and 64-frame blocks; string and additive also with --trace), and simulates every
# preset scene and example for 2,000 ticks, with BUILD/msdsynth; writes OUTDIR/*.wav, *.csv
# and OUTDIR.sha (one sha256 a file). Run it on the commit before and after, then
# `diff BEFORE.sha AFTER.sha`. Usage: scripts/render_hashes.sh BUILD OUTDIR
set -u
build=$1
out=$2
mkdir -p "$out"
rm -f "$out"/*
cd "$(dirname "$0")/.."
for p in additive bell delaunay flock granular keys membrane scale13 sine string; do
  "$build"/msdsynth render $p -o "$out/$p.wav" --float >/dev/null 2>&1 || echo "render $p failed"
  "$build"/msdsynth render $p -o "$out/$p.b64.wav" --block 64 --float >/dev/null 2>&1 ||
    echo "render $p --block 64 failed"
done
for p in string additive; do
  "$build"/msdsynth render $p -o "$out/$p.traced.wav" --float --trace "$out/$p.trace.csv" \
    --trace-mass 3 >/dev/null 2>&1 || echo "render $p --trace failed"
done
for f in presets/*/*.toml presets/examples/*.msd presets/examples/*.toml; do
  n=$(echo "$f" | tr / _)
  "$build"/msdsynth simulate "$f" --ticks 2000 -o "$out/$n.csv" >/dev/null 2>&1 ||
    echo "simulate $f failed"
done
(cd "$out" && sha256sum ./*.wav ./*.csv) >"$out.sha"
wc -l <"$out.sha"
