#!/usr/bin/env bash
# End-to-end test of `msdsynth play additive --gui` under Xvfb on a JACK dummy server: a mass
# is dragged and thrown with xdotool; the recording must show that mass's partials rising after
# the drag, and the window's screenshots must show the masses, at the reference layout first
# and moved at the end. Fails (never skips) when Xvfb, xdotool, jackd or GUI support is
# missing: CI installs them (scripts/setup.sh). MSD_GOLDEN=1 rewrites the reference screenshot.
#
# Needs MSDSYNTH and CHECK_GUI (set by ctest).
set -euo pipefail
: "${MSDSYNTH:?}" "${CHECK_GUI:?}"
here=$(cd "$(dirname "$0")" && pwd)
for tool in Xvfb xdotool jackd jack_lsp; do
  command -v "$tool" >/dev/null || { echo "FAIL: gui test: $tool not installed (scripts/setup.sh)"; exit 1; }
done

work=$(mktemp -d "${TMPDIR:-/tmp}/msd-gui.XXXXXX")
export MSD_PRESETS="$here/../../presets"
xvfb_pid="" msd_pid=""
rate=48000
# shellcheck source=../lib/jack_dummy.sh
. "$here/../lib/jack_dummy.sh"
reference="$here/reference/additive-start.png"
drag_mass=3          # feeds partials 14 and 15 (1650, 1760 Hz), silent until the drag
band_lo=1600 band_hi=1800
plot_width=680       # the window is 1000 px wide, the panel 320

cleanup() {
  local rc=$?
  [ -n "$msd_pid" ] && kill "$msd_pid" 2>/dev/null || true
  [ -n "$jack_pid" ] && kill "$jack_pid" 2>/dev/null || true
  [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null || true
  wait 2>/dev/null || true
  finish_work $rc "gui test (screenshots too)"
}
trap cleanup EXIT INT TERM
fail() { echo "FAIL: $*"; exit 1; }
use_jack_server msd-gui

# A free display number.
. "$here/../lib/xvfb.sh"
start_xvfb 90 140

start_jack 256

"$MSDSYNTH" play additive --gui --audio-api jack --midi-in none --buffer 256 --quiet \
  --record "$work/out.wav" --seconds 7 --screenshot "$work/end.png" \
  --screenshot-start "$work/start.png" --gui-layout "$work/layout.txt" \
  </dev/null 2>"$work/msd.log" &
msd_pid=$!
for _ in $(seq 150); do
  [ -s "$work/layout.txt" ] && break
  kill -0 "$msd_pid" 2>/dev/null || fail "msdsynth exited: $(cat "$work/msd.log")"
  sleep 0.1
done
[ -s "$work/layout.txt" ] || fail "the window did not show the model"
win=$(xdotool search --sync --name '^msdsynth$' | head -1)
[ -n "$win" ] || fail "no msdsynth window"
# The layout first appears 0.5 s after the model does; the demo throws mass 25 at 1 s, and
# mass 3 stays at rest until we drag it at about 3 s.
sleep 2
xdotool windowfocus --sync "$win" 2>/dev/null || true
# Where the mass is now (the view recentres on the drifting chain; the layout follows it). On a
# loaded machine the layout can be a frame or two stale and the press miss the mass: then the
# window logs no grab, and the drag is tried again from a fresh layout (at most three times).
for attempt in 1 2 3; do
  read -r mx my < <(awk -v id="$drag_mass" '$1 == "mass" && $2 == id { print int($3), int($4) }' "$work/layout.txt")
  [ -n "${mx:-}" ] || fail "mass $drag_mass not in the layout"
  xdotool mousemove --window "$win" "$mx" "$my"
  sleep 0.2
  xdotool mousedown 1
  for i in $(seq 1 12); do
    xdotool mousemove --window "$win" $((mx + 6 * i)) $((my - 8 * i))
    sleep 0.02
  done
  xdotool mouseup 1
  sleep 0.2
  grep -q '^msdsynth: gui: grab mass' "$work/msd.log" && break
  echo "attempt $attempt: no grab logged yet"
done
wait "$msd_pid" || fail "msdsynth failed: $(tail -5 "$work/msd.log")"
msd_pid=""
cat "$work/msd.log"

grab=$(sed -n 's/^msdsynth: gui: grab mass \([0-9]*\) at \([0-9.]*\) s$/\1 \2/p' "$work/msd.log" | head -1)
[ -n "$grab" ] || fail "the window logged no grab"
read -r grabbed t_grab <<<"$grab"
[ "$grabbed" = "$drag_mass" ] || fail "grabbed mass $grabbed, expected $drag_mass"
grep -q "^msdsynth: gui: throw mass $drag_mass" "$work/msd.log" || fail "no throw logged"
xruns=$(sed -n 's/.*xruns \([0-9]*\),.*/\1/p' "$work/msd.log" | tail -1)
echo "xruns with the GUI open: ${xruns:-?}"
fps=$(sed -n 's/^msdsynth: play: gui: .* \([0-9.]*\) fps.*/\1/p' "$work/msd.log")
awk -v f="${fps:-0}" 'BEGIN { exit !(f >= 45) }' || fail "display rate ${fps:-?} fps, wanted about 60"

"$CHECK_GUI" rise "$work/out.wav" "$band_lo" "$band_hi" "$t_grab"
if [ "${MSD_GOLDEN:-0}" = 1 ]; then
  mkdir -p "$(dirname "$reference")"
  cp "$work/start.png" "$reference"
  echo "wrote $reference"
fi
"$CHECK_GUI" screens "$work/start.png" "$work/end.png" "$reference" "$plot_width"
echo "ok: gui end-to-end"
