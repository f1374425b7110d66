#!/usr/bin/env bash
# Runs libFuzzer harnesses one after the other (one worker: the machine is shared), each from a
# copy of its committed seed corpus, with the limits of issue 11, under nice -n 19. Logs, the
# grown corpora and any crash/timeout/oom input go to $OUT (default /tmp/msd-fuzz).
#   scripts/fuzz_run.sh SECONDS NAME...   e.g. scripts/fuzz_run.sh 600 scene_toml osc_packet
# TIMEOUT (default 1, issue 11's -timeout=1) is libFuzzer's wall-clock limit on one input.
# Needs the fuzz build (tests/fuzz/README.md): build-fuzz/tests/fuzz/fuzz_NAME.
# libFuzzer stops at the first crash, timeout or oom (kept in artifacts_NAME/); the run is then
# restarted on the grown corpus until SECONDS are used. On a loaded machine a 1 s wall-clock
# timeout under nice -n 19 is CPU starvation (a nice-19 process gets ~1.5 % of a core beside
# builds): there, run with TIMEOUT=10 and judge a hang by the CPU time of the input re-run
# alone (triaged below, and the slowest units with -report_slow_units). (Fork mode, -fork=1,
# deadlocked here in a child's timeout handler.)
set -u
seconds=$1
shift
root=$(cd "$(dirname "$0")/.." && pwd)
out=${OUT:-/tmp/msd-fuzz}
mkdir -p "$out"
for name in "$@"; do
  bin=$root/build-fuzz/tests/fuzz/fuzz_$name
  [ -x "$bin" ] || { echo "fuzz_run: $bin: not built" >&2; continue; }
  corpus=$out/corpus_$name
  mkdir -p "$corpus" "$out/artifacts_$name"
  cp -n "$root/tests/fuzz/corpus/$name/"* "$corpus/" 2>/dev/null
  end=$(($(date +%s) + seconds))
  part=0
  while left=$((end - $(date +%s))); [ "$left" -gt 5 ]; do
    part=$((part + 1))
    log=$out/$name-$part.log
    echo "fuzz_run: $name part $part, $left s, log $log" >&2
    dict=$root/tests/fuzz/$name.dict  # the words that reach issue 28's paths, when there is one
    [ -f "$dict" ] && dictArg=-dict=$dict || dictArg=
    nice -n 19 "$bin" -max_total_time="$left" -timeout="${TIMEOUT:-1}" -rss_limit_mb=2048 \
      -malloc_limit_mb=1024 -print_final_stats=1 -report_slow_units=1 $dictArg \
      -artifact_prefix="$out/artifacts_$name/" "$corpus" >"$log" 2>&1
    echo "fuzz_run: $name part $part exit $?: $(grep -E '^#[0-9]+' "$log" | tail -1)" >&2
    # Triage what stopped it: the artifact alone, its CPU time (user) against its wall time.
    art=$(sed -n 's/.*Test unit written to \(.*\)$/\1/p' "$log" | tail -1)
    if [ -n "$art" ]; then
      /usr/bin/time -f "fuzz_run: triage $art: %e s wall, %U s user, exit %x" \
        "$bin" -timeout=10 "$art" >/dev/null 2>"$log.triage"
      tail -1 "$log.triage" >&2
      sleep 5
    fi
  done
done
