#!/bin/sh
# The Faust mi.lib reference of tests/cli/test_audio_rate.cpp: the 100-mass string of
# bench/engine/faust_string.py compiled by Faust (Debian's 2.54.9, -double) and run for
# 4800 samples at 48 kHz; its output is mobile mass m2's displacement. Writes
# tests/cli/data/faust-string100-m2.txt (committed) and the msd twin faust-string100.msd.
# Usage: scripts/make_faust_reference.sh [OUT_DIR]
set -e
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-/tmp/msd-faust-reference}
mkdir -p "$out"
python3 "$root/bench/engine/faust_string.py" 100 > "$out/string.dsp"
faust -double -cn FaustString "$out/string.dsp" -o "$out/faust_string.h"
g++ -std=c++17 -O2 -I"$out" "$root/bench/engine/faust_print.cpp" -o "$out/faust_print"
data="$root/tests/cli/data"
python3 "$root/scripts/make_faust_string.py" 100 > "$data/faust-string100.msd"
{
  echo "# Faust $(faust --version | head -1 | sed 's/.*Version //') mi.lib, -double, 48 kHz:" \
    "m2's displacement, samples 0..4799 (scripts/make_faust_reference.sh)"
  "$out/faust_print" 4800
} > "$data/faust-string100-m2.txt"
echo "wrote $data/faust-string100-m2.txt"
