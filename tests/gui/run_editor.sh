#!/usr/bin/env bash
# The editor under Xvfb, driven by xdotool (docs/editor.md): `play --new 2 --gui --audio-api
# none --save` builds a 4-mass square by mouse (four clicks on empty space, four drags mass to
# mass), adds a series diagonal (the panel's link kind, then a drag), selects link 0 by a click and raises its K and L0 with the panel's + buttons, adds a
# fifth mass, undoes that one step with the panel's Undo, saves with the panel's Save, and the
# saved script, reloaded by `simulate`, must give the same CSV as `simulate` of the script we
# expect (written here from the clicks). Exit 77 (ctest SKIP_RETURN_CODE) only when Xvfb or
# xdotool is not installed; CI installs them (scripts/setup.sh).
#
# `run_editor.sh 3d`: the same window on `--new 3`: two clicks make masses on the projection's
# plane through the view's centre (yaw 0.6, pitch 0.35: all three axes move), a drag links them,
# and Ctrl-S saves; the saved script must hold them where that plane puts them.
#
# Needs MSDSYNTH (set by ctest).
set -euo pipefail
: "${MSDSYNTH:?}"
dims=2
[ "${1:-}" = 3d ] && dims=3
for tool in Xvfb xdotool; do
  command -v "$tool" >/dev/null || { echo "SKIP: editor test: $tool not installed"; exit 77; }
done
work=$(mktemp -d "${TMPDIR:-/tmp}/msd-editor.XXXXXX")
xvfb_pid="" msd_pid=""
cleanup() {
  local rc=$?
  [ -n "$msd_pid" ] && kill "$msd_pid" 2>/dev/null || true
  [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null || true
  wait 2>/dev/null || true
  if [ $rc -eq 0 ]; then rm -rf "$work"; else echo "kept $work"; fi
}
trap cleanup EXIT INT TERM
fail() { echo "FAIL: $*"; [ -f "$work/msd.log" ] && tail -5 "$work/msd.log"; exit 1; }

. "$(dirname "$0")/../lib/xvfb.sh"
start_xvfb 141 190

layout="$work/layout.txt"
"$MSDSYNTH" play --new "$dims" --gui --audio-api none --midi-in none --quiet --seconds 60 \
  --save "$work/saved.msd" --gui-layout "$layout" ${SHOT:+--screenshot "$SHOT"} \
  </dev/null 2>"$work/msd.log" &
msd_pid=$!
for _ in $(seq 100); do
  grep -q '^widget save' "$layout" 2>/dev/null && break
  kill -0 "$msd_pid" 2>/dev/null || fail "msdsynth exited: $(cat "$work/msd.log")"
  sleep 0.1
done
grep -q '^widget save' "$layout" 2>/dev/null || fail "the window did not show the editor"
win=$(xdotool search --sync --name '^msdsynth$' | head -1)
[ -n "$win" ] || fail "no msdsynth window"

# Pixels of a model point, from the layout's view line (the points under pixels 0,0 and 100,100).
pixel() {
  awk -v x="$1" -v y="$2" '$1 == "view" {
    printf "%d %d\n", (x - $2) / ($4 - $2) * 100 + 0.5, (y - $3) / ($5 - $3) * 100 + 0.5 }' "$layout"
}
widget() { awk -v n="$1" '$1 == "widget" && $2 == n { printf "%d %d\n", $3, $4 }' "$layout"; }
mass_at() { awk -v id="$1" '$1 == "mass" && $2 == id { printf "%d %d\n", $3, $4 }' "$layout"; }
masses() { grep -c '^mass ' "$layout" || true; }
links() { awk '$1 == "links" { print $2 }' "$layout"; }
# One xdotool process per gesture (each spawn is slow on a loaded machine).
click() { xdotool mousemove --window "$win" "$1" "$2" sleep 0.05 click 1 sleep 0.08; }
drag() {  # from pixel $1 $2 to $3 $4 in five moves
  local moves=() i
  for i in 1 2 3 4 5; do
    moves+=(mousemove --window "$win" $(($1 + ($3 - $1) * i / 5)) $(($2 + ($4 - $2) * i / 5)) sleep 0.03)
  done
  xdotool mousemove --window "$win" "$1" "$2" sleep 0.05 mousedown 1 "${moves[@]}" sleep 0.05 \
    mouseup 1 sleep 0.08
}
wait_layout() {  # until the layout (rewritten ten times a second) satisfies "$@", run anew each try
  # (give counts as `eval 'test "$(masses)" = N'`: an argument expanded once would never change)
  for _ in $(seq 200); do "$@" && return 0; sleep 0.05; done
  return 1
}

if [ "$dims" = 3 ]; then
  # The centre of the plot is the view's centre, the model's origin; 115 px right of it is
  # about 0.5 along the screen's x, which yaw turns into model x and z (snapped to 0.05).
  cx=340 cy=310  # the plot is the 680 x 620 px left of the 1000 x 620 window
  click "$cx" "$cy"
  click $((cx + 115)) "$cy"
  wait_layout eval 'test "$(masses)" = 2' || fail "2 masses wanted, the layout has $(masses)"
  read -r ax ay < <(mass_at 0)
  read -r bx by < <(mass_at 1)
  drag "$ax" "$ay" "$bx" "$by"
  wait_layout eval 'test "$(links)" = 1' || fail "no link"
  xdotool key --window "$win" ctrl+s
  for _ in $(seq 40); do [ -s "$work/saved.msd" ] && break; sleep 0.05; done
  [ -s "$work/saved.msd" ] || fail "Ctrl-S wrote nothing"
  kill "$msd_pid"
  wait "$msd_pid" 2>/dev/null || true
  msd_pid=""
  cat "$work/saved.msd"
  grep -qx 'dims 3' "$work/saved.msd" || fail "not a 3-D script"
  grep -qx 'mass mass mobile 1 0 0 0' "$work/saved.msd" || fail "mass 0 is not at the origin"
  # Mass 1 on the plane through the origin whose screen x is (cos yaw, 0, sin yaw): x and z
  # both off zero, y zero (pitch tilts the plane's other axis only).
  awk '$1 == "mass" { n++; if (n == 2) { ok = ($5 > 0.2 && $6 == 0 && $7 > 0.1) } }
       END { exit !ok }' "$work/saved.msd" || fail "mass 1 is not on the projection's plane"
  grep -q '^link link 0 1 0.01 0.001' "$work/saved.msd" || fail "no link 0-1"
  "$MSDSYNTH" simulate "$work/saved.msd" --ticks 10 -o "$work/saved.csv"
  echo "ok: editor end-to-end (3-D)"
  exit 0
fi

# Four masses on the corners of a 0.5 square (the editor snaps to 0.05).
xs=(0 0.5 0.5 0) ys=(0 0 0.5 0.5)
for i in 0 1 2 3; do
  read -r px py < <(pixel "${xs[$i]}" "${ys[$i]}")
  click "$px" "$py"
done
wait_layout eval 'test "$(masses)" = 4' || fail "4 masses wanted, the layout has $(masses)"
# Four links by drags: 0-1, 1-2, 2-3, 3-0.
for pair in "0 1" "1 2" "2 3" "3 0"; do
  read -r a b <<<"$pair"
  read -r ax ay < <(mass_at "$a")
  read -r bx by < <(mass_at "$b")
  drag "$ax" "$ay" "$bx" "$by"
done
wait_layout eval 'test "$(links)" = 4' || fail "4 links wanted, the layout has $(links)"
# A diagonal of another kind: the panel's link kind, series (a spring and a damper in series),
# chosen in its list, then a drag 0-2.
read -r cx cy < <(widget kind)
for _ in 1 2 3; do  # the list's items say where they are once it has opened
  click "$cx" "$cy"
  wait_layout grep -q '^widget kind.series' "$layout" && break
done
read -r ix iy < <(widget kind.series)
[ -n "${ix:-}" ] || fail "the link kind list did not open"
click "$ix" "$iy"
read -r ax ay < <(mass_at 0)
read -r bx by < <(mass_at 2)
drag "$ax" "$ay" "$bx" "$by"
wait_layout eval 'test "$(links)" = 5' || fail "5 links wanted, the layout has $(links)"
# Select link 0 by a click on its middle; the K and L0 fields appear.
read -r ax ay < <(mass_at 0)
read -r bx by < <(mass_at 1)
click $(((ax + bx) / 2)) $(((ay + by) / 2))
wait_layout grep -q '^widget K.plus' "$layout" || fail "no K field: link 0 not selected"
read -r kx ky < <(widget K.plus)
for _ in 1 2 3 4 5; do click "$kx" "$ky"; done  # K: 0.01 + 5 steps of 0.01
read -r lx ly < <(widget L0.plus)
for _ in 1 2 3; do click "$lx" "$ly"; done      # L0: 0.5 + 3 steps of 0.01
# A fifth mass, then undo it: one step.
read -r px py < <(pixel 1 1)
click "$px" "$py"
wait_layout eval 'test "$(masses)" = 5' || fail "the fifth mass did not appear"
read -r ux uy < <(widget undo)
click "$ux" "$uy"
wait_layout eval 'test "$(masses)" = 4' || fail "undo did not take the fifth mass away"
read -r sx sy < <(widget save)
click "$sx" "$sy"
for _ in $(seq 40); do [ -s "$work/saved.msd" ] && break; sleep 0.05; done
[ -s "$work/saved.msd" ] || fail "Save wrote nothing"
kill "$msd_pid"
wait "$msd_pid" 2>/dev/null || true
msd_pid=""
grep -q "^msdsynth: gui: saved .*(4 masses, 5 links)" "$work/msd.log" || fail "no save logged"
# The live model ran every edit's messages: 4 masses, 5 links with their setL, 5 setK, 3 setL,
# the fifth mass and its undo (deleteMass).
grep "msd messages applied" "$work/msd.log"
grep -q "msd messages applied 24, skipped 0 (target gone), refused 0" "$work/msd.log" ||
  fail "the live model did not run the 24 edits' messages"
cat "$work/saved.msd"
grep -q '^sLink link 0 2 0.01 0.001 ' "$work/saved.msd" || fail "the diagonal is not a series link"

# The script the clicks should have made: ImGui's + adds the step each click, as awk does.
awk 'BEGIN {
  k = 0.01; for (i = 0; i < 5; ++i) k += 0.01
  l = 0.5; for (i = 0; i < 3; ++i) l += 0.01
  print "dims 2"
  print "mass mass mobile 1 0 0"
  print "mass mass mobile 1 0.5 0"
  print "mass mass mobile 1 0.5 0.5"
  print "mass mass mobile 1 0 0.5"
  printf "link link 0 1 %.17g 0.001\n", k
  print "link link 1 2 0.01 0.001"
  print "link link 2 3 0.01 0.001"
  print "link link 3 0 0.01 0.001"
  print "sLink link 0 2 0.01 0.001"
  printf "setL 0 %.17g\n", l
}' >"$work/expected.msd"
"$MSDSYNTH" simulate "$work/saved.msd" --ticks 400 -o "$work/saved.csv"
"$MSDSYNTH" simulate "$work/expected.msd" --ticks 400 -o "$work/expected.csv"
cmp -s "$work/saved.csv" "$work/expected.csv" ||
  fail "simulate of the saved script differs from the expected one: $(diff "$work/saved.csv" "$work/expected.csv" | head -4)"
# The model moves (L0 was raised): the comparison is of a motion, not of masses at rest.
[ "$(sort -u <(cut -d, -f2- "$work/saved.csv" | tail -n +2) | wc -l)" -gt 10 ] ||
  fail "the saved model does not move"
echo "ok: editor end-to-end"
