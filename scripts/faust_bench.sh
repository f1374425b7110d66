#!/bin/sh
# Faust mi.lib against msdsynth on the same N-mass string (bench/engine/bench_faust.cpp).
# Needs Debian's faust package (2.54.9: apt-get install -y faust) and a build of msd_engine.
# Generates the Faust C++ into OUT (not committed), compiles it with -O3 -march=native, and
# runs both benchmarks in one process, 5 repetitions, medians.
# Usage: scripts/faust_bench.sh [BUILD_DIR] [MASSES] [OUT_DIR]
set -e
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
masses=${2:-100}
out=${3:-$build/faust-bench}
mkdir -p "$out"
cmake --build "$build" --target msd_engine
python3 "$root/bench/engine/faust_string.py" "$masses" > "$out/string.dsp"
start=$(date +%s.%N)
faust -double -cn FaustString "$out/string.dsp" -o "$out/faust_string.h"
g++ -std=c++20 -O3 -march=native -DNDEBUG -DMSD_FAUST_MASSES="$masses" -I"$root" -I"$out" \
  -I/usr/include/eigen3 "$root/bench/engine/bench_faust.cpp" "$build/engine/libmsd_engine.a" \
  -lbenchmark -lpthread -o "$out/bench_faust"
end=$(date +%s.%N)
echo "faust + g++ for $masses masses: $(echo "$end - $start" | bc) s"
"$out/bench_faust" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true |
  grep -E "median|Run on|CPU"
