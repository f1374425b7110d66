#!/usr/bin/python3
"""A flood: 10,000 OSC messages a second for 10 s on loopback (/msd/forceX ,if, alternating
masses) into `play additive --audio-api none --osc-in`. Prints what the session counted
(datagrams received, accepted, refused), the drops (sent - received) and the slowest callback
(the summary's cpu max: the longest block over its duration). Fails only if play crashes;
refusals (queues full under the flood) are reported, not failed. Usage: osc_flood.py MSDSYNTH [SECONDS]"""
import random
import re
import socket
import struct
import subprocess
import sys
import time

msdsynth = sys.argv[1]
seconds = float(sys.argv[2]) if len(sys.argv) > 2 else 10.0
rate = 10000
port = 20000 + random.randrange(20000)


def s(text):
    b = text.encode() + b"\0"
    return b + b"\0" * (-len(b) % 4)


play = subprocess.Popen([msdsynth, "play", "additive", "--audio-api", "none", "--osc-in",
                         str(port), "--quiet", "--seconds", str(seconds + 3)],
                        stderr=subprocess.PIPE, text=True)
time.sleep(1.0)
tx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
packets = [s("/msd/forceX") + s(",if") + struct.pack(">if", m, 1e-4) for m in range(30)]
sent = 0
t0 = time.monotonic()
while True:
    now = time.monotonic() - t0
    if now >= seconds:
        break
    due = int(now * rate)
    while sent < due:
        tx.sendto(packets[sent % 30], ("127.0.0.1", port))
        sent += 1
    time.sleep(0.001)
elapsed = time.monotonic() - t0
_, log = play.communicate(timeout=60)
if play.returncode != 0:
    print("FAIL: play exited with %d:\n%s" % (play.returncode, log))
    sys.exit(1)
m = re.search(r"osc in (\d+) accepted (\d+) refused \((\d+) datagrams\)", log)
cpu = re.search(r"cpu avg ([\d.]+)% max ([\d.]+)%", log)
xr = re.search(r"xruns (\d+)", log)
acc, ref, got = (int(x) for x in m.groups())
print("sent %d in %.2f s (%.0f/s); received %d (dropped %d); accepted %d refused %d; "
      "cpu avg %s%% max %s%% of a 256-frame block; xruns %s"
      % (sent, elapsed, sent / elapsed, got, sent - got, acc, ref, cpu.group(1), cpu.group(2),
         xr.group(1)))
print([l for l in log.splitlines() if "osc in" in l][-1])
