#!/usr/bin/env bash
# The plugin in jalv (console), headless on a JACK dummy server at 48 kHz / 64 frames:
# MIDI notes from jack_midiseq, the output recorded by jack_rec.
#  1. With the scale13 preset: silence before the notes, sound after.
#  2. While the notes play, the sine preset (a scene change through the worker: restore,
#     load, swap between blocks) leaves no gap longer than one block in the recording, and
#     the plugin's run() and work_response() neither allocate, free nor lock a mutex on JACK's
#     thread (RT_PROBE, preloaded into jalv, counts them). The longest run() is printed
#     ($MSD_LV2_STATS, thread CPU time), not asserted: on a loaded machine one block's time is
#     noise, and bench/lv2 (bench_plugin) measures the plugin's cost.
# Usage: run_jalv.sh BUNDLE_DIR GAP_CHECK [RT_PROBE] (ctest passes all three when it can).
# A sanitizer build of the plugin (scripts/sanitize.sh, issue 28's H23) runs in jalv, which is
# not instrumented, with the sanitizer's runtime preloaded: MSD_JALV_SANITIZER_RUNTIME names it
# (ctest sets it in build-asan). There the RT probe is not preloaded (ASan replaces malloc
# itself), and a sanitizer report stops jalv, which fails the run.
set -euo pipefail
bundle=${1:?usage: run_jalv.sh BUNDLE_DIR GAP_CHECK}
gap_check=${2:?}
rt_probe=${3:-}
for tool in jackd jalv jack_midiseq jack_rec jack_connect jack_lsp; do
  command -v $tool >/dev/null || { echo "jalv e2e: $tool not installed (Debian: jalv, jackd2)"; exit 1; }
done
work=$(mktemp -d "${TMPDIR:-/tmp}/msd-lv2-jalv.XXXXXX")
rate=48000
period=64
uri=https://msdsynth.org/lv2/instrument
jalv_pid="" seq_pid="" rec_pid=""
# shellcheck source=../lib/jack_dummy.sh
. "$(dirname "$0")/../lib/jack_dummy.sh"
fail() { echo "FAIL: $*"; exit 1; }
ok() { echo "ok: $*"; }
cleanup() {
  local rc=$?
  local tail_pid
  tail_pid=$(cat "$work/tail.pid" 2>/dev/null || true)
  for p in $rec_pid $seq_pid $jalv_pid $tail_pid $jack_pid; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  stop_jack
  finish_work $rc "lv2 jalv e2e"
}
trap cleanup EXIT INT TERM
use_jack_server msd-lv2-jalv
start_jack $period

export LV2_PATH=$(dirname "$bundle")
: >"$work/cmd"  # jalv's console reads its commands from here
sanitizer=${MSD_JALV_SANITIZER_RUNTIME:-}
[ -z "$sanitizer" ] || rt_probe=""
preload="${sanitizer:-$rt_probe}"
(echo $BASHPID >"$work/tail.pid"; exec tail -f "$work/cmd") |
  LD_PRELOAD="$preload" MSD_RT_PROBE_REPORT="$work/probe.txt" MSD_LV2_STATS=1 \
    jalv -n msd-jalv "$uri" >"$work/jalv.log" 2>&1 &
jalv_pid=$!
send() { echo "$1" >>"$work/cmd"; }
for _ in $(seq 100); do
  jack_lsp 2>/dev/null | grep -q '^msd-jalv:out_r$' && break
  kill -0 "$jalv_pid" 2>/dev/null || fail "jalv exited: $(cat "$work/jalv.log")"
  sleep 0.1
done
jack_lsp | grep -q '^msd-jalv:midi_in$' || fail "jalv's ports did not appear: $(jack_lsp | tr '\n' ' ')"
send "presets"  # jalv reads the presets' states in (as its menu does), then applies one
send "preset $uri#preset-scale13"
for _ in $(seq 50); do
  grep -q 'loaded .*scale13.toml' "$work/jalv.log" && break
  sleep 0.1
done
grep -q 'loaded .*scale13.toml' "$work/jalv.log" || fail "the scale13 preset did not load: $(cat "$work/jalv.log")"

# Held notes that overlap, looping each second: C4 [0, 0.75 s), E4 [0.5 s, 0.98 s).
jack_midiseq msd-seq 48000 0 60 36000 24000 64 23000 >"$work/seq.log" 2>&1 &
seq_pid=$!
for _ in $(seq 50); do jack_lsp 2>/dev/null | grep -q '^msd-seq:out$' && break; sleep 0.1; done
jack_rec -f "$work/out.wav" -d 4 -b 32 msd-jalv:out_l msd-jalv:out_r >"$work/rec.log" 2>&1 &
rec_pid=$!
sleep 1.0  # recorded: silence, no notes yet
jack_connect msd-seq:out msd-jalv:midi_in
sleep 1.5  # notes in scale13
send "preset $uri#preset-sine"
wait "$rec_pid" || true
rec_pid=""
grep -q 'loaded .*sine.toml' "$work/jalv.log" || fail "the sine preset did not load: $(cat "$work/jalv.log")"
kill -INT "$jalv_pid"
for _ in $(seq 50); do kill -0 "$jalv_pid" 2>/dev/null || break; sleep 0.1; done
wait "$jalv_pid" 2>/dev/null || true
jalv_pid=""

sanitizer_report() {  # a sanitizer's report in a jalv log, if any
  grep -E 'runtime error:|ERROR: AddressSanitizer|SUMMARY: (Address|Undefined)' "$1" || true
}
if [ -n "$sanitizer" ]; then
  report=$(sanitizer_report "$work/jalv.log")
  [ -z "$report" ] || fail "the sanitizer build of the plugin, under jalv: $report"
  ok "no ASan or UBSan report from the plugin in jalv (MIDI notes, two preset changes)"
fi
# The gap check times the plugin: not the sanitizer run's business (ASan at -O1 is 2-3 times
# slower, and a late cycle there is a gap); the plain build's run checks it.
if [ -z "$sanitizer" ]; then
  "$gap_check" "$work/out.wav" 0.6 $period || fail "the recording (above)"
fi
stats=$(grep -o 'longest run() [0-9.]* us' "$work/jalv.log" | tail -1)
[ -n "$stats" ] || fail "no stats from the plugin: $(cat "$work/jalv.log")"
longest=$(echo "$stats" | awk '{print $3}')
half=$(awk -v p=$period -v r=$rate 'BEGIN{printf "%.1f", 0.5e6 * p / r}')
grep -q 'scene swaps [2-9]' "$work/jalv.log" || fail "fewer than two scene swaps: $(grep stats "$work/jalv.log")"
echo "run(): longest $longest us (thread CPU) of a $period-frame period ($half us is half); $(grep -o 'scene swaps [0-9]*' "$work/jalv.log" | tail -1)"
if [ -n "$rt_probe" ]; then
  probe=$(cat "$work/probe.txt" 2>/dev/null) || fail "no report from the RT probe preloaded into jalv"
  echo "rt probe in the plugin's run() and work_response(): $probe"
  count() { echo "$probe" | grep -o "$1 [0-9]*" | awk '{print $2}'; }
  [ "$(count callbacks)" -gt 1000 ] || fail "the probe saw too few calls of run()"
  [ "$(count allocations)" = 0 ] || fail "the plugin allocated on JACK's thread"
  [ "$(count frees)" = 0 ] || fail "the plugin freed memory on JACK's thread"
  [ "$(count mutex_locks)" = 0 ] || fail "the plugin locked a mutex on JACK's thread"
  ok "no allocation, free or mutex lock in run() or work_response(), over $(grep -o 'scene swaps [0-9]*' "$work/jalv.log" | tail -1)"
fi

# One's own scene, headless (docs/plugin.md, "Your own scene in jalv"): a state folder that
# names it, loaded with `jalv -l DIR`. jalv 1.6's console sets only control ports, so this is
# the way in without a GUI.
state="$work/mine"
mkdir -p "$state"
sed 's/^name = "sine"/name = "mine"/' "$bundle/scenes/sine/sine.toml" | grep -v '^midi = ' >"$state/mine.toml"
cat >"$state/manifest.ttl" <<TTL
@prefix lv2: <http://lv2plug.in/ns/lv2core#> .
@prefix pset: <http://lv2plug.in/ns/ext/presets#> .
@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .
<state.ttl> a pset:Preset ;
	lv2:appliesTo <$uri> ;
	rdfs:seeAlso <state.ttl> .
TTL
cat >"$state/state.ttl" <<TTL
@prefix lv2: <http://lv2plug.in/ns/lv2core#> .
@prefix pset: <http://lv2plug.in/ns/ext/presets#> .
@prefix state: <http://lv2plug.in/ns/ext/state#> .
<> a pset:Preset ;
	lv2:appliesTo <$uri> ;
	state:state [
		<$uri#scene> <mine.toml>
	] .
TTL
: >"$work/cmd2"
(echo $BASHPID >"$work/tail.pid"; exec tail -f "$work/cmd2") |
  LD_PRELOAD="$sanitizer" MSD_LV2_STATS=1 jalv -n msd-jalv-own -l "$state" "$uri" >"$work/jalv2.log" 2>&1 &
jalv_pid=$!
for _ in $(seq 100); do
  grep -q 'loaded .*mine.toml' "$work/jalv2.log" && break
  kill -0 "$jalv_pid" 2>/dev/null || fail "jalv -l exited: $(cat "$work/jalv2.log")"
  sleep 0.1
done
grep -q 'loaded .*mine.toml' "$work/jalv2.log" || fail "jalv -l did not load the state's scene: $(cat "$work/jalv2.log")"
kill -INT "$jalv_pid"
for _ in $(seq 50); do kill -0 "$jalv_pid" 2>/dev/null || break; sleep 0.1; done
wait "$jalv_pid" 2>/dev/null || true
jalv_pid=""
if [ -n "$sanitizer" ]; then
  report=$(sanitizer_report "$work/jalv2.log")
  [ -z "$report" ] || fail "the sanitizer build of the plugin, restoring a state under jalv: $report"
fi
ok "jalv -l DIR loaded a state folder's own scene ($(grep -o 'loaded .*mine.toml' "$work/jalv2.log" | head -1))"
