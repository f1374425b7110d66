#!/usr/bin/python3
"""10,000 random and malformed OSC packets into `play --audio-api none --osc-in`, paced (bursts
of 50, then 5 ms) so that the kernel drops none. Every packet is one refusal by construction
(random bytes, truncated messages, wrong type tags, NaN, unknown addresses, bad names and
ids, bundles with a bad first element, bundles nested too deep): the session must survive
and count exactly 10,000 datagrams, 10,000 refused, 0 accepted. Usage: osc_malformed.py MSDSYNTH"""
import math
import random
import socket
import struct
import subprocess
import sys
import time

N = 10000
msdsynth = sys.argv[1]
rng = random.Random(13)
port = 20000 + random.randrange(20000)


def s(text):
    b = text.encode() + b"\0"
    return b + b"\0" * (-len(b) % 4)


def msg(path, tags, *args):
    out = s(path) + s("," + tags)
    for t, a in zip(tags, args):
        out += struct.pack(">i", a) if t == "i" else struct.pack(">f", a) if t == "f" else s(a)
    return out


def bundle(*elements, depth=0):
    out = b"#bundle\0" + struct.pack(">II", 0, 1)
    for e in elements:
        out += struct.pack(">i", len(e)) + e
    return out


good = msg("/msd/forceX", "if", 3, 0.1)


def packet(k):
    kind = k % 9
    if kind == 0:  # random bytes, never starting like a message or a bundle
        return bytes([rng.randrange(1, 256) & 0x7f | 0x80]) + rng.randbytes(rng.randrange(0, 200))
    if kind == 1:  # a truncated message: cut inside its arguments
        return good[:rng.randrange(len(good) - 7, len(good) - 1)]
    if kind == 2:  # wrong type tags
        return msg("/msd/forceX", "ss", "a", "b")
    if kind == 3:  # NaN and infinite arguments
        return msg("/msd/forceX", "if", 3, rng.choice([math.nan, math.inf]))
    if kind == 4:  # unknown addresses
        return msg("/nope/%d" % rng.randrange(1000), "i", 1)
    if kind == 5:  # a name or an id the model does not hold
        return rng.choice([msg("/msd/setK", "sf", "nosuch", 0.3), msg("/msd/forceX", "if", 9999, 1.0),
                           msg("/msd/forceX", "ff", 2.5, 1.0)])
    if kind == 6:  # a bundle whose first element's length runs past the end
        b = bundle(good)
        return b[:16] + struct.pack(">i", len(good) + 64) + b[20:]
    if kind == 7:  # bundles nested deeper than 8
        b = good
        for _ in range(12):
            b = bundle(b)
        return b
    return msg("/note", "ii", 60, 500)  # out of range


play = subprocess.Popen([msdsynth, "play", "additive", "--audio-api", "none", "--osc-in",
                         str(port), "--quiet", "--seconds", "6"], stderr=subprocess.PIPE, text=True)
time.sleep(1.0)
tx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
t0 = time.monotonic()
for k in range(N):
    tx.sendto(packet(k), ("127.0.0.1", port))
    if k % 50 == 49:
        time.sleep(0.005)
sent_s = time.monotonic() - t0
_, log = play.communicate(timeout=30)
print("sent %d packets in %.2f s" % (N, sent_s))
if play.returncode != 0:
    print("FAIL: play exited with %d:\n%s" % (play.returncode, log))
    sys.exit(1)
want = "osc in 0 accepted %d refused (%d datagrams)" % (N, N)
line = [l for l in log.splitlines() if "osc in" in l]
print(line[-1] if line else log)
if want not in log:
    print("FAIL: expected '%s'" % want)
    sys.exit(1)
print("ok: 10,000 malformed packets, 0 crashes, every one refused and counted")
