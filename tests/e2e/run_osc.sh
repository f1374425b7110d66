#!/usr/bin/env bash
# OSC against real clients (liblo-tools): `play --audio-api none --osc-in`, driven by oscsend
# and read back with oscdump. Checks: /msd/get is one bundle (tick first, one message a mass);
# forceX + bang moves mass 0 on an external clock; msd's get forms, massesPosL, reset (msd's
# clear) and restore answer with msd's outlet names; malformed input is answered on /msd/error
# and counted; the stream sends one bundle every K ticks with none lost; [[osc]] entries of a
# scene choose what it sends.
# Usage: run_osc.sh MSDSYNTH
set -euo pipefail
MSDSYNTH=$1
for t in oscsend oscdump; do
  command -v $t >/dev/null || { echo "SKIP: $t not installed (liblo-tools)"; exit 77; }
done
work=$(mktemp -d)
pids=()
trap 'for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; [ -n "${KEEP:-}" ] || rm -rf "$work"' EXIT
in=$((20000 + RANDOM % 20000)); out=$((in + 1))
fail() { echo "FAIL: $*"; exit 1; }

# 1. external clock: get, push, bang x5, get, malformed.
oscdump -L $out >"$work/dump1.txt" 2>/dev/null & pids+=($!)
"$MSDSYNTH" play additive --audio-api none --tick external --osc-in $in \
  --osc-out 127.0.0.1:$out --quiet --seconds 2.5 2>"$work/play1.log" & pids+=($!)
play=$!
# Once the session runs (its first line), so that the get below comes before the bangs.
for _ in $(seq 100); do grep -q ' on none, ' "$work/play1.log" && break; sleep 0.05; done
sleep 0.2
oscsend localhost $in /msd/get s massesPos
sleep 0.1
oscsend localhost $in /msd/forceX ff 0 2.0   # Pd's ,ff: the id as a whole-number float
for _ in 1 2 3 4 5; do oscsend localhost $in /msd/bang; done
sleep 0.1
oscsend localhost $in /msd/get s massesPos
# A bundle's time tag is its block's sample: two queries in one block (5.3 ms) share it and
# oscdump cannot tell their bundles apart, so the next one waits for another block.
sleep 0.05
q() { oscsend localhost $in "$@"; sleep 0.05; }   # one query a block: one bundle each
q /msd/get sff massesPos 3 5      # msd's elements: masses 3 and 5 (a range 3..5 before issue 26)
q /msd/get ss massesSpeedsL m     # the old by-name form, still read: answered massesSpeedsId
q /msd/get s massesPosMean
q /msd/massesPosL                 # msd's flat list
q /msd/get s linksLengths         # answered with msd's spelling, as linksLenghts is
q /msd/get s linksLenghts
q /msd/get si linksPos 0          # link 0's two masses' positions: linksPosNo 0 x1 y1 x2 y2
oscsend localhost $in /no/such
oscsend localhost $in /msd/forceX ff 2.5 1
oscsend localhost $in /msd/setK sf nosuchname 0.3
q /msd/reset                      # msd's clear: no mass is left to answer
q /msd/get s massesPos
q /msd/restore                    # back to the state at load (reset's meaning before issue 26)
q /msd/get s massesPos
wait $play || fail "play exited with $?"
sleep 0.2
kill "${pids[0]}" 2>/dev/null || true
d="$work/dump1.txt"
masses=$(grep -c '/msd/massesPos ' "$d" || true)
ticks=$(grep '/msd/tick' "$d" | awk '{print $NF}' | tr '\n' ' ')
[ "$ticks" = "0 5 5 5 5 5 5 5 5 5 5 " ] || fail "expected ticks '0' and ten '5', got '$ticks'"
first=$(grep -m1 '/msd/massesPos iff 0 ' "$d" | awk '{print $5}')
second=$(grep '/msd/massesPos iff 0 ' "$d" | sed -n 2p | awk '{print $5}')
[ -n "$first" ] && [ "$first" != "$second" ] || fail "mass 0 did not move ($first -> $second)"
# One bundle: every message of a query shares the bundle's time tag (three full queries).
[ "$(grep '/msd/massesPos iff' "$d" | awk '{print $1}' | sort -u | wc -l)" = 3 ] ||
  fail "a query's answers were not one bundle each"
errors=$(grep -c '/msd/error' "$d" || true)
[ "$errors" = 3 ] || fail "expected 3 /msd/error answers, got $errors"
# Bundle B's lines (B counts /msd/tick lines from 1).
bundle() { awk -v want="$1" '/\/msd\/tick/ {b++; next} b==want' "$d"; }
range=$(bundle 3 | awk '/\/msd\/massesPosNo iff/ {print $4}' | tr '\n' ' ')
[ "$range" = "3 5 " ] || fail "get massesPos 3 5 answered massesPosNo '$range', not '3 5 '"
named=$(bundle 4 | grep -c '/msd/massesSpeedsId sff "m" ' || true)
[ "$named" = 30 ] || fail "get massesSpeedsL m gave $named massesSpeedsId answers, not 30"
# massesPosMean against the mean of bundle 2's 30 positions (the same tick), to 1e-5.
bundle 2 | awk '/\/msd\/massesPos iff/ {x += $5; y += $6; n++} END {printf "%.6f %.6f\n", x/n, y/n}' \
  >"$work/mean.want"
bundle 5 | awk '/\/msd\/massesPosMean ff/ {printf "%.6f %.6f\n", $4, $5}' >"$work/mean.got"
paste "$work/mean.want" "$work/mean.got" | awk 'NF == 4 && ($1-$3)^2 + ($2-$4)^2 < 1e-10 {ok=1}
  END {exit !ok}' || fail "massesPosMean $(cat "$work/mean.got") is not the mean $(cat "$work/mean.want")"
# massesPosL: one message, bundle 2's positions in creation order, as oscdump prints them.
want=$(bundle 2 | awk '/\/msd\/massesPos iff/ {printf "%s %s ", $5, $6}')
got=$(bundle 6 | awk '/\/msd\/massesPosL f/ {for (i = 4; i <= NF; i++) printf "%s ", $i; n++}
  END {if (n != 1) print "(" n " messages)"}')
[ -n "$want" ] && [ "$got" = "$want" ] || fail "massesPosL '$got' is not the positions '$want'"
l7=$(bundle 7 | grep -c '/msd/linksLenghts if ' || true)
l8=$(bundle 8 | grep -c '/msd/linksLenghts if ' || true)
[ "$l7" -gt 0 ] && [ "$l7" = "$l8" ] || fail "linksLengths gave $l7 linksLenghts answers, linksLenghts $l8"
[ "$(bundle 9 | awk '/\/msd\/linksPosNo iffff 0 / {n++} END {print n + 0}')" = 1 ] ||
  fail "get linksPos 0 did not answer one linksPosNo of four values"
[ "$(bundle 10 | grep -c '/msd/massesPos ' || true)" = 0 ] || fail "masses left after /msd/reset"
[ "$(bundle 11 | grep -c '/msd/massesPos iff' || true)" = 30 ] || fail "/msd/restore did not bring 30 masses back"
grep -q 'osc in 19 accepted 3 refused (22 datagrams)' "$work/play1.log" || { cat "$work/play1.log"; fail "counts"; }
echo "ok: get (all, massesPosNo 3 5, massesSpeedsId m, massesPosMean, linksLengths as" \
  "linksLenghts, linksPosNo 0), massesPosL, reset cleared, restore; forceX+bang moved mass 0 ($first -> $second)," \
  "$masses answers, 3 errors"

# 2. the stream: every 10 ticks, nothing lost.
oscdump -L $out >"$work/dump2.txt" 2>/dev/null & pids+=($!)
dump=$!
"$MSDSYNTH" play additive --audio-api none --osc-in $in --osc-out 127.0.0.1:$out \
  --osc-every 10 --quiet --seconds 2 2>"$work/play2.log" || fail "play exited with $?"
sleep 0.2
kill $dump 2>/dev/null || true
grep '/msd/tick' "$work/dump2.txt" | awk '{print $NF}' >"$work/ticks.txt"
n=$(wc -l <"$work/ticks.txt")
[ "$n" -ge 10 ] || fail "only $n stream bundles"
awk 'NR>1 && $1-prev!=10 {bad=1} {prev=$1} END {exit bad}' "$work/ticks.txt" ||
  fail "stream ticks not every 10: $(head -c 200 "$work/ticks.txt" | tr '\n' ' ')"
echo "ok: stream $n bundles, one every 10 ticks, none lost"

# 3. the stream from the scene: [[osc]] entries (every from the scene, a descriptor with its
# own address, a selection by creation number in the L form: answered massesPosId, as msd
# answers `get massesPos NAME`), then the flag winning.
sed '/^\[\[gesture\]\]/,$d' "$(dirname "$0")/../../presets/additive/additive.toml" >"$work/s.toml"
cat >>"$work/s.toml" <<'TOML'
[[osc]]
every = 5
what = "mean_position"
address = "/chain/centre"

[[osc]]
what = "massesPosL"
mass = [3, 4]
TOML
oscdump -L $out >"$work/dump3.txt" 2>/dev/null & pids+=($!)
dump=$!
"$MSDSYNTH" play "$work/s.toml" --audio-api none --osc-in $in --osc-out 127.0.0.1:$out \
  --quiet --seconds 1 2>"$work/play3.log" || { cat "$work/play3.log"; fail "play exited with $?"; }
sleep 0.2
kill $dump 2>/dev/null || true
grep '/msd/tick' "$work/dump3.txt" | awk '{print $NF}' >"$work/ticks3.txt"
n=$(wc -l <"$work/ticks3.txt")
[ "$n" -ge 10 ] || fail "only $n stream bundles from [[osc]] every = 5"
awk 'NR>1 && $1-prev!=5 {bad=1} {prev=$1} END {exit bad}' "$work/ticks3.txt" ||
  fail "[[osc]] every = 5: ticks $(head -c 200 "$work/ticks3.txt" | tr '\n' ' ')"
[ "$(grep -c '/chain/centre ff ' "$work/dump3.txt")" = "$n" ] || fail "no /chain/centre ff in each bundle"
[ "$(grep -c '/msd/massesPosId sff "m" ' "$work/dump3.txt")" = $((2 * n)) ] ||
  fail "massesPosL of masses 3 and 4 (massesPosId) not in each bundle"
[ "$(grep -c '/msd/massesPos ' "$work/dump3.txt" || true)" = 0 ] || fail "the default entry was sent too"
oscdump -L $out >"$work/dump4.txt" 2>/dev/null & pids+=($!)
dump=$!
"$MSDSYNTH" play "$work/s.toml" --audio-api none --osc-in $in --osc-out 127.0.0.1:$out \
  --osc-every 20 --quiet --seconds 1 2>"$work/play4.log" || fail "play exited with $?"
sleep 0.2
kill $dump 2>/dev/null || true
awk '/\/msd\/tick/ {print $NF}' "$work/dump4.txt" |
  awk 'NR>1 && $1-prev!=20 {bad=1} {prev=$1; n++} END {exit bad || n < 3}' ||
  fail "--osc-every 20 did not win over the scene's every = 5"
echo "ok: [[osc]] stream: $n bundles every 5 ticks, /chain/centre (mean_position) and" \
  "massesPosId of masses 3, 4 in each; --osc-every 20 wins"
