#!/bin/sh
# Runs bench_engine with 5 repetitions and prints the median ns per element-update of each
# benchmark. Usage: bench/engine/medians.sh BUILD_DIR FILTER [more benchmark flags]
build=$1
filter=$2
shift 2
"$build/bench/engine/bench_engine" --benchmark_filter="$filter" --benchmark_repetitions=5 \
  --benchmark_report_aggregates_only=true --benchmark_format=json "$@" 2>/dev/null |
  python3 -c '
import json, sys
for b in json.load(sys.stdin)["benchmarks"]:
    if b.get("aggregate_name") == "median":
        name = b["run_name"].split("/min_time")[0]
        print("%-45s %8.3f ns/elem  (%d elements)" % (name, b["ns_per_elem"], b["elements"]))
'
