#!/bin/bash
# Every row of issue 29's table, and the scaling plot, from one build. For a quiet window: the
# figures are medians of REPS repetitions under taskset, and each ratio (old kernel against new,
# 2 threads against 1) is measured in one run of one binary.
#
#   bench/issue29.sh [BUILD_DIR] [REPS]      (default build, 5)
#
# Rows:
#   1-2  plate/0/SIDE against plate/1/SIDE   (scattering = the kernels before issue 29, gathered)
#   3    membrane/L/G                        (ground damping on, G = 1, and set to 0)
#   4    threads/N/64                        (the 64 x 64 plate on 1 and 2 threads, x real time)
#        and `msdsynth render` of that plate, process start included, 1 and 2 threads
#   5    scripts/faust_bench.sh              (the 100-mass string against Faust mi.lib)
#   6    bench_polyphony Layout/wide/32      (32 held copies)
#   plot threads/N/SIDE, 1,045 to 100,101 elements -> docs/figures/issue29_scaling.png
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
reps=${2:-5}
out=$build/issue29
mkdir -p "$out"
cmake --build "$build" -j2 --target bench_speed bench_polyphony msdsynth >/dev/null
speed=$build/bench/speed/bench_speed
common=(--benchmark_repetitions="$reps" --benchmark_report_aggregates_only=true
  --benchmark_format=json)

echo "== rows 1-3: one core (taskset -c 1), medians of $reps"
taskset -c 1 "$speed" --benchmark_filter='^(plate|membrane)/' "${common[@]}" >"$out/one.json"
echo "== row 4 and the plot: two cores (taskset -c 0,1)"
taskset -c 0,1 "$speed" --benchmark_filter='^threads/' "${common[@]}" >"$out/threads.json"

/usr/bin/python3 - "$out/one.json" "$out/threads.json" <<'PY'
import json, sys
def medians(path):
    out = {}
    for b in json.load(open(path))["benchmarks"]:
        if b.get("aggregate_name") == "median":
            out[b["run_name"].split("/min_time")[0].split("/real_time")[0]] = b
    return out
one, thr = medians(sys.argv[1]), medians(sys.argv[2])
print("| row | scattering (old) ns/elem | gathered (new) ns/elem | old / new |")
print("| --- | --- | --- | --- |")
for side in (8, 16, 32, 64):
    a, b = one["plate/0/%d" % side], one["plate/1/%d" % side]
    print("| plate %d x %d (%d elements) | %.2f | %.2f | %.2f |" % (
        side, side, b["elements"], a["ns_per_elem"], b["ns_per_elem"],
        a["ns_per_elem"] / b["ns_per_elem"]))
for layout, name in ((0, "scattering"), (1, "gathered")):
    on, off = one["membrane/%d/1" % layout], one["membrane/%d/0" % layout]
    print("| membrane, %s: ground damping on %.2f, off %.2f ns/elem | cost %+.0f %% |" % (
        name, on["ns_per_elem"], off["ns_per_elem"],
        100 * (on["ns_per_elem"] / off["ns_per_elem"] - 1)))
t1, t2 = thr["threads/1/64"], thr["threads/2/64"]
print("| plate 64 x 64 (%d elements): 1 thread %.3f x real time, 2 threads %.3f, ratio %.2f |" % (
    t1["elements"], t1["x_realtime"], t2["x_realtime"], t1["x_realtime"] / t2["x_realtime"]))
PY

/usr/bin/python3 "$root/bench/issue29_plot.py" "$out/threads.json" \
  "$root/docs/figures/issue29_scaling.png"

echo "== row 4 through render, process start included (wall s for 10 s of audio, medians)"
scene=$out/plate64.toml
cat >"$scene" <<'TOML'
[model]
dims = 3
tick_rate = "audio"
[[generate]]
type = "grid"
name = "plate"
rows = 64
cols = 64
spacing = [1, 1]
fixed_border = true
link = { name = "plate", frequency_hz = 1500, rest_length = 0.5, decay_s = 2 }
[[note]]
type = "strike"
mass = 2080
axis = "z"
hammer_mass = 2
stiffness = 0.05
speed = 300
contact = 1
[[listen]]
mass = 1000
axis = "z"
gain = 16
[[gesture]]
at = 0.01
type = "note"
note = 60
velocity = 120
TOML
for threads in 1 2; do
  cpus=$([ $threads = 1 ] && echo 1 || echo 0,1)
  times=()
  for _ in $(seq "$reps"); do
    s=$(date +%s.%N)
    taskset -c "$cpus" "$build/msdsynth" render "$scene" --seconds 10 --threads $threads \
      --quiet -o "$out/plate64.wav" 2>/dev/null
    times+=("$(echo "$(date +%s.%N) - $s" | bc)")
  done
  printf '%s\n' "${times[@]}" | sort -n | awk -v t=$threads -v n="$reps" \
    '{a[NR]=$1} END {m=a[int((n+1)/2)]; printf "render, %d thread(s): median %.2f s for 10 s (%.3f x real time)\n", t, m, m/10}'
done

echo "== row 5: the 100-mass string against Faust mi.lib (-double, -O3 -march=native)"
taskset -c 1 bash "$root/scripts/faust_bench.sh" "$build" 100 || echo "(faust_bench.sh failed)"
echo "== row 6: polyphony, 32 held copies (bench_polyphony, wide layout)"
taskset -c 1 "$build/bench/poly/bench_polyphony" --benchmark_filter='Layout/wide/32' \
  --benchmark_repetitions="$reps" --benchmark_report_aggregates_only=true | grep -E "median"
