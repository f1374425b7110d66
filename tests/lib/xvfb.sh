# Sourced by the GUI tests: start_xvfb FIRST LAST starts Xvfb on the first free display number
# in FIRST..LAST, exports DISPLAY and sets xvfb_pid, and waits until xdotool can reach it.
# Needs `work` (the test's folder) and `fail`.
start_xvfb() {
  local display="" n
  for n in $(seq "$1" "$2"); do
    if [ ! -e "/tmp/.X$n-lock" ] && [ ! -e "/tmp/.X11-unix/X$n" ]; then display=":$n"; break; fi
  done
  [ -n "$display" ] || fail "no free X display"
  Xvfb "$display" -screen 0 1280x800x24 -nolisten tcp >"$work/xvfb.log" 2>&1 &
  xvfb_pid=$!
  export DISPLAY=$display
  for _ in $(seq 50); do
    xdotool getmouselocation >/dev/null 2>&1 && break
    kill -0 "$xvfb_pid" 2>/dev/null || fail "Xvfb exited: $(tail -3 "$work/xvfb.log")"
    sleep 0.1
  done
}
