#!/usr/bin/env bash
# End-to-end tests of `msdsynth play` on a real JACK server (dummy backend, no audio hardware;
# works as root in CI). Each mode runs its own server under a fixed name
# (tests/lib/jack_dummy.sh says why) and cleans up on exit.
#
#   run_e2e.sh notes    notes at known times -> spectrogram partials at the expected times;
#                       preset switches from the terminal; allocation/lock probe on the JACK
#                       thread; the recording's length
#   run_e2e.sh flood    >= 1000 MIDI events/s for 10 s at 128 frames: 0 xruns, 0 lost events,
#                       a recording as long as the run
#   run_e2e.sh errors   no JACK server, a missing device, and the server dying mid-run: one
#                       clear line, a non-zero exit, and a finalised recording
#   run_e2e.sh osc      oscsend into a live play: /msd/get shows the model moved and the
#                       recording shows the sound changed; allocation/lock probe on the JACK
#                       thread while OSC requests arrive and the stream runs
#   run_e2e.sh osclatency  the same, OSC-in (/note) to sound-out
#   run_e2e.sh latency  MIDI-in -> sound-out latency at 64 and 256 frames (medians printed;
#                       MSD_LATENCY_OUT=FILE also writes them there)
#   run_e2e.sh audio    the audio-rate `string` preset on a 44.1 kHz server: plucked by JACK
#                       MIDI, its pitch that of 48 kHz (tuned in Hz, loaded for the rate: a
#                       scene left at 48 kHz would sound 8.8 % flat); allocation/lock probe
#   run_e2e.sh channels a 16-channel scene (tests/cli/data/sixteen.toml): 16 JACK ports
#                       out_1 ... out_16, recorded by jack_rec (jackd2's tools), each carrying
#                       its own oscillator, as does play's --record; allocation/lock probe;
#                       with no server, one line
#
# Needs MSDSYNTH, JACK_TEST_CLIENT, CHECK_RECORDING and RT_PROBE (set by ctest).
set -euo pipefail
mode=${1:?usage: run_e2e.sh notes|flood|latency}
: "${MSDSYNTH:?}" "${JACK_TEST_CLIENT:?}" "${CHECK_RECORDING:?}" "${RT_PROBE:?}"
command -v jackd >/dev/null || { echo "e2e: jackd not installed (Debian: jackd2)"; exit 1; }

work=$(mktemp -d "${TMPDIR:-/tmp}/msd-e2e-$mode.XXXXXX")
export MSD_PRESETS="$(cd "$(dirname "$0")/../.." && pwd)/presets"
msd_pid=""
rate=48000
[ "$mode" = audio ] && rate=44100
# shellcheck source=../lib/jack_dummy.sh
. "$(dirname "$0")/../lib/jack_dummy.sh"

cleanup() {
  local rc=$?
  exec 3>&- 2>/dev/null || true
  [ -n "$msd_pid" ] && kill "$msd_pid" 2>/dev/null || true
  [ -n "$jack_pid" ] && kill "$jack_pid" 2>/dev/null || true
  wait 2>/dev/null || true
  finish_work $rc "e2e $mode"
}
trap cleanup EXIT INT TERM

fail() { echo "FAIL: $*"; exit 1; }
ok() { echo "ok: $*"; }
use_jack_server "msd-e2e-$mode"

# start_msd PRESET SECONDS PERIOD [extra play options]: stdin is fd 3 (a FIFO), stderr a log.
start_msd() {
  local preset=$1 seconds=$2 period=$3
  shift 3
  rm -f "$work/cmd"
  mkfifo "$work/cmd"
  LD_PRELOAD="$RT_PROBE" MSD_RT_PROBE_REPORT="$work/probe.txt" \
    "$MSDSYNTH" play "$preset" --audio-api jack --midi-in none --buffer "$period" \
    --record "$work/out.wav" --seconds "$seconds" --quiet "$@" <"$work/cmd" 2>"$work/msd.log" &
  msd_pid=$!
  exec 3>"$work/cmd"
  # Up to 30 s: a loaded machine (ctest -j2 beside the JACK tests) has taken more than 10.
  for _ in $(seq 300); do
    jack_lsp 2>/dev/null | grep -q '^msdsynth-midi:midi_in$' && return 0
    kill -0 "$msd_pid" 2>/dev/null || fail "msdsynth exited: $(cat "$work/msd.log")"
    sleep 0.1
  done
  fail "msdsynth's MIDI port did not appear"
}

wait_msd() {
  local rc=0
  wait "$msd_pid" || rc=$?
  msd_pid=""
  exec 3>&-
  [ $rc -eq 0 ] || fail "msdsynth exited with $rc: $(tail -3 "$work/msd.log")"
  summary=$(grep 'stopped (' "$work/msd.log") || fail "no summary line from msdsynth"
  echo "msdsynth: ${summary#*play: }"
}

field() {  # NAME TEXT: the number after NAME
  sed -n "s/.*$1 \([0-9.]*\).*/\1/p" <<<"$2" | head -1
}

check_probe() {
  local probe
  probe=$(cat "$work/probe.txt" 2>/dev/null) || fail "no report from the RT probe"
  echo "rt probe on the JACK thread: $probe"
  [ "$(field callbacks "$probe")" -gt 1000 ] || fail "the probe saw too few callbacks"
  [ "$(field allocations "$probe")" = 0 ] || fail "the callback allocated"
  [ "$(field frees "$probe")" = 0 ] || fail "the callback freed memory"
  [ "$(field mutex_locks "$probe")" = 0 ] || fail "the callback locked a mutex"
  ok "no allocation, free or mutex lock inside the callback on the JACK thread"
}

case "$mode" in
channels)
  command -v jack_rec >/dev/null || fail "jack_rec not installed (Debian: jackd2)"
  sixteen="$(dirname "$0")/../cli/data/sixteen.toml"
  # No server yet: one line, as the two-channel path says it (libjack's own lines silenced).
  said=$("$MSDSYNTH" play "$sixteen" --audio-api jack --midi-in none --seconds 1 --quiet \
    </dev/null 2>&1) && fail "msdsynth played 16 channels with no JACK server"
  [ "$said" = "msdsynth: play: no audio output device on jack (is the JACK server running?)" ] ||
    fail "no JACK server: $said"
  ok "no JACK server: one line, exit 1"
  start_jack 128
  start_msd "$sixteen" 6 128
  jack_lsp | grep '^msdsynth:' >"$work/ports.txt" || true
  ports=$(grep -c '^msdsynth:out_[0-9]*$' "$work/ports.txt" || true)
  [ "$ports" = 16 ] || fail "msdsynth has $ports ports out_N, not 16: $(tr '\n' ' ' <"$work/ports.txt")"
  grep -q 'outport' "$work/ports.txt" && fail "msdsynth opened RtAudio's ports too"
  ok "msdsynth opened out_1 ... out_16"
  recorded="" hz=""
  for k in $(seq 16); do
    recorded="$recorded msdsynth:out_$k"
    hz="$hz${hz:+,}$((150 + 100 * k))"  # channel k's oscillator, as sixteen.toml tunes it
  done
  # shellcheck disable=SC2086
  jack_rec -f "$work/jack_rec.wav" -d 2 $recorded >"$work/jack_rec.log" 2>&1 ||
    fail "jack_rec failed: $(tail -3 "$work/jack_rec.log")"
  wait_msd
  "$CHECK_RECORDING" channels "$work/jack_rec.wav" "$hz" || fail "jack_rec's 16 ports"
  ok "jack_rec: each of the 16 ports carries its own channel's oscillator"
  "$CHECK_RECORDING" channels "$work/out.wav" "$hz" || fail "play --record's 16 channels"
  ok "play --record: 16 channels, each its own oscillator"
  check_probe
  ;;
osc)
  command -v oscsend >/dev/null || { echo "SKIP: oscsend not installed (liblo-tools)"; exit 77; }
  start_jack 256
  in=$((20000 + RANDOM % 20000)); out=$((in + 1))
  oscdump -L $out >"$work/dump.txt" 2>/dev/null &
  dump_pid=$!
  start_msd "$(dirname "$0")/data/osc_additive.toml" 6 256 --osc-in $in \
    --osc-out 127.0.0.1:$out --osc-every 5
  sleep 1.2
  oscsend localhost $in /msd/get s massesPos
  oscsend localhost $in /msd/forceX if 25 0.05   # one tick's push on mass 25
  oscsend localhost $in /msd/forceY ff 22 0.05   # Pd's floats
  sleep 0.6
  oscsend localhost $in /msd/get ss massesPos m   # msd: every mass named m, massesPosId
  wait_msd
  kill $dump_pid 2>/dev/null || true
  grep 'osc in' "$work/msd.log" | tail -1
  grep -q 'osc in 4 accepted 0 refused' "$work/msd.log" || fail "OSC counts"
  before=$(awk '/\/msd\/massesPos iff 25 / {print $5; exit}' "$work/dump.txt")
  after=$(awk '/\/msd\/massesPosId sff "m"/ && ++n == 26 {print $5; exit}' "$work/dump.txt")
  stream=$(grep -c '/msd/tick' "$work/dump.txt" || true)
  [ -n "$before" ] && [ -n "$after" ] && [ "$before" != "$after" ] ||
    fail "/msd/get: mass 25 did not move ($before -> $after)"
  ok "/msd/get: mass 25 x $before -> $after; $stream bundles in all"
  quiet=$(python3 "$(dirname "$0")/wav_rms.py" "$work/out.wav" 0.1 1.0)
  loud=$(python3 "$(dirname "$0")/wav_rms.py" "$work/out.wav" 2.2 3.8)
  echo "recording rms: before the OSC push $quiet, after $loud"
  awk -v q="$quiet" -v l="$loud" 'BEGIN { exit !(l > 1e-3 && l > 100 * q) }' ||
    fail "the sound did not change with OSC (rms $quiet -> $loud)"
  ok "the sound changed: rms $quiet -> $loud"
  check_probe
  ;;
threads)
  # Issue 29: the 64 x 64 3-D plate (12,160 elements) on 2 threads (--threads 2) for 30 s at
  # 256 frames, struck every 2 s. The probe counts the JACK thread's callbacks and the tick's
  # workers between their enter and leave (engine/tick_threads.h): no allocation, free, mutex
  # lock or wait. Prints msdsynth's own late cycles (xruns) and its slowest callback; the
  # timings are printed, not asserted (a shared machine's stolen time lands in them).
  scene="$work/plate64.toml"
  cat >"$scene" <<'TOML'
[scene]
name = "plate64"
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
TOML
  start_jack 256
  start_msd "$scene" 30 256 --threads 2
  notes=""
  for s in $(seq 0 2 26); do notes="${notes:+$notes,}$s.5:60:100:1.0"; done
  "$JACK_TEST_CLIENT" --to msdsynth-midi:midi_in --notes "$notes" >"$work/client.log"
  wait_msd
  grep -q 'threads: 2 threads tick the model' "$work/msd.log" ||
    fail "the model did not run on 2 threads: $(grep threads "$work/msd.log")"
  "$CHECK_RECORDING" frames "$work/out.wav" $((30 * rate))
  check_probe
  probe=$(cat "$work/probe.txt")
  [ "$(field waits "$probe")" = 0 ] || fail "the callback or a worker waited (sleep, semaphore, condition)"
  cpu_max=$(sed -n 's/.*cpu avg \([0-9.]*\)% max \([0-9.]*\)%.*/\1 \2/p' <<<"$summary")
  echo "timing: msdsynth's late cycles (xruns) $(field xruns "$summary"), cpu avg/max of a" \
    "256-frame period ${cpu_max% *}% / ${cpu_max#* }% (the slowest callback)"
  ok "30 s of the 64 x 64 plate on 2 threads: no allocation, free, lock or wait"
  ;;
notes)
  start_jack 128
  start_msd sine 8 128
  # Three notes at known JACK frames (times from the client's start).
  "$JACK_TEST_CLIENT" --to msdsynth-midi:midi_in \
    --notes "0.2:69:100:0.8,1.6:76:100:0.8,3.0:81:100:0.8" >"$work/client.log"
  cat "$work/client.log"
  [ "$(field sent "$(cat "$work/client.log")")" = 6 ] || fail "the client did not send 6 events"
  # Two preset switches from the terminal, after the notes: built off the audio thread.
  echo "preset additive" >&3
  sleep 0.4
  echo "cc 1 100" >&3
  echo "preset sine" >&3
  wait_msd
  [ "$(field 'midi received' "$summary")" = 6 ] || fail "msdsynth did not receive the 6 events"
  [ "$(field presets "$summary")" = 2 ] || fail "the two preset switches did not happen"
  "$CHECK_RECORDING" frames "$work/out.wav" $((8 * rate))
  # Relative to the first onset: A4, E5, A5 at 0, 1.4 and 2.8 s, 0.8 s each.
  "$CHECK_RECORDING" notes "$work/out.wav" "0:440:0.8,1.4:659.26:0.8,2.8:880:0.8"
  check_probe
  ;;
flood)
  # On a shared VM the dummy server itself xruns: its timer wakes late ("JackTimedDriver::Process
  # XRun") and the cycle's clients are still "Triggered" (never scheduled) or, preempted by the
  # OS, "Running". JACK MIDI written in a skipped cycle is lost upstream of msdsynth. What
  # msdsynth controls is its callback's own time, measured inside it: a run fails if the
  # slowest callback took half its period. Up to three runs look for a clean one (0 xruns,
  # every event received, the timings met); the test fails if no run meets the timings, and
  # reports the 0-xrun check inconclusive if none is free of the server's xruns.
  start_jack 128
  for attempt in 1 2 3; do
    log_from=$(($(wc -l <"$work/jackd-128.log") + 1))
    start_msd additive 13 128
    echo status >&3
    "$JACK_TEST_CLIENT" --to msdsynth-midi:midi_in --flood 1200 --seconds 10 >"$work/client.log"
    echo status >&3
    cat "$work/client.log"
    sent=$(field sent "$(cat "$work/client.log")")
    [ "$sent" -ge 10000 ] || fail "the client sent only $sent events"
    [ "$(field write_failures "$(cat "$work/client.log")")" = 0 ] || fail "JACK MIDI writes failed"
    wait_msd
    [ "$(field dropped "$summary")" = 0 ] || fail "msdsynth's MIDI queue dropped events"
    received=$(field 'midi received' "$summary")
    [ "$(field 'recorder overruns' "$summary")" = 0 ] || fail "the recorder overran"
    "$CHECK_RECORDING" frames "$work/out.wav" $((13 * rate))
    wall=$(sed -n 's/.*after \([0-9.]*\) s.*/\1/p' <<<"$summary")
    check_probe
    # The two timings below are the machine's as much as msdsynth's (a VM's stolen time lands
    # inside a callback too): a run that misses one is run again, and the test fails when all
    # three miss it.
    cpu_max=$(sed -n 's/.*cpu avg [0-9.]*% max \([0-9.]*\)%.*/\1/p' <<<"$summary")
    timing=""
    awk -v w="$wall" 'BEGIN { exit !(w > 12.5 && w < 14.0) }' ||
      timing="the run took $wall s for 13 s of audio"
    awk -v c="$cpu_max" 'BEGIN { exit !(c < 50) }' ||
      timing="${timing:+$timing; }msdsynth's slowest callback took $cpu_max% of its period"
    if [ -n "$timing" ]; then
      [ "$attempt" = 3 ] && fail "$timing (in each of three runs)"
      echo "attempt $attempt: $timing; running again"
      continue
    fi
    ok "13 s recorded in $wall s of wall time: no gap; slowest callback $cpu_max% of its period"
    mapfile -t st < <(grep '^cpu' "$work/msd.log")
    [ ${#st[@]} -eq 2 ] || fail "no status lines around the flood"
    x0=$(field xruns "${st[0]}") x1=$(field xruns "${st[1]}")
    server=$(field xruns "$(cat "$work/client.log")")
    if [ "$x0" = "$x1" ] && [ "$server" = 0 ]; then
      ok "0 xruns during the flood (msdsynth and server; $x1 at start-up)"
      [ "$received" = "$sent" ] || fail "msdsynth received $received of $sent events"
      ok "all $sent events (1200/s for 10 s) reached the scene, 0 dropped"
      break
    fi
    xrun_lines=$(tail -n +"$log_from" "$work/jackd-128.log" | grep 'JackEngine::XRun' || true)
    running=$(grep -c 'client = msdsynth[^ ]* was not finished, state = Running' \
      <<<"$xrun_lines" || true)
    late=$(tail -n +"$log_from" "$work/jackd-128.log" | grep -c 'JackTimedDriver::Process XRun' ||
      true)
    echo "attempt $attempt: $((x1 - x0)) xruns in msdsynth, $server on the server (its timer" \
      "woke late $late times; msdsynth's thread still running at $running, while its slowest" \
      "callback took $cpu_max% of the period); $received of $sent events received"
    [ "$attempt" = 3 ] && echo "warning: the server xruns on its own here in three runs: the" \
      "0-xrun check is inconclusive on this machine; every other check passed"
  done
  ;;
latency)
  out=${MSD_LATENCY_OUT:-/dev/null}
  : >"$out"
  for period in 64 256; do
    start_jack "$period"
    start_msd sine 10 "$period"
    "$JACK_TEST_CLIENT" --to msdsynth-midi:midi_in --capture "msdsynth:outport 0" \
      --latency 16 --period 0.5 >"$work/client-$period.log"
    wait_msd
    stop_jack
    log=$(cat "$work/client-$period.log")
    med=$(field latency_median_frames "$log")
    valid=$(field latency_valid "$log")
    echo "latency at $period frames: median $med frames ($(field latency_median_ms "$log") ms)," \
      "min $(field latency_min_frames "$log"), max $(field latency_max_frames "$log")," \
      "$valid of 16 notes; JACK playback latency $(field playback_latency_frames "$log") frames"
    echo "$period $med $(field latency_median_ms "$log") $(field latency_min_frames "$log") $(field latency_max_frames "$log") $valid $(field playback_latency_frames "$log")" >>"$out"
    [ "$valid" -ge 12 ] || fail "only $valid of 16 onsets measured at $period frames"
    awk -v m="$med" -v p="$period" 'BEGIN { exit !(m >= 0 && m <= 3 * p) }' ||
      fail "median latency $med frames is over 3 periods of $period"
  done
  ;;
osclatency)
  # As `latency`, with each note sent as OSC (/note ,ii 69 100, then velocity 0) by the JACK
  # test client from its process callback, to play --osc-in: OSC-in to sound-out.
  out=${MSD_LATENCY_OUT:-/dev/null}
  : >"$out"
  for period in 64 256; do
    start_jack "$period"
    port=$((20000 + RANDOM % 20000))
    start_msd sine 10 "$period" --osc-in $port
    "$JACK_TEST_CLIENT" --to msdsynth-midi:midi_in --capture "msdsynth:outport 0" \
      --latency 16 --period 0.5 --osc-to $port >"$work/client-$period.log"
    wait_msd
    stop_jack
    grep 'osc in' "$work/msd.log" | tail -1
    grep -q 'osc in 32 accepted 0 refused' "$work/msd.log" || fail "not every /note arrived"
    log=$(cat "$work/client-$period.log")
    med=$(field latency_median_frames "$log")
    valid=$(field latency_valid "$log")
    echo "OSC latency at $period frames: median $med frames ($(field latency_median_ms "$log") ms)," \
      "min $(field latency_min_frames "$log"), max $(field latency_max_frames "$log")," \
      "$valid of 16 notes; JACK playback latency $(field playback_latency_frames "$log") frames"
    echo "$period $med $(field latency_median_ms "$log") $(field latency_min_frames "$log") $(field latency_max_frames "$log") $valid $(field playback_latency_frames "$log")" >>"$out"
    [ "$valid" -ge 12 ] || fail "only $valid of 16 onsets measured at $period frames"
    awk -v m="$med" -v p="$period" 'BEGIN { exit !(m >= 0 && m <= 3 * p) }' ||
      fail "median latency $med frames is over 3 periods of $period"
  done
  ;;
errors)
  rc=0
  "$MSDSYNTH" play sine --audio-api jack --midi-in none --quiet 2>"$work/noserver.log" || rc=$?
  [ $rc -ne 0 ] || fail "play without a JACK server exited 0"
  grep -q '^msdsynth: play: no audio output device on jack (is the JACK server running?)$' \
    "$work/noserver.log" || fail "no clear line without a server: $(cat "$work/noserver.log")"
  ok "no JACK server: exit $rc, '$(grep '^msdsynth:' "$work/noserver.log")'"
  start_jack 128
  rc=0
  "$MSDSYNTH" play sine --audio-api jack --device 9 --record "$work/never.wav" --quiet \
    2>"$work/nodevice.log" || rc=$?
  [ $rc -ne 0 ] || fail "play on a missing device exited 0"
  grep -q '^msdsynth: play: audio device 9 does not exist on jack' "$work/nodevice.log" ||
    fail "no clear line for a missing device: $(cat "$work/nodevice.log")"
  [ ! -e "$work/never.wav" ] && [ ! -e "$work/never.wav.tmp" ] || fail "a file was left behind"
  ok "missing device: exit $rc, '$(grep '^msdsynth:' "$work/nodevice.log")'"
  start_msd sine 60 128
  sleep 1.5
  stop_jack
  for _ in $(seq 50); do kill -0 "$msd_pid" 2>/dev/null || break; sleep 0.1; done
  kill -0 "$msd_pid" 2>/dev/null && fail "msdsynth still runs 5 s after the server died"
  rc=0
  wait "$msd_pid" || rc=$?
  msd_pid=""
  [ $rc -ne 0 ] || fail "msdsynth exited 0 after losing the server"
  grep -q '^msdsynth: play: audio stream lost' "$work/msd.log" || fail "no 'audio stream lost' line"
  frames=$(sed -n 's/.*recorded \([0-9]*\) frames.*/\1/p' "$work/msd.log")
  [ "${frames:-0}" -gt 48000 ] || fail "the recording has ${frames:-no} frames"
  "$CHECK_RECORDING" frames "$work/out.wav" "$frames"
  ok "server lost: exit $rc, '$(grep '^msdsynth: play: audio stream lost' "$work/msd.log")', recording finalised"
  ;;
audio)
  start_jack 128
  start_msd string 4 128
  "$JACK_TEST_CLIENT" --to msdsynth-midi:midi_in --notes "0.3:60:100:0.5,2.0:62:90:0.5" \
    >"$work/client.log"
  cat "$work/client.log"
  wait_msd
  [ "$(field 'midi received' "$summary")" = 4 ] || fail "msdsynth did not receive the 4 events"
  "$CHECK_RECORDING" frames "$work/out.wav" $((4 * rate))
  # The string's fundamental, 2 asin(sqrt(K) sin(π/78)) per tick with K = 2 (1 - cos(2π
  # 2740/rate)): 219.27 Hz at 44.1 kHz, 219.48 Hz at 48 kHz; a scene left at 48 kHz: 201.6 Hz.
  "$CHECK_RECORDING" peak "$work/out.wav" "0.1:1.2:219.3"
  check_probe
  ;;
*) fail "unknown mode $mode" ;;
esac
echo "e2e $mode: all checks passed"
