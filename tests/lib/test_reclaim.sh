#!/usr/bin/env bash
# tests/lib/jack_dummy.sh's reclaim of JACK's registry of 8 servers: a dead msd-* entry is
# freed, but not one whose name another run has locked (use_jack_server): that name is the
# other run's between two of its servers (e2e_jack_latency's two periods), and a restart
# took it from under it. Fails on 8de1f20, whose reclaim restarted every dead msd-* name.
set -euo pipefail
command -v jackd >/dev/null || { echo "reclaim: jackd not installed (Debian: jackd2)"; exit 1; }
work=$(mktemp -d "${TMPDIR:-/tmp}/msd-reclaim.XXXXXX")
rate=48000
holder=""
fail() { echo "FAIL: $*"; exit 1; }
# shellcheck source=jack_dummy.sh
. "$(dirname "$0")/jack_dummy.sh"
export JACK_NO_AUDIO_RESERVATION=1
uid=$(id -u)
held=msd-reclaim-held-$uid
free=msd-reclaim-free-$uid

# dead_entry NAME: a server killed with SIGKILL, which leaves its entry in the registry.
dead_entry() {
  jackd -n "$1" -d dummy -r "$rate" -p 256 >"$work/$1.log" 2>&1 &
  local pid=$!
  for _ in $(seq 50); do
    JACK_DEFAULT_SERVER=$1 jack_lsp >/dev/null 2>&1 && break
    sleep 0.1
  done
  kill -9 "$pid"
  wait "$pid" 2>/dev/null || true
}
registered() { strings /dev/shm/jack-shm-registry 2>/dev/null | grep -q "^jack-[0-9]*:$1:$"; }

cleanup() {
  [ -n "$holder" ] && kill "$holder" 2>/dev/null || true
  wait 2>/dev/null || true
  JACK_DEFAULT_SERVER=msd-reclaim-caller-$uid reclaim_jack_registry  # frees the held entry too
  rm -rf "$work"
}
trap cleanup EXIT

dead_entry "$held"
dead_entry "$free"
registered "$held" && registered "$free" || fail "a SIGKILLed server left no registry entry"
# Another run, between two of its servers: the lock held by a process that cleanup kills.
(
  exec 7>"${TMPDIR:-/tmp}/$held.lock"
  flock 7
  exec sleep 60
) &
holder=$!
for _ in $(seq 50); do
  flock -n "${TMPDIR:-/tmp}/$held.lock" true || break
  sleep 0.1
done
JACK_DEFAULT_SERVER=msd-reclaim-caller-$uid reclaim_jack_registry
registered "$free" && fail "the dead entry $free is still in the registry"
registered "$held" || fail "the locked name $held was restarted: its entry is gone"
echo "ok: reclaim freed $free and left the locked $held alone"
