#!/usr/bin/python3
"""The edit soak (issue 25 finding 4, issue 28 H08): SECONDS (3,600 by default) of RATE Hz OSC
edits (/msd/setK ,sf and /msd/forceX ,if, alternating) on loopback into
`play BIG --audio-api none --osc-in`, BIG a generated chain of 20,000 masses at 1 kHz. Every
WINDOW seconds it samples play's resident memory (/proc/PID/status VmRSS), the round trip
of a /msd/get (answered to the sender: the control thread syncs its edit copy first, as an
edit's preparation does) and the round trip of a resync: a creation, which the scene has no
room for (reserve_masses = 0), so that the copy is rebuilt from its base and the log since
(EditMailbox::Resync, the cost issue 28's H08 saw grow to 0.237 s) before /msd/error answers.
Fails when the last window's RSS is more than 10 % + 8 MB over the first's, or the median
round trip of the last five windows is more than 3 times that of the first five + 5 ms (on a
shared, loaded machine one window's median varies 2-4 times; before the log was bounded the
resync grew to 237 ms): with the edit log kept bounded (instruments/play/edit_mailbox.h,
kRebaseAfter) none grows with time.
RATE is 100 by default (issue 25's soak); issue 28's is 1,000.
Usage: edit_soak.py MSDSYNTH [SECONDS] [WINDOW] [RATE]"""
import os
import random
import re
import select
import socket
import statistics
import struct
import subprocess
import sys
import tempfile
import time

msdsynth = sys.argv[1]
seconds = float(sys.argv[2]) if len(sys.argv) > 2 else 3600.0
window = float(sys.argv[3]) if len(sys.argv) > 3 else 60.0
rate = int(sys.argv[4]) if len(sys.argv) > 4 else 100
port = 20000 + random.randrange(20000)


def s(text):
    b = text.encode() + b"\0"
    return b + b"\0" * (-len(b) % 4)


def rss_kb(pid):
    with open("/proc/%d/status" % pid) as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    return 0


scene = tempfile.NamedTemporaryFile("w", suffix=".toml", delete=False)
scene.write('[scene]\nname = "soak"\n[model]\ndims = 1\ntick_rate = 1000\nreserve_masses = 0\n'
            '[[generate]]\ntype = "chain"\nname = "chain"\ncount = 20000\nstart = [0]\n'
            'step = [1]\nfixed_ends = true\nlink = { name = "spring", stiffness = 0.1, damping = 0.01 }\n'
            '[[listen]]\nmass = 100\naxis = "x"\nwhat = "position"\n')
scene.close()
play = subprocess.Popen([msdsynth, "play", scene.name, "--audio-api", "none", "--osc-in",
                         str(port), "--quiet", "--seconds", str(seconds + 5)],
                        stderr=subprocess.PIPE, text=True)
time.sleep(3.0)
tx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)  # the edits (errors come back here)
tx.bind(("127.0.0.1", 0))
tx.setblocking(False)
# Room for a stall's worth of refusals (the kernel caps it at net.core.rmem_max).
tx.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 8 << 20)
edit_errors = {}  # the edits' refusals, by their text up to the first digit


def count_error(datagram, prefix=""):
    text = datagram.split(b"\0")[4:5] or [b"?"]  # /msd/error ,s TEXT
    key = prefix + re.split(rb"[0-9]", text[0], maxsplit=1)[0].decode(errors="replace")
    edit_errors[key] = edit_errors.get(key, 0) + 1


def drain_edit_errors():
    try:
        while True:
            count_error(tx.recv(65536))
    except BlockingIOError:
        pass
rx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)  # the gets and their answers only
rx.bind(("127.0.0.1", 0))
get = s("/msd/get") + s(",sii") + s("massesPos") + struct.pack(">ii", 0, 4)


create = s("/msd/mass") + s(",ssff") + s("probe") + s("mobile") + struct.pack(">ff", 1, 0)


def round_trip(message=get, answer=b"/msd/massesPos"):
    """The time to `answer`, up to 2 s. The edits' socket is drained meanwhile, so that no
    refusal of an edit is lost from its receive buffer while a probe waits."""
    rx.setblocking(False)
    try:
        while True:
            rx.recv(65536)  # a late answer of an earlier probe
    except BlockingIOError:
        pass
    t = time.monotonic()
    rx.sendto(message, ("127.0.0.1", port))
    while True:
        left = t + 2.0 - time.monotonic()
        if left <= 0:
            return 2.0
        ready, _, _ = select.select([rx, tx], [], [], left)
        if tx in ready:
            drain_edit_errors()
        if rx in ready:
            try:
                reply = rx.recv(65536)
            except BlockingIOError:
                continue
            if answer in reply:
                return time.monotonic() - t
            if b"/msd/error" in reply:  # a get refused (counted, and timed as answered)
                count_error(reply, "get: ")
                return time.monotonic() - t


# The creation is refused for room (so the copy resynced), not for anything else.
rx.settimeout(5.0)
rx.sendto(create, ("127.0.0.1", port))
refusal = rx.recv(65536)
rx.setblocking(False)
if b"room" not in refusal:
    print("FAIL: the probe creation was not refused for room: %r" % refusal[:200])
    play.kill()
    sys.exit(1)
samples = []  # (seconds, rss kB, median get round trip s, median resync round trip s)
sent = 0
t0 = time.monotonic()
next_window = window
trips, resyncs = [], []
probes = 1  # refused creations sent (the check above is one)
next_trip = 0  # a get every 50 edits, whatever the rate
while True:
    now = time.monotonic() - t0
    if now >= seconds or play.poll() is not None:
        break
    due = int(now * rate)
    while sent < due:
        if sent % 2:
            tx.sendto(s("/msd/setK") + s(",sf") + s("spring") + struct.pack(">f", 0.1 + 1e-6 * (sent % 100)),
                      ("127.0.0.1", port))
        else:
            tx.sendto(s("/msd/forceX") + s(",if") + struct.pack(">if", sent % 20000, 1e-5),
                      ("127.0.0.1", port))
        sent += 1
    drain_edit_errors()
    if sent >= next_trip:
        trips.append(round_trip())
        resyncs.append(round_trip(create, b"/msd/error"))
        probes += 1
        next_trip += 50
    if now >= next_window:
        samples.append((now, rss_kb(play.pid), statistics.median(trips or [0.0]),
                        statistics.median(resyncs or [0.0])))
        print("t %6.0f s: sent %d, rss %d kB, get round trip %.2f ms, resync round trip %.2f ms" %
              (samples[-1][0], sent, samples[-1][1], 1e3 * samples[-1][2], 1e3 * samples[-1][3]),
              flush=True)
        trips, resyncs = [], []
        next_window += window
    time.sleep(0.002)
time.sleep(0.5)
drain_edit_errors()
play.terminate()
_, log = play.communicate(timeout=60)
os.unlink(scene.name)
if len(samples) < 2:
    print("FAIL: play stopped early or the run was too short:\n%s" % log)
    sys.exit(1)
# Every edit was taken, but for the queue's backpressure (an edit that finds 192 waiting for
# the audio thread, which a loaded machine can stall, is refused: "edit: queue: ..."); only the
# probe creations were refused otherwise.
m = re.search(r"osc in (\d+) accepted (\d+) refused", log)
queue = sum(n for k, n in edit_errors.items() if "queue" in k)
other = {k: n for k, n in edit_errors.items() if "queue" not in k}
print("play: %s; the edits' refusals: %s" % (m and m.group(0), edit_errors or "none"))
if not m or other or int(m.group(2)) > probes + queue:
    print("FAIL: play refused other messages than the %d probes and %d queue refusals" %
          (probes, queue))
    sys.exit(1)
first, last = samples[0], samples[-1]
head, tail = samples[:5], samples[-5:]
get0, get1 = (statistics.median(w[2] for w in x) for x in (head, tail))
sync0, sync1 = (statistics.median(w[3] for w in x) for x in (head, tail))
print("first window: rss %d kB; last: rss %d kB. Medians of the first and last five windows: "
      "get %.2f and %.2f ms, resync %.2f and %.2f ms" %
      (first[1], last[1], 1e3 * get0, 1e3 * get1, 1e3 * sync0, 1e3 * sync1))
ok = (last[1] <= first[1] * 1.10 + 8192 and get1 <= 3 * get0 + 0.005 and
      sync1 <= 3 * sync0 + 0.005 and sync0 < 2.0)
print("PASS" if ok else "FAIL: edits grow memory or the copy's sync time")
sys.exit(0 if ok else 1)
