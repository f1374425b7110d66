#!/usr/bin/env bash
# The tick budget live (issue 11, instruments/play/tick_budget.h): `play --audio-api none` of the
# string (data/budget.toml: room for the edits), its terminal fed a tick a sample, then 100
# masses of one name (each affordable), then one msd message linking them all by name (9,900
# links): the model would grow about 50-fold at 48,000 ticks a second, and the edit is refused
# with one line while the session plays on.
# Then an integrator the clock cannot afford at that size is refused too, and a status line
# shows the session still running.
# Usage: run_budget.sh MSDSYNTH SOURCE_DIR
set -euo pipefail
MSDSYNTH=$1
SRC=$2
work=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] || rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; cat "$work/play.log"; exit 1; }
{
  echo "tickrate 48000"
  for i in $(seq 100); do echo "edit mass n mobile 1 $i"; done
  echo "edit link all n n 0.001 0.0001"  # stable (a 100-mass clique), so the budget decides
  echo "integrator rk4 64"
  echo "status"
  sleep 1
  echo "quit"
} | "$MSDSYNTH" play "$SRC/tests/e2e/data/budget.toml" --audio-api none --seconds 20 \
  >/dev/null 2>"$work/play.log" || fail "play exited with $?"
refusals=$(grep -c ': refused$' "$work/play.log" || true)
grep -q '^edit: 10[0-9]* masses + links at 48000 Hz (msd x 1 substep) would take [0-9]* % of the audio thread; at most 50 %: refused$' \
  "$work/play.log" || fail "the 9,900-link edit was not refused"
grep -q '^integrator: rk4 at 48000 Hz x 64 substeps would take' "$work/play.log" ||
  fail "rk4 x 64 was not refused"
[ "$refusals" -eq 2 ] || fail "$refusals refusals, expected 2 (the masses must be taken)"
grep -q '^cpu ' "$work/play.log" || fail "no status line"
echo "OK: refused the edit and the integrator, took the 100 masses"
