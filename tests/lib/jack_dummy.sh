# Sourced by the end-to-end test scripts: a JACK server on the dummy backend (no audio
# hardware; works as root in CI). The caller sets JACK_DEFAULT_SERVER (a unique name),
# JACK_NO_AUDIO_RESERVATION=1, `work` (its scratch folder) and `rate`, and defines fail().

jack_pid=""

start_jack() {  # PERIOD: starts the server and waits until it answers
  jackd -n "$JACK_DEFAULT_SERVER" -d dummy -r "$rate" -p "$1" >"$work/jackd-$1.log" 2>&1 &
  jack_pid=$!
  for _ in $(seq 100); do
    jack_lsp >/dev/null 2>&1 && return 0
    kill -0 "$jack_pid" 2>/dev/null || fail "jackd exited: $(tail -3 "$work/jackd-$1.log")"
    sleep 0.1
  done
  fail "jackd did not start"
}

stop_jack() {
  [ -n "$jack_pid" ] || return 0
  kill "$jack_pid" 2>/dev/null || true
  wait "$jack_pid" 2>/dev/null || true
  jack_pid=""
}
