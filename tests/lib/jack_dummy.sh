# Sourced by the end-to-end test scripts: a JACK server on the dummy backend (no audio
# hardware; works as root in CI). The caller sets `work` (its scratch folder) and `rate`,
# defines fail(), then calls use_jack_server NAME.
#
# JACK2 keeps at most 8 servers in its registry (/dev/shm/jack-shm-registry) and reclaims the
# entry of a dead server only when a server of the same name starts again. A server that dies
# without unregistering (killed with its clients attached, a test interrupted) therefore holds
# its slot for good if its name is never reused. So each test uses one fixed name, holds a lock
# on it (a second run of the same test waits rather than clashing), and when the registry is
# full reclaims the dead msd-* entries by restarting them briefly.

jack_pid=""

use_jack_server() {  # NAME: a fixed name per test; exports JACK_DEFAULT_SERVER, takes the lock
  export JACK_NO_AUDIO_RESERVATION=1
  export JACK_DEFAULT_SERVER="$1-$(id -u)"
  exec 9>"${TMPDIR:-/tmp}/$JACK_DEFAULT_SERVER.lock"
  flock -w 600 9 || fail "another run holds the JACK server name $JACK_DEFAULT_SERVER"
}

# Restarts each dead msd-* server named in the registry for a moment, which frees its slot;
# a live server refuses the second start, and a name another run has locked is skipped, so
# nothing running is touched.
reclaim_jack_registry() {
  local registry=/dev/shm/jack-shm-registry name pid
  [ -r "$registry" ] || return 0
  for name in $(strings "$registry" | sed -n 's/^jack-[0-9]*:\(msd-[A-Za-z0-9_-]*\):$/\1/p'); do
    [ "$name" = "$JACK_DEFAULT_SERVER" ] && continue
    # A name whose lock another run holds (use_jack_server) is that run's: between two of its
    # servers (e2e_jack_latency's two periods) it looks dead here, and a restart would take
    # the name from under it. Such a name is left alone.
    exec 8>"${TMPDIR:-/tmp}/$name.lock"
    if ! flock -n 8; then
      exec 8>&-
      continue
    fi
    jackd -n "$name" -d dummy -r "$rate" -p 256 >/dev/null 2>&1 &
    pid=$!
    for _ in $(seq 30); do
      JACK_DEFAULT_SERVER=$name jack_lsp >/dev/null 2>&1 && break
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.1
    done
    kill "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
    exec 8>&-
  done
}

start_jack() {  # PERIOD: starts the server and waits until it answers
  local attempt log="$work/jackd-$1.log"
  for attempt in 1 2; do
    jackd -n "$JACK_DEFAULT_SERVER" -d dummy -r "$rate" -p "$1" >"$log" 2>&1 &
    jack_pid=$!
    for _ in $(seq 100); do
      jack_lsp >/dev/null 2>&1 && return 0
      kill -0 "$jack_pid" 2>/dev/null || break
      sleep 0.1
    done
    kill "$jack_pid" 2>/dev/null || true
    wait "$jack_pid" 2>/dev/null || true
    jack_pid=""
    if [ "$attempt" = 1 ] && grep -q 'Too many servers already active' "$log"; then
      reclaim_jack_registry
      continue
    fi
    break
  done
  grep -q 'Too many servers already active' "$log" &&
    fail "JACK's registry of 8 servers is full, and not of dead msd-* servers (/dev/shm/jack-shm-registry)"
  fail "jackd did not start: $(grep -v '^$' "$log" | tail -3 | tr '\n' ' ')"
}

# The end of a test script (after its own processes are stopped): with a failure, the tail of
# each log in `work` and where the folder is; else the folder goes. Exits with RC.
finish_work() {  # RC WHAT
  if [ "$1" -ne 0 ]; then
    echo "--- $2 failed; logs in $work"
    for f in "$work"/*.log; do [ -f "$f" ] && { echo "--- $f"; tail -20 "$f"; }; done
  else
    rm -rf "$work"
  fi
  exit "$1"
}

stop_jack() {
  [ -n "$jack_pid" ] || return 0
  kill "$jack_pid" 2>/dev/null || true
  wait "$jack_pid" 2>/dev/null || true
  jack_pid=""
}
