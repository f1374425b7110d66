#!/usr/bin/env bash
# The bundle as outside tools see it: lv2_validate finds no errors in its TTL, lv2ls lists
# its two plugins (instrument, and instrument-16 with 16 audio outputs), and lv2info shows
# the contract's ports of each (symbol, direction and type).
# Usage: check_bundle.sh BUNDLE_DIR (build/lv2/msdsynth.lv2)
set -euo pipefail
bundle=${1:?usage: check_bundle.sh BUNDLE_DIR}
uri=https://msdsynth.org/lv2/instrument
fail() { echo "FAIL: $*"; exit 1; }
for tool in lv2_validate lv2ls lv2info sordi; do
  command -v $tool >/dev/null || fail "$tool not installed (Debian: lv2-dev, lilv-utils, sordi)"
done
presets="additive bell delaunay flock granular keys membrane scale13 sine string"
files="manifest.ttl msdsynth.ttl msdsynth-16.ttl presets.ttl msdsynth.so scenes/granular/source.wav scenes/scale13/scale13-demo.mid"
for p in $presets; do files="$files scenes/$p/$p.toml"; done
for f in $files; do
  [ -f "$bundle/$f" ] || fail "the bundle has no $f"
done
out=$(lv2_validate "$bundle"/*.ttl 2>&1) || fail "lv2_validate: $out"
echo "$out" | grep -q "Found 0 errors" || fail "lv2_validate: $(echo "$out" | tail -5)"
echo "ok: lv2_validate: $(echo "$out" | grep 'Found')"
export LV2_PATH=$(dirname "$bundle")
plugins=$(lv2ls)
[ "$plugins" = "$uri"$'\n'"$uri-16" ] || fail "lv2ls lists '$plugins', not $uri and $uri-16"
info=$(lv2info "$uri")
# port SYMBOL TYPE-SUFFIX DIRECTION: the lv2info block of the port with that symbol.
port() {
  local block
  block=$(echo "$info" | awk -v s="$1" '/^\tPort [0-9]+:/{b=""} {b=b"\n"$0} /Symbol:/{if ($2==s) found=b} END{print found}')
  [ -n "$block" ] || fail "lv2info: no port $1"
  echo "$block" | grep -q "$2" || fail "lv2info: port $1 is not $2"
  echo "$block" | grep -q "$3" || fail "lv2info: port $1 is not $3"
}
port midi_in 'atom#AtomPort' 'lv2core#InputPort'
port notify 'atom#AtomPort' 'lv2core#OutputPort'
port out_l 'lv2core#AudioPort' 'lv2core#OutputPort'
port out_r 'lv2core#AudioPort' 'lv2core#OutputPort'
port gain 'lv2core#ControlPort' 'lv2core#InputPort'
port tick_scale 'lv2core#ControlPort' 'lv2core#InputPort'
for k in 1 2 3 4 5 6 7 8; do port macro$k 'lv2core#ControlPort' 'lv2core#InputPort'; done
# Ranges as the contract gives them (lv2info prints Minimum/Maximum/Default after the symbol).
range() {
  echo "$info" | awk -v s="$1" '/Symbol:/{on=($2==s)} on && /Minimum:|Maximum:|Default:/{printf "%s %s ", $1, $2}' 
}
[ "$(range gain)" = "Minimum: -60.000000 Maximum: 12.000000 Default: 0.000000 " ] || fail "gain range: $(range gain)"
[ "$(range tick_scale)" = "Minimum: 0.250000 Maximum: 4.000000 Default: 1.000000 " ] || fail "tick_scale range: $(range tick_scale)"
[ "$(range macro8)" = "Minimum: 0.000000 Maximum: 1.000000 Default: 0.000000 " ] || fail "macro8 range: $(range macro8)"
# The properties, the state and the presets, straight from the TTL (sordi reads it).
ttl=$(sordi "$bundle/msdsynth.ttl" 2>/dev/null)
for want in "<http://lv2plug.in/ns/ext/patch#writable> <$uri#scene>" \
  "<http://lv2plug.in/ns/ext/patch#writable> <$uri#edit>" \
  "<$uri#scene> <http://www.w3.org/2000/01/rdf-schema#range> <http://lv2plug.in/ns/ext/atom#Path>" \
  "<$uri#edit> <http://www.w3.org/2000/01/rdf-schema#range> <http://lv2plug.in/ns/ext/atom#String>" \
  "<http://lv2plug.in/ns/lv2core#optionalFeature> <http://lv2plug.in/ns/ext/state#threadSafeRestore>" \
  "<http://lv2plug.in/ns/ext/atom#supports> <http://lv2plug.in/ns/ext/midi#MidiEvent>" \
  "<http://lv2plug.in/ns/ext/atom#supports> <http://lv2plug.in/ns/ext/patch#Message>"; do
  echo "$ttl" | grep -qF "$want" || fail "msdsynth.ttl lacks: $want"
done
for p in $presets; do
  echo "$info" | grep -qx "[[:space:]]*$p" || fail "lv2info lists no preset $p"
done
echo "ok: lv2ls lists $uri; lv2info shows the 14 ports, their ranges and the $(echo $presets | wc -w) presets"
# instrument-16: the same ports with out_1 .. out_16 for out_l and out_r, 28 in all.
info=$(lv2info "$uri-16")
for k in $(seq 16); do port out_$k 'lv2core#AudioPort' 'lv2core#OutputPort'; done
port midi_in 'atom#AtomPort' 'lv2core#InputPort'
port notify 'atom#AtomPort' 'lv2core#OutputPort'
port gain 'lv2core#ControlPort' 'lv2core#InputPort'
port tick_scale 'lv2core#ControlPort' 'lv2core#InputPort'
for k in 1 2 3 4 5 6 7 8; do port macro$k 'lv2core#ControlPort' 'lv2core#InputPort'; done
ports=$(echo "$info" | grep -c $'^\tPort [0-9]*:')
[ "$ports" = 28 ] || fail "lv2info $uri-16: $ports ports, not 28"
echo "$info" | grep -q 'Symbol:[[:space:]]*out_l$' && fail "lv2info $uri-16: it has out_l"
[ "$(range gain)" = "Minimum: -60.000000 Maximum: 12.000000 Default: 0.000000 " ] || fail "$uri-16 gain range: $(range gain)"
ttl=$(sordi "$bundle/msdsynth-16.ttl" 2>/dev/null)
for want in "<$uri-16> <http://lv2plug.in/ns/ext/patch#writable> <$uri#scene>" \
  "<$uri-16> <http://lv2plug.in/ns/ext/patch#writable> <$uri#edit>" \
  "<$uri-16> <http://www.w3.org/1999/02/22-rdf-syntax-ns#type> <http://lv2plug.in/ns/lv2core#InstrumentPlugin>"; do
  echo "$ttl" | grep -qF "$want" || fail "msdsynth-16.ttl lacks: $want"
done
echo "ok: lv2info shows $uri-16's 28 ports: out_1 .. out_16 and the instrument's others"
