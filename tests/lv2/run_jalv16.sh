#!/usr/bin/env bash
# https://msdsynth.org/lv2/instrument-16 in jalv (console), headless on a JACK dummy server:
# a state folder names tests/cli/data/sixteen.toml (an oscillator a channel), jalv -l loads
# it, jalv opens the plugin's 16 audio outputs as JACK ports out_1 ... out_16, jack_rec
# records them, and each port's loudest peak is its channel's oscillator (within 1 %).
# Usage: run_jalv16.sh BUNDLE_DIR CHECK_RECORDING (ctest passes both).
set -euo pipefail
bundle=${1:?usage: run_jalv16.sh BUNDLE_DIR CHECK_RECORDING}
check_recording=${2:?}
for tool in jackd jalv jack_rec jack_lsp; do
  command -v $tool >/dev/null || { echo "jalv16 e2e: $tool not installed (Debian: jalv, jackd2)"; exit 1; }
done
work=$(mktemp -d "${TMPDIR:-/tmp}/msd-lv2-jalv16.XXXXXX")
rate=48000
uri=https://msdsynth.org/lv2/instrument-16
jalv_pid=""
# shellcheck source=../lib/jack_dummy.sh
. "$(dirname "$0")/../lib/jack_dummy.sh"
fail() { echo "FAIL: $*"; exit 1; }
ok() { echo "ok: $*"; }
cleanup() {
  local rc=$?
  local tail_pid
  tail_pid=$(cat "$work/tail.pid" 2>/dev/null || true)
  for p in $jalv_pid $tail_pid $jack_pid; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  stop_jack
  finish_work $rc "lv2 jalv16 e2e"
}
trap cleanup EXIT INT TERM
use_jack_server msd-lv2-jalv16
start_jack 256
export LV2_PATH=$(dirname "$bundle")

state="$work/sixteen"
mkdir -p "$state"
cp "$(dirname "$0")/../cli/data/sixteen.toml" "$state/sixteen.toml"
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
		<https://msdsynth.org/lv2/instrument#scene> <sixteen.toml>
	] .
TTL
: >"$work/cmd"
(echo $BASHPID >"$work/tail.pid"; exec tail -f "$work/cmd") |
  MSD_LV2_STATS=1 jalv -n msd-jalv16 -l "$state" "$uri" >"$work/jalv.log" 2>&1 &
jalv_pid=$!
for _ in $(seq 100); do
  grep -q 'loaded .*sixteen.toml' "$work/jalv.log" && break
  kill -0 "$jalv_pid" 2>/dev/null || fail "jalv exited: $(cat "$work/jalv.log")"
  sleep 0.1
done
grep -q 'loaded .*sixteen.toml' "$work/jalv.log" || fail "jalv -l did not load sixteen.toml: $(cat "$work/jalv.log")"
ports=$(jack_lsp | grep -c '^msd-jalv16:out_[0-9]*$' || true)
[ "$ports" = 16 ] || fail "jalv has $ports ports out_N, not 16: $(jack_lsp | grep msd-jalv16 | tr '\n' ' ')"
ok "jalv opened instrument-16's out_1 ... out_16"
recorded="" hz=""
for k in $(seq 16); do
  recorded="$recorded msd-jalv16:out_$k"
  hz="$hz${hz:+,}$((150 + 100 * k))"  # channel k's oscillator, as sixteen.toml tunes it
done
# shellcheck disable=SC2086
jack_rec -f "$work/rec.wav" -d 2 $recorded >"$work/rec.log" 2>&1 ||
  fail "jack_rec failed: $(tail -3 "$work/rec.log")"
kill -INT "$jalv_pid"
for _ in $(seq 50); do kill -0 "$jalv_pid" 2>/dev/null || break; sleep 0.1; done
wait "$jalv_pid" 2>/dev/null || true
jalv_pid=""
"$check_recording" channels "$work/rec.wav" "$hz" || fail "the 16 ports (above)"
ok "jack_rec: each of instrument-16's 16 ports carries its own channel's oscillator"
